#include "core/gp/tree_text.h"

namespace kgp::gp {
namespace {

const char* const kResultNames[2] = {"m1", "m2"};

void AppendTerminal(const Node& n, std::string* out) {
  switch (n.op) {
    case Op::kConst: break;
    case Op::kSensor: *out += 's'; break;
    case Op::kLight: *out += 'l'; break;
    default: *out += OpName(n.op); break;  // ARG
  }
  *out += std::to_string(n.value);
}

void FormatAt(const Tree& tree, int index, const TreeSymbols& symbols, std::string* out) {
  const Node& n = tree[static_cast<std::size_t>(index)];
  if (n.op != Op::kCall && n.arity == 0) {
    AppendTerminal(n, out);
    return;
  }
  *out += '(';
  if (n.op == Op::kCall) *out += symbols.functions[static_cast<std::size_t>(n.value)].name;
  else *out += OpName(n.op);
  std::vector<int> children(n.arity);
  int child = index - 1;
  for (int c = n.arity - 1; c >= 0; --c) {
    children[static_cast<std::size_t>(c)] = child;
    child = SubtreeStart(tree, child) - 1;
  }
  for (int c : children) {
    *out += ' ';
    FormatAt(tree, c, symbols, out);
  }
  *out += ')';
}

std::string Suggestion(std::string_view name, const std::vector<std::string>& candidates) {
  std::string guess = SuggestName(name, candidates);
  return guess.empty() ? "" : " (did you mean '" + guess + "'?)";
}

class TreeParser {
 public:
  TreeParser(TextScanner* scanner, const TreeSymbols& symbols, base::Diagnostics* errors)
      : scanner_(*scanner), symbols_(symbols), errors_(errors) {}

  bool Parse(Tree* out) {
    out->clear();
    return Expr(0, out);
  }

 private:
  bool Fail(const Token& at, std::string message) {
    errors_->push_back(ErrorAt(at, std::move(message)));
    return false;
  }

  // expr := terminal | "(" function expr* ")"
  bool Expr(int level, Tree* out) {
    Token t = scanner_.Next();
    if (level > kMaxTreeDepth)
      return Fail(t, "the tree is nested deeper than " + std::to_string(kMaxTreeDepth) + " levels");
    if (static_cast<int>(out->size()) >= kMaxTreeNodes)
      return Fail(t, "the tree has more than " + std::to_string(kMaxTreeNodes) + " nodes");
    if (t.kind == TokenKind::kLeftParen) return Call(t, level, out);
    if (t.kind == TokenKind::kNumber) return Constant(t, out);
    if (t.kind == TokenKind::kSymbol) return NamedTerminal(t, out);
    return Fail(t, "expected a terminal or '(', found " + Describe(t));
  }

  bool Constant(const Token& t, Tree* out) {
    std::int32_t v = 0;
    if (!NumberValue(t, kMaxTreeConstant, &v))
      return Fail(t, "expected a constant in 0.." + std::to_string(kMaxTreeConstant) + ", found " + Describe(t));
    out->push_back(Terminal(Op::kConst, v));
    return true;
  }

  bool NamedTerminal(const Token& t, Tree* out) {
    std::int32_t i = 0;
    if (IndexedName(t.text, "s", kInputsPerKind, &i)) out->push_back(Terminal(Op::kSensor, i));
    else if (IndexedName(t.text, "l", kInputsPerKind, &i)) out->push_back(Terminal(Op::kLight, i));
    else if (IndexedName(t.text, "ARG", symbols_.argCount, &i)) out->push_back(Terminal(Op::kArg, i));
    else if (FunctionIndex(t.text) >= 0)
      return Fail(t, Describe(t) + " is a function: write (" + std::string(t.text) + " ...)");
    else
      return Fail(t, "unknown terminal " + Describe(t) + Suggestion(t.text, TerminalNames()));
    return true;
  }

