// The Pratt parser of the fitness language (detail/parser.h), in one file on purpose: the rule
// table and the handlers it points at are one unit — each handler's grammar rule is written
// above it — and splitting them would scatter the grammar. Sections: statements,
// expressions, nodes, tokens and diagnostics.
#include "core/fitness/detail/parser.h"

#include <iterator>
#include <map>

#include "core/base/enum_table.h"
#include "core/base/names.h"
#include "core/fitness/detail/builtins.h"

namespace kgp::fitness {
namespace {

// Lowest to highest. `if` and `not` are prefix operators; the rest are infix.
enum class Precedence : std::uint8_t {
  kNone,
  kConditional,  // if c then a else b: each part extends as far right as it can
  kOr,
  kAnd,
  kNot,
  kComparison,  // < <= > >= == != (do not chain)
  kTerm,        // + -
  kFactor,      // * / %
  kUnary,       // -
};

Precedence Above(Precedence p) { return static_cast<Precedence>(static_cast<int>(p) + 1); }

bool IsComparison(TokenKind k) { return k >= TokenKind::kLess && k <= TokenKind::kNotEqual; }

OpCode BinaryOpFor(TokenKind k) {
  switch (k) {
    case TokenKind::kPlus: return OpCode::kAdd;
    case TokenKind::kMinus: return OpCode::kSub;
    case TokenKind::kStar: return OpCode::kMul;
    case TokenKind::kSlash: return OpCode::kDiv;
    case TokenKind::kPercent: return OpCode::kMod;
    case TokenKind::kLess: return OpCode::kLess;
    case TokenKind::kLessEqual: return OpCode::kLessEqual;
    case TokenKind::kGreater: return OpCode::kGreater;
    case TokenKind::kGreaterEqual: return OpCode::kGreaterEqual;
    case TokenKind::kNotEqual: return OpCode::kNotEqual;
    default: return OpCode::kEqual;  // '==' and the mistaken '='
  }
}

std::string At(int line, int column) { return std::to_string(line) + ":" + std::to_string(column); }

class Parser {
 public:
  Parser(std::string_view source, const std::vector<Token>& tokens, Reporter* reporter, Script* out)
      : source_(source), tokens_(tokens), reporter_(reporter), script_(out) {
    FindDeclarations();
  }

  void Run();

 private:
  using PrefixFn = int (Parser::*)();
  using InfixFn = int (Parser::*)(int left);
  struct Rule {
    TokenKind kind;
    PrefixFn prefix;
    InfixFn infix;
    Precedence precedence;  // of the infix use
  };
  static const Rule kRules[];
  static const Rule& RuleFor(TokenKind k) { return kRules[static_cast<int>(k)]; }
  static constexpr bool RulesInOrder();

  struct Argument {
    int node = kNoNode;
    int array = -1;  // first slot when the argument is a bare array name
  };

  // Statements.
  void Declaration(bool isParam);
  bool CheckNewName(const Token& name);
  void Synchronize();
  void ReportTrailing();

  // Expressions.
  int Expression() { return ParsePrecedence(Precedence::kConditional); }
  int ParsePrecedence(Precedence min);
  int Number();
  int Grouping();
  int Negate();
  int Not();
  int Conditional();
  int Name();
  int Binary(int left);
  int Comparison(int left);
  int Logical(int left);
  int Assign(int left);
  int Variable(const Token& name);
  int Call(const Token& name);
  int Index(const Token& name);
  Argument ParseArgument();
  int BuildCall(const FunctionInfo& f, const Token& name, const std::vector<Argument>& args);
  void ReportUnknown(const Token& name);

  // Nodes.
  /// A node of `kind` located at `at`.
  static Node NodeAt(const Token& at, NodeKind kind);
  int AddNode(Node node);
  int AddUnary(const Token& at, OpCode op, int a);
  int AddBinary(const Token& at, NodeKind kind, OpCode op, int a, int b);
  int AddLeaf(const Token& at, NodeKind kind, int slot, OpCode op = OpCode::kReturn);