  // "(" function expr* ")", the "(" already read.
  bool Call(const Token& open, int level, Tree* out) {
    Token head = scanner_.Next();
    if (head.kind != TokenKind::kSymbol)
      return Fail(head, "expected a function name after '(', found " + Describe(head));
    int f = FunctionIndex(head.text);
    if (f < 0) return Fail(head, "unknown function " + Describe(head) + Suggestion(head.text, FunctionNames()));
    int arity = 0;
    while (scanner_.Peek().kind != TokenKind::kRightParen && scanner_.Peek().kind != TokenKind::kEnd) {
      if (!Expr(level + 1, out)) return false;
      ++arity;
    }
    Token close = scanner_.Next();
    if (close.kind != TokenKind::kRightParen)
      return Fail(close, "expected ')' to close the '(' at line " + std::to_string(open.line) + ", column " +
                             std::to_string(open.column) + ", found " + Describe(close));
    int expected = f < kFunctionSetSize ? OpArity(FunctionOp(f))
                                        : symbols_.functions[static_cast<std::size_t>(f - kFunctionSetSize)].arity;
    if (arity != expected)
      return Fail(head, "'" + std::string(head.text) + "' takes " + std::to_string(expected) + " argument" +
                            (expected == 1 ? "" : "s") + ", found " + std::to_string(arity));
    if (static_cast<int>(out->size()) >= kMaxTreeNodes)
      return Fail(head, "the tree has more than " + std::to_string(kMaxTreeNodes) + " nodes");
    if (f < kFunctionSetSize) AppendFunction(out, FunctionOp(f), arity);
    else AppendFunction(out, Op::kCall, arity, f - kFunctionSetSize);
    return true;
  }

  // Functions are numbered: the function set 0..9, then symbols_.functions; −1 if unknown.
  int FunctionIndex(std::string_view name) const {
    Op op = FunctionByName(name);
    if (op != Op::kCount) return static_cast<int>(op) - static_cast<int>(kFirstFunction);
    for (std::size_t i = 0; i < symbols_.functions.size(); ++i)
      if (symbols_.functions[i].name == name) return kFunctionSetSize + static_cast<int>(i);
    return -1;
  }
  static Op FunctionOp(int f) { return static_cast<Op>(static_cast<int>(kFirstFunction) + f); }

  std::vector<std::string> FunctionNames() const {
    std::vector<std::string> names;
    for (int f = 0; f < kFunctionSetSize; ++f) names.emplace_back(OpName(FunctionOp(f)));
    for (const FunctionSignature& s : symbols_.functions) names.push_back(s.name);
    return names;
  }

  std::vector<std::string> TerminalNames() const {
    std::vector<std::string> names;
    for (int i = 0; i < kInputsPerKind; ++i) names.push_back("s" + std::to_string(i));
    for (int i = 0; i < kInputsPerKind; ++i) names.push_back("l" + std::to_string(i));
    for (int i = 0; i < symbols_.argCount; ++i) names.push_back("ARG" + std::to_string(i));
    return names;
  }