  // Tokens.
  const Token& Current() const { return fatal_ ? tokens_.back() : tokens_[pos_]; }
  const Token& Previous() const { return tokens_[pos_ > 0 ? pos_ - 1 : 0]; }
  const Token& Advance() {
    const Token& t = Current();
    if (!fatal_ && t.kind != TokenKind::kEnd) ++pos_;
    return t;
  }
  bool Check(TokenKind k) const { return Current().kind == k; }
  bool Match(TokenKind k) {
    if (!Check(k)) return false;
    Advance();
    return true;
  }
  bool Expect(TokenKind k, const std::string& what);
  std::string_view Text(const Token& t) const { return source_.substr(t.offset, t.length); }
  std::string Found() const { return ", found " + DescribeToken(source_, Current()); }

  // Diagnostics: a syntax error enters panic mode (further syntax errors are dropped until
  // the next statement); a semantic error (a bad name, wrong arguments) does not.
  void SyntaxError(const Token& at, const std::string& message);
  void SemanticError(const Token& at, const std::string& message);
  void Fatal(const Token& at, const std::string& message);
  void ErrorAfter(const Token& token, const std::string& message);

  struct Declared {
    bool isParam;
    int index;
  };
  const Declared* FindBinding(std::string_view name) const {
    auto it = bindings_.find(name);
    return it == bindings_.end() ? nullptr : &it->second;
  }
  Binding& BindingOf(const Declared& d) { return d.isParam ? script_->params[d.index] : script_->lets[d.index]; }
  void FindDeclarations();
  std::vector<std::string> VisibleNames() const;

  std::string_view source_;
  const std::vector<Token>& tokens_;
  Reporter* reporter_;
  Script* script_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  bool panic_ = false;
  bool fatal_ = false;         // a limit was hit: stop reading
  std::string_view defining_;  // the name whose value is being parsed
  std::map<std::string, Declared, std::less<>> bindings_;
  std::map<std::string_view, const Token*> declarations_;  // first let/param of each name
};

// ORDER TOKEN: one rule per token kind, in the enum's order (checked below).
constexpr Parser::Rule Parser::kRules[] = {
    {TokenKind::kNumber, &Parser::Number, nullptr, Precedence::kNone},
    {TokenKind::kName, &Parser::Name, nullptr, Precedence::kNone},
    {TokenKind::kPlus, nullptr, &Parser::Binary, Precedence::kTerm},
    {TokenKind::kMinus, &Parser::Negate, &Parser::Binary, Precedence::kTerm},
    {TokenKind::kStar, nullptr, &Parser::Binary, Precedence::kFactor},
    {TokenKind::kSlash, nullptr, &Parser::Binary, Precedence::kFactor},
    {TokenKind::kPercent, nullptr, &Parser::Binary, Precedence::kFactor},
    {TokenKind::kLess, nullptr, &Parser::Comparison, Precedence::kComparison},
    {TokenKind::kLessEqual, nullptr, &Parser::Comparison, Precedence::kComparison},
    {TokenKind::kGreater, nullptr, &Parser::Comparison, Precedence::kComparison},
    {TokenKind::kGreaterEqual, nullptr, &Parser::Comparison, Precedence::kComparison},
    {TokenKind::kEqualEqual, nullptr, &Parser::Comparison, Precedence::kComparison},
    {TokenKind::kNotEqual, nullptr, &Parser::Comparison, Precedence::kComparison},
    {TokenKind::kAssign, nullptr, &Parser::Assign, Precedence::kComparison},
    {TokenKind::kLeftParen, &Parser::Grouping, nullptr, Precedence::kNone},
    {TokenKind::kRightParen, nullptr, nullptr, Precedence::kNone},
    {TokenKind::kLeftBracket, nullptr, nullptr, Precedence::kNone},
    {TokenKind::kRightBracket, nullptr, nullptr, Precedence::kNone},
    {TokenKind::kComma, nullptr, nullptr, Precedence::kNone},
    {TokenKind::kSemicolon, nullptr, nullptr, Precedence::kNone},
    {TokenKind::kAnd, nullptr, &Parser::Logical, Precedence::kAnd},
    {TokenKind::kOr, nullptr, &Parser::Logical, Precedence::kOr},
    {TokenKind::kNot, &Parser::Not, nullptr, Precedence::kNone},
    {TokenKind::kIf, &Parser::Conditional, nullptr, Precedence::kNone},
    {TokenKind::kThen, nullptr, nullptr, Precedence::kNone},
    {TokenKind::kElse, nullptr, nullptr, Precedence::kNone},
    {TokenKind::kLet, nullptr, nullptr, Precedence::kNone},
    {TokenKind::kParam, nullptr, nullptr, Precedence::kNone},
    {TokenKind::kError, nullptr, nullptr, Precedence::kNone},
    {TokenKind::kEnd, nullptr, nullptr, Precedence::kNone},
};

constexpr bool Parser::RulesInOrder() { return base::IsEnumTable(kRules, &Rule::kind); }

// [SECTION] Statements ----------------------------------------------------------------------------

// script := (let | param)* expression ";"? END
void Parser::Run() {
  static_assert(RulesInOrder(), "ORDER TOKEN: one rule per token kind, in order");
  int errorsBefore = reporter_->ErrorCount();
  while (!fatal_ && (Check(TokenKind::kLet) || Check(TokenKind::kParam))) {
    Declaration(Advance().kind == TokenKind::kParam);
    Synchronize();
  }
  if (Check(TokenKind::kEnd)) {
    if (reporter_->ErrorCount() == errorsBefore)  // else the missing result is likely their doing
      SyntaxError(Current(), script_->lets.empty() && script_->params.empty()
                                 ? "the script is empty: write an expression, e.g. abs(m1) + abs(m2)"
                                 : "the script has no result: end it with an expression after its let and "
                                   "param lines");
    return;
  }
  script_->result = Expression();
  Match(TokenKind::kSemicolon);
  if (!Check(TokenKind::kEnd)) ReportTrailing();
}

void Parser::ReportTrailing() {
  const Token& t = Current();
  if (t.kind == TokenKind::kLet || t.kind == TokenKind::kParam)
    SyntaxError(t, DescribeToken(source_, t) + " after the result: the result expression must come last");
  else if (t.kind == TokenKind::kRightParen)
    SyntaxError(t, "unmatched ')'");
  else
    SyntaxError(t, "expected an operator or the end of the script" + Found());
}

// let := "let" NAME "=" expression ";"
// param := "param" NAME "=" expression ";"   (the value must be a constant; see the compiler)
void Parser::Declaration(bool isParam) {
  const char* keyword = isParam ? "param" : "let";
  if (!Check(TokenKind::kName)) {
    std::string reserved =
        Current().kind >= TokenKind::kAnd && Current().kind <= TokenKind::kParam ? " (a reserved word)" : "";
    return SyntaxError(Current(), std::string("expected a name after '") + keyword + "'" + Found() + reserved);
  }
  const Token& name = Advance();
  bool fresh = CheckNewName(name);
  Binding b;
  b.name = std::string(Text(name));
  b.line = name.line;
  b.column = name.column;
  if (Expect(TokenKind::kAssign, std::string("expected '=' after '") + keyword + " " + b.name + "'")) {
    defining_ = Text(name);
    b.value = Expression();
    defining_ = {};
    if (!Match(TokenKind::kSemicolon)) ErrorAfter(Previous(), "expected ';' after the value of '" + b.name + "'");
  }
  if (!fresh) return;
  // Declared even when its value failed to parse, so its uses add no "unknown name" errors.
  std::vector<Binding>& list = isParam ? script_->params : script_->lets;
  if (!isParam && static_cast<int>(list.size()) >= kMaxLets)
    return Fatal(name, "too many let bindings (the limit is " + std::to_string(kMaxLets) + ")");
  bindings_[b.name] = {isParam, static_cast<int>(list.size())};
  list.push_back(std::move(b));
}

// False (with an error) if `name` cannot be declared: a built-in or already declared.
bool Parser::CheckNewName(const Token& name) {
  std::string_view text = Text(name);
  std::string quoted = "'" + std::string(text) + "'";
  const char* builtin = FindInput(text) >= 0   ? " is a built-in input"
                        : FindArray(text) >= 0 ? " is a built-in sensor array"
                        : FindFunction(text)   ? " is a built-in function"
                                               : nullptr;
  if (builtin) {
    SemanticError(name, quoted + builtin + "; choose another name");
    return false;
  }
  if (const Declared* d = FindBinding(text)) {
    const Binding& earlier = BindingOf(*d);
    SemanticError(name, quoted + " is already defined at " + At(earlier.line, earlier.column));
    return false;
  }
  return true;
}

// After a syntax error, skips to the start of the next statement.
void Parser::Synchronize() {
  if (!panic_ || fatal_) return;
  panic_ = false;
  while (!Check(TokenKind::kEnd) && !Check(TokenKind::kLet) && !Check(TokenKind::kParam)) {
    if (Previous().kind == TokenKind::kSemicolon && pos_ > 0) return;
    Advance();
  }
}

// [SECTION] Expressions ---------------------------------------------------------------------------

int Parser::ParsePrecedence(Precedence min) {
  if (fatal_) return kNoNode;
  struct DepthGuard {
    int& depth;
    explicit DepthGuard(int& d) : depth(d) { ++depth; }
    ~DepthGuard() { --depth; }
  } guard(depth_);
  if (depth_ > kMaxDepth + 1) {  // the outermost expression is level 0
    Fatal(Current(), "expression nested too deeply (the limit is " + std::to_string(kMaxDepth) + " levels)");
    return kNoNode;
  }
  PrefixFn prefix = RuleFor(Current().kind).prefix;
  if (!prefix) {
    SyntaxError(Current(), "expected an expression" + Found());
    return kNoNode;
  }
  Advance();
  int left = (this->*prefix)();
  while (!fatal_ && min <= RuleFor(Current().kind).precedence) {
    InfixFn infix = RuleFor(Advance().kind).infix;
    left = (this->*infix)(left);
  }
  return left;
}

// number := NUMBER
int Parser::Number() {
  Node n = NodeAt(Previous(), NodeKind::kNumber);
  n.number = Previous().number;
  return AddNode(n);
}

// grouping := "(" expression ")"
int Parser::Grouping() {
  const Token& open = Previous();
  int inner = Expression();
  if (!Expect(TokenKind::kRightParen, "expected ')' to close the '(' at " + At(open.line, open.column))) return kNoNode;
  return inner;
}

// negation := "-" operand          (binds tighter than * / %)
int Parser::Negate() {
  const Token& op = Previous();
  return AddUnary(op, OpCode::kNeg, ParsePrecedence(Precedence::kUnary));
}

// not := "not" operand             (binds looser than comparisons: not a < b is not (a < b))
int Parser::Not() {
  const Token& op = Previous();
  return AddUnary(op, OpCode::kNot, ParsePrecedence(Precedence::kComparison));
}

// conditional := "if" expression "then" expression "else" expression
int Parser::Conditional() {
  const Token& word = Previous();
  Node n = NodeAt(word, NodeKind::kIf);
  n.a = Expression();
  if (!Expect(TokenKind::kThen, "expected 'then' after the condition of the 'if' at " + At(word.line, word.column)))
    return kNoNode;
  n.b = Expression();
  if (!Expect(TokenKind::kElse, "expected 'else': the 'if' at " + At(word.line, word.column) + " needs an else branch"))
    return kNoNode;
  n.c = Expression();
  if (n.a == kNoNode || n.b == kNoNode || n.c == kNoNode) return kNoNode;
  return AddNode(n);
}

// name := NAME | NAME "(" (argument ("," argument)*)? ")" | NAME "[" expression "]"
int Parser::Name() {
  const Token& name = Previous();
  if (Check(TokenKind::kLeftParen)) return Call(name);
  if (Check(TokenKind::kLeftBracket)) return Index(name);
  return Variable(name);
}

int Parser::Variable(const Token& name) {
  std::string_view text = Text(name);
  if (const Declared* d = FindBinding(text)) {
    ++BindingOf(*d).uses;
    return AddLeaf(name, d->isParam ? NodeKind::kParam : NodeKind::kLocal, d->index);
  }
  int slot = FindInput(text);
  if (slot >= 0) return AddLeaf(name, NodeKind::kInput, slot);
  std::string quoted = "'" + std::string(text) + "'";
  if (FindArray(text) >= 0) {
    std::string a(text);
    SemanticError(name, quoted + " is an array of 8 sensors: write " + a + "[0] ... " + a + "[7], or sum(" + a +
                            "), mean(" + a + "), min(" + a + ") or max(" + a + ")");
  } else if (FindFunction(text)) {
    SemanticError(name, quoted + " is a function: call it, e.g. " + FindFunction(text)->usage);
  } else {
    ReportUnknown(name);
  }
  return kNoNode;
}

void Parser::ReportUnknown(const Token& name) {
  std::string_view text = Text(name);
  std::string quoted = "'" + std::string(text) + "'";
  if (text == defining_) return SemanticError(name, quoted + " is used in its own definition");
  auto later = declarations_.find(text);
  if (later != declarations_.end() && later->second->offset > name.offset)
    return SemanticError(
        name, quoted + " is used before its definition at " + At(later->second->line, later->second->column));
  std::string guess = base::ClosestName(text, VisibleNames());
  SemanticError(name, "unknown name " + quoted + (guess.empty() ? "" : " (did you mean '" + guess + "'?)"));
}

int Parser::Call(const Token& name) {
  const Token& open = Advance();
  std::vector<Argument> args;
  if (!Check(TokenKind::kRightParen)) {
    do {
      args.push_back(ParseArgument());
    } while (Match(TokenKind::kComma));
  }
  std::string quoted = "'" + std::string(Text(name)) + "'";
  if (!Expect(TokenKind::kRightParen,
              "expected ',' or ')' in the arguments of " + quoted + " (opened at " + At(open.line, open.column) + ")"))
    return kNoNode;
  const FunctionInfo* f = FindFunction(Text(name));
  if (f) return BuildCall(*f, name, args);
  if (FindBinding(Text(name)) || FindInput(Text(name)) >= 0 || FindArray(Text(name)) >= 0) {
    SemanticError(name, quoted + " is not a function");
  } else {
    std::string guess = base::ClosestName(Text(name), FunctionNames());
    SemanticError(name, "unknown function " + quoted + (guess.empty() ? "" : " (did you mean '" + guess + "'?)"));
  }
  return kNoNode;
}

// argument := expression | ARRAY   (a bare s or l, for sum, mean, min and max)
Parser::Argument Parser::ParseArgument() {
  Argument arg;
  if (Check(TokenKind::kName) && FindArray(Text(Current())) >= 0 && !FindBinding(Text(Current()))) {
    TokenKind next = tokens_[pos_ + 1].kind;  // Current() is not kEnd, so pos_ + 1 exists
    if (next == TokenKind::kComma || next == TokenKind::kRightParen) {
      arg.array = FindArray(Text(Advance()));
      return arg;
    }
  }
  arg.node = Expression();
  return arg;
}

int Parser::BuildCall(const FunctionInfo& f, const Token& name, const std::vector<Argument>& args) {
  bool oneArray = args.size() == 1 && args[0].array >= 0;
  bool allNumbers = true, failed = false;
  for (const Argument& a : args) {
    allNumbers = allNumbers && a.array < 0;
    failed = failed || (a.array < 0 && a.node == kNoNode);
  }
  bool fits = f.shape == FunctionShape::kUnary    ? allNumbers && args.size() == 1
              : f.shape == FunctionShape::kClamp  ? allNumbers && args.size() == 3
              : f.shape == FunctionShape::kReduce ? oneArray
                                                  : oneArray || (allNumbers && args.size() >= 2);
  if (failed) return kNoNode;  // already reported
  if (!fits) {
    std::string got = oneArray           ? "an array"
                      : args.empty()     ? "no arguments"
                      : args.size() == 1 ? "a number"
                                         : std::to_string(args.size()) + " arguments";
    SemanticError(name, "'" + std::string(f.name) + "' takes " + f.takes + " (got " + got + "): write " + f.usage);
    return kNoNode;
  }
  if (oneArray) return AddLeaf(name, NodeKind::kReduce, args[0].array, f.reduce);
  if (f.shape == FunctionShape::kUnary) return AddUnary(name, f.unary, args[0].node);
  if (f.shape == FunctionShape::kClamp) {  // clamp(x, lo, hi) = min(max(x, lo), hi)
    int low = AddBinary(name, NodeKind::kBinary, OpCode::kMax, args[0].node, args[1].node);
    return AddBinary(name, NodeKind::kBinary, OpCode::kMin, low, args[2].node);
  }
  int chain = args[0].node;  // min(a, b, c) = min(min(a, b), c)
  for (std::size_t i = 1; i < args.size(); ++i)
    chain = AddBinary(name, NodeKind::kBinary, f.binary, chain, args[i].node);
  return chain;
}

// index := ARRAY "[" expression "]"
int Parser::Index(const Token& name) {
  const Token& open = Advance();
  int first = FindArray(Text(name));
  if (first < 0) SemanticError(name, "'" + std::string(Text(name)) + "' is not an array: only s and l can be indexed");
  int index = Expression();
  if (!Expect(TokenKind::kRightBracket, "expected ']' to close the '[' at " + At(open.line, open.column)) ||
      first < 0 || index == kNoNode)
    return kNoNode;
  Node n = NodeAt(name, NodeKind::kIndex);
  n.a = index;
  n.slot = first;
  return AddNode(n);
}

// binary := operand ("+" | "-" | "*" | "/" | "%") operand   (left-associative)
int Parser::Binary(int left) {
  const Token& op = Previous();
  int right = ParsePrecedence(Above(RuleFor(op.kind).precedence));
  return AddBinary(op, NodeKind::kBinary, BinaryOpFor(op.kind), left, right);
}

// comparison := sum ("<" | "<=" | ">" | ">=" | "==" | "!=") sum   (no chains: a < b < c is an error)
int Parser::Comparison(int left) {
  const Token& op = Previous();
  int right = ParsePrecedence(Precedence::kTerm);
  if (IsComparison(Current().kind) || Check(TokenKind::kAssign))
    SyntaxError(Current(), "comparisons do not chain: write 'a < b and b < c'");
  return AddBinary(op, NodeKind::kBinary, BinaryOpFor(op.kind), left, right);
}

// logical := operand ("and" | "or") operand   (left-associative, short-circuit)
int Parser::Logical(int left) {
  const Token& op = Previous();
  bool isAnd = op.kind == TokenKind::kAnd;
  int right = ParsePrecedence(Above(isAnd ? Precedence::kAnd : Precedence::kOr));
  return AddBinary(op, isAnd ? NodeKind::kAnd : NodeKind::kOr, OpCode::kReturn, left, right);
}

// A '=' where an operator is expected: reported, then read as '==' to carry on.
int Parser::Assign(int left) {
  const Token& op = Previous();
  SyntaxError(op, "'=' only appears in let and param lines: compare with '=='");
  return AddBinary(op, NodeKind::kBinary, OpCode::kEqual, left, ParsePrecedence(Precedence::kTerm));
}

// [SECTION] Nodes ---------------------------------------------------------------------------------

Node Parser::NodeAt(const Token& at, NodeKind kind) {
  Node n;
  n.kind = kind;
  n.line = at.line;
  n.column = at.column;
  return n;
}

int Parser::AddNode(Node node) {
  if (fatal_) return kNoNode;
  if (static_cast<int>(script_->nodes.size()) >= kMaxNodes) {
    Token at;
    at.line = node.line;
    at.column = node.column;
    Fatal(at, "the script is too large (the limit is " + std::to_string(kMaxNodes) + " expression nodes)");
    return kNoNode;
  }
  script_->nodes.push_back(node);
  return static_cast<int>(script_->nodes.size()) - 1;
}

int Parser::AddUnary(const Token& at, OpCode op, int a) {
  if (a == kNoNode) return kNoNode;
  Node n = NodeAt(at, NodeKind::kUnary);
  n.op = op;
  n.a = a;
  return AddNode(n);
}

int Parser::AddBinary(const Token& at, NodeKind kind, OpCode op, int a, int b) {
  if (a == kNoNode || b == kNoNode) return kNoNode;
  Node n = NodeAt(at, kind);
  n.op = op;
  n.a = a;
  n.b = b;
  return AddNode(n);
}

int Parser::AddLeaf(const Token& at, NodeKind kind, int slot, OpCode op) {
  Node n = NodeAt(at, kind);
  n.op = op;
  n.slot = slot;
  return AddNode(n);
}

// [SECTION] Tokens and diagnostics ----------------------------------------------------------------

bool Parser::Expect(TokenKind k, const std::string& what) {
  if (Match(k)) return true;
  SyntaxError(Current(), what + Found());
  return false;
}

void Parser::SyntaxError(const Token& at, const std::string& message) {
  if (panic_) return;
  panic_ = true;
  if (at.kind != TokenKind::kError) SemanticError(at, message);  // the scanner said it already
}

void Parser::SemanticError(const Token& at, const std::string& message) {
  if (fatal_) return;
  reporter_->Error(at.line, at.column, message);
  if (reporter_->Full()) fatal_ = panic_ = true;
}

void Parser::Fatal(const Token& at, const std::string& message) {
  SemanticError(at, message);
  fatal_ = panic_ = true;
}

// Points just past `token`: a missing ';' belongs at the end of the line that lacks it. The
// parse goes on as if it were there, which is nearly always right.
void Parser::ErrorAfter(const Token& token, const std::string& message) {
  if (panic_ || Check(TokenKind::kError)) return SyntaxError(Current(), message);
  Token at = token;
  at.column += static_cast<int>(token.length);
  SemanticError(at, message + Found());
}

void Parser::FindDeclarations() {
  for (std::size_t i = 0; i + 1 < tokens_.size(); ++i) {
    bool declares = tokens_[i].kind == TokenKind::kLet || tokens_[i].kind == TokenKind::kParam;
    if (declares && tokens_[i + 1].kind == TokenKind::kName)
      declarations_.emplace(Text(tokens_[i + 1]), &tokens_[i + 1]);
  }
}

// Candidates for "did you mean": declared names, built-ins and keywords (for 'If').
std::vector<std::string> Parser::VisibleNames() const {
  std::vector<std::string> names;
  for (const auto& entry : bindings_) names.push_back(entry.first);
  const std::vector<std::string>& builtins = BuiltinNames();
  names.insert(names.end(), builtins.begin(), builtins.end());
  names.insert(names.end(), Keywords().begin(), Keywords().end());
  return names;
}

}  // namespace

bool Parse(std::string_view source, const std::vector<Token>& tokens, Reporter* reporter, Script* out) {
  int before = reporter->ErrorCount();
  *out = Script{};
  Parser(source, tokens, reporter, out).Run();
  return reporter->ErrorCount() == before && out->result != kNoNode;
}

}  // namespace kgp::fitness