  TextScanner& scanner_;
  const TreeSymbols& symbols_;
  base::Diagnostics* errors_;
};

// "(" ("m1" | "m2") expr ")"; *which receives 0 or 1.
bool ParseResultForm(TextScanner* scanner, const TreeSymbols& symbols, int* which, Tree* tree,
                     base::Diagnostics* errors) {
  Token open = scanner->Next();
  auto fail = [&](const Token& at, std::string message) {
    errors->push_back(ErrorAt(at, std::move(message)));
    return false;
  };
  if (open.kind != TokenKind::kLeftParen)
    return fail(open, "expected '(m1 ...)' or '(m2 ...)', found " + Describe(open));
  Token head = scanner->Next();
  if (head.kind != TokenKind::kSymbol || (head.text != "m1" && head.text != "m2"))
    return fail(head, "expected m1 or m2 after '(', found " + Describe(head));
  *which = head.text == "m1" ? 0 : 1;
  if (!ParseTree(scanner, symbols, tree, errors)) return false;
  Token close = scanner->Next();
  if (close.kind != TokenKind::kRightParen)
    return fail(close, "expected ')' after the " + std::string(head.text) + " tree, found " + Describe(close));
  return true;
}

// Result forms until the end of the text: both trees, each exactly once.
bool ParseResultTrees(TextScanner* scanner, const TreeLimits& limits, const TreeSymbols& symbols, TreeProgram* out,
                      base::Diagnostics* errors) {
  TreeProgram program;
  Token seen[2];
  bool have[2] = {false, false};
  while (scanner->Peek().kind != TokenKind::kEnd) {
    Token start = scanner->Peek();
    int k = 0;
    Tree tree;
    if (!ParseResultForm(scanner, symbols, &k, &tree, errors)) return false;
    std::string problem = ValidateTree(tree, limits, symbols);
    if (have[k]) {
      problem = "a second " + std::string(kResultNames[k]) + " tree (the first is at line " +
                std::to_string(seen[k].line) + ")";
    } else if (!problem.empty()) {
      problem = "the " + std::string(kResultNames[k]) + " tree has " + problem;
    }
    if (!problem.empty()) {
      errors->push_back(ErrorAt(start, problem));
      return false;
    }
    program.results[static_cast<std::size_t>(k)] = std::move(tree);
    have[k] = true;
    seen[k] = start;
  }
  for (int k = 0; k < 2; ++k) {
    if (have[k]) continue;
    errors->push_back(ErrorAt(scanner->Peek(), "missing the (" + std::string(kResultNames[k]) + " ...) tree"));
    return false;
  }
  *out = std::move(program);
  return true;
}

// Whether the next form is "(defun": peeks through a copy of the scanner.
bool StartsDefinition(TextScanner* scanner) {
  TextScanner ahead = *scanner;
  return ahead.Next().kind == TokenKind::kLeftParen && ahead.Next().text == "defun";
}

// Why `name` cannot name a function ("" if it can).
std::string NameProblem(std::string_view name, const std::vector<FunctionDefinition>& earlier) {
  std::int32_t i = 0;
  if (FunctionByName(name) != Op::kCount) return "is a primitive function";
  if (IndexedName(name, "s", kInputsPerKind, &i) || IndexedName(name, "l", kInputsPerKind, &i) ||
      (name.size() > 3 && name.substr(0, 3) == "ARG"))
    return "is a terminal";
  if (name == "m1" || name == "m2" || name == "defun") return "is reserved";
  for (const FunctionDefinition& f : earlier)
    if (f.name == name) return "is already defined";
  return "";
}

// "(" "defun" NAME "(" ARG0 ... ")" body ")".
bool ParseDefinition(TextScanner* scanner, const std::vector<FunctionDefinition>& earlier, const TreeLimits& limits,
                     FunctionDefinition* out, base::Diagnostics* errors) {
  auto fail = [&](const Token& at, std::string message) {
    errors->push_back(ErrorAt(at, std::move(message)));
    return false;
  };
  scanner->Next();  // "("
  scanner->Next();  // "defun"
  Token name = scanner->Next();
  if (name.kind != TokenKind::kSymbol) return fail(name, "expected a function name after defun, found " + Describe(name));
  std::string problem = NameProblem(name.text, earlier);
  if (!problem.empty()) return fail(name, "'" + std::string(name.text) + "' " + problem + " and cannot name a function");
  Token open = scanner->Next();
  if (open.kind != TokenKind::kLeftParen) return fail(open, "expected '(' and the parameters, found " + Describe(open));
  int arity = 0;
  for (Token t = scanner->Next(); t.kind != TokenKind::kRightParen; t = scanner->Next()) {
    if (t.text != "ARG" + std::to_string(arity))
      return fail(t, "expected parameter ARG" + std::to_string(arity) + " or ')', found " + Describe(t));
    if (arity == kMaxNodeArity)  // a call of the function could not hold its arguments
      return fail(t, "too many parameters: a function takes at most " + std::to_string(kMaxNodeArity));
    ++arity;
  }
  TreeSymbols symbols = SymbolsOf(earlier);
  symbols.argCount = arity;
  Token start = scanner->Peek();
  Tree body;
  if (!ParseTree(scanner, symbols, &body, errors)) return false;
  problem = ValidateTree(body, limits, symbols);
  if (!problem.empty()) return fail(start, "the body of " + std::string(name.text) + " has " + problem);
  Token close = scanner->Next();
  if (close.kind != TokenKind::kRightParen)
    return fail(close, "expected ')' after the body of " + std::string(name.text) + ", found " + Describe(close));
  out->name = std::string(name.text);
  out->arity = arity;
  out->body = std::move(body);
  out->nameLine = name.line;
  out->nameColumn = name.column;
  return true;
}

}  // namespace

std::string FormatTree(const Tree& tree, const TreeSymbols& symbols) {
  std::string out;
  if (!tree.empty()) FormatAt(tree, static_cast<int>(tree.size()) - 1, symbols, &out);
  return out;
}

std::string FormatTreeProgram(const TreeProgram& program, const TreeSymbols& symbols) {
  std::string out;
  for (int k = 0; k < 2; ++k) {
    out += '(';
    out += kResultNames[k];
    out += ' ';
    out += FormatTree(program.results[static_cast<std::size_t>(k)], symbols);
    out += ")\n";
  }
  return out;
}

bool ParseTree(TextScanner* scanner, const TreeSymbols& symbols, Tree* out, base::Diagnostics* errors) {
  return TreeParser(scanner, symbols, errors).Parse(out);
}

bool ParseTreeProgram(std::string_view text, const TreeLimits& limits, TreeProgram* out, base::Diagnostics* errors,
                      const TreeSymbols& symbols) {
  TextScanner scanner(text, false);
  return ParseResultTrees(&scanner, limits, symbols, out, errors);
}

base::Diagnostic ErrorAtName(const FunctionDefinition& function, std::string message) {
  return base::TextError(function.nameLine, function.nameColumn, std::move(message));
}

TreeSymbols SymbolsOf(const std::vector<FunctionDefinition>& functions) {
  TreeSymbols symbols;
  for (const FunctionDefinition& f : functions) symbols.functions.push_back({f.name, f.arity});
  return symbols;
}

std::string FormatDefinedProgram(const DefinedProgram& program) {
  TreeSymbols symbols = SymbolsOf(program.functions);
  std::string out;
  for (const FunctionDefinition& f : program.functions) {
    out += "(defun " + f.name + " (";
    for (int a = 0; a < f.arity; ++a) out += (a ? " ARG" : "ARG") + std::to_string(a);
    out += ") " + FormatTree(f.body, symbols) + ")\n";
  }
  return out + FormatTreeProgram(program.program, symbols);
}

bool ParseDefinedProgram(std::string_view text, const TreeLimits& limits, const TreeLimits& bodyLimits,
                         DefinedProgram* out, base::Diagnostics* errors) {
  TextScanner scanner(text, false);
  std::vector<FunctionDefinition> functions;
  while (StartsDefinition(&scanner)) {
    if (functions.size() == static_cast<std::size_t>(kMaxDefinitions)) {
      errors->push_back(ErrorAt(scanner.Peek(), "more than " + std::to_string(kMaxDefinitions) +
                                                    " function definitions (the limit of a program text)"));
      return false;
    }
    FunctionDefinition f;
    if (!ParseDefinition(&scanner, functions, bodyLimits, &f, errors)) return false;
    functions.push_back(std::move(f));
  }
  TreeProgram program;
  if (!ParseResultTrees(&scanner, limits, SymbolsOf(functions), &program, errors)) return false;
  out->functions = std::move(functions);
  out->program = std::move(program);
  return true;
}

}  // namespace kgp::gp
