#include "core/gp/adf_method.h"

#include <algorithm>

#include "core/base/assert.h"
#include "core/gp/detail/method_json.h"
#include "core/gp/detail/text_scanner.h"
#include "core/gp/tree_calls.h"
#include "core/gp/tree_text.h"

namespace kgp::gp {
namespace {

// [SECTION] Branches ------------------------------------------------------------------------------
// Every individual has the same number of ADFs, so a branch number k means ADFk for
// k < adfs.size(), then m1, then m2.

const Tree& Branch(const AdfProgram& program, int branch) {
  const int adfs = static_cast<int>(program.adfs.size());
  if (branch < adfs) return program.adfs[static_cast<std::size_t>(branch)];
  return program.program.results[static_cast<std::size_t>(branch - adfs)];
}

Tree& Branch(AdfProgram* program, int branch) {
  return const_cast<Tree&>(Branch(static_cast<const AdfProgram&>(*program), branch));
}

// [SECTION] Parameters ----------------------------------------------------------------------------

void ReadAdfKeys(base::ObjectReader* r, AdfParams* p) {
  ReadTreeParamKeys(r, &p->tree);
  // The ADF limits default to the result branches' (the table read overrides them), an absent
  // adf_init_depth to init_depth within adf_max_depth as read.
  p->adfMaxDepth = p->tree.maxDepth;
  p->adfMaxSize = p->tree.maxSize;
  p->adfInitDepth = std::min(p->tree.initDepth, p->adfMaxDepth);
  ReadParamTable(r, kAdfParamTable, p);
  if (!r->Has("adf_init_depth")) p->adfInitDepth = std::min(p->tree.initDepth, p->adfMaxDepth);
  if (p->adfInitDepth > p->adfMaxDepth)
    r->Error("adf_init_depth", "adf_init_depth " + std::to_string(p->adfInitDepth) + " exceeds adf_max_depth " +
                                   std::to_string(p->adfMaxDepth));
}

// [SECTION] Program text checks -------------------------------------------------------------------
// ParseDefinedProgram accepts any definitions that call only earlier ones; the method then
// requires its own shape. The checks scan the already parsed text again to point at the
// offending token.

// The tokens of one "(defun NAME (ARG0 ...) body)" form.
struct DefinitionTokens {
  Token name;
  int parameters = 0;
  std::vector<Token> body;
};

// Reads the rest of a definition after "(defun" from *scanner.
DefinitionTokens ScanDefinition(TextScanner* scanner) {
  DefinitionTokens d;
  d.name = scanner->Next();
  scanner->Next();  // "("
  for (Token t = scanner->Next(); t.kind != TokenKind::kRightParen && t.kind != TokenKind::kEnd; t = scanner->Next())
    ++d.parameters;
  for (int open = 0;;) {
    Token t = scanner->Next();
    if (t.kind == TokenKind::kEnd || (t.kind == TokenKind::kRightParen && open == 0)) break;
    if (t.kind == TokenKind::kLeftParen) ++open;
    if (t.kind == TokenKind::kRightParen) --open;
    d.body.push_back(t);
  }
  return d;
}

// The definitions that open `text`; *after receives the token that follows them.
std::vector<DefinitionTokens> ScanDefinitions(std::string_view text, Token* after) {
  TextScanner scanner(text, false);
  std::vector<DefinitionTokens> definitions;
  for (;;) {
    TextScanner ahead = scanner;
    if (ahead.Next().kind != TokenKind::kLeftParen || ahead.Next().text != "defun") break;
    scanner = ahead;
    definitions.push_back(ScanDefinition(&scanner));
  }
  *after = scanner.Peek();
  return definitions;
}

bool IsInputName(std::string_view s) {
  return s.size() == 2 && (s[0] == 's' || s[0] == 'l') && s[1] >= '0' && s[1] < '0' + kInputsPerKind;
}

// "ARG0, ARG1, ..." up to ARG<count−1>.
std::string ArgumentNames(int count) {
  std::string names;
  for (int a = 0; a < count; ++a) names += (a ? ", ARG" : "ARG") + std::to_string(a);
  return names;
}

// Why the body tokens break the ADF terminal and function sets ("" if they do not); *at
// receives the offending token. In a parsed body a symbol after '(' is a function, any other
// symbol a terminal.
std::string BodyProblem(const std::vector<Token>& body, int args, Token* at) {
  for (std::size_t i = 0; i < body.size(); ++i) {
    const Token& t = body[i];
    if (t.kind != TokenKind::kSymbol) continue;
    *at = t;
    bool head = i > 0 && body[i - 1].kind == TokenKind::kLeftParen;
    if (head && FunctionByName(t.text) == Op::kCount)
      return "ADF bodies make no calls, found a call of " + Describe(t);
    if (!head && IsInputName(t.text))
      return "ADF bodies read no inputs, found " + Describe(t) + " (their terminals are " + ArgumentNames(args) +
             " and constants)";
  }
  return "";
}

// "1 ADF", "2 ADFs".
std::string AdfCountText(int count) { return std::to_string(count) + (count == 1 ? " ADF" : " ADFs"); }

// Why definition `k` is not the method's ADFk ("" if it is); *at receives the offending token.
std::string DefinitionProblem(const DefinitionTokens& d, int k, const AdfParams& p, Token* at) {
  *at = d.name;
  if (k >= p.adfCount) return "one definition too many: the method has " + AdfCountText(p.adfCount) + " (adf_count)";
  if (d.name.text != AdfName(k))
    return "expected the name " + AdfName(k) + " (definitions are named ADF0, ADF1, ... in order), found " +
           Describe(d.name);
  if (d.parameters != p.adfArgs)
    return AdfName(k) + " has " + std::to_string(d.parameters) + " parameter" + (d.parameters == 1 ? "" : "s") +
           "; the method's ADFs have " + std::to_string(p.adfArgs) + " (adf_args)";
  return BodyProblem(d.body, p.adfArgs, at);
}

// Checks that parsed `text` defines exactly the method's ADFs; false with one located error.
bool CheckDefinitions(std::string_view text, const AdfParams& p, base::Diagnostics* errors) {
  Token after;
  std::vector<DefinitionTokens> definitions = ScanDefinitions(text, &after);
  std::string problem;
  Token at;
  for (std::size_t k = 0; k < definitions.size() && problem.empty(); ++k)
    problem = DefinitionProblem(definitions[k], static_cast<int>(k), p, &at);
  const int found = static_cast<int>(definitions.size());
  if (problem.empty() && found < p.adfCount) {
    at = after;
    problem = "expected (defun " + AdfName(found) + " ...): the method has " + AdfCountText(p.adfCount) +
              " (adf_count), the text defines " + std::to_string(found);
  }
  if (problem.empty()) return true;
  errors->push_back(ErrorAt(at, problem));
  return false;
}

}  // namespace

std::string_view BranchSelectionName(BranchSelection selection) {
  return kBranchSelectionNames[static_cast<std::size_t>(selection)];
}

bool ReadParams(const base::Json& json, const std::string& path, AdfParams* out, base::Diagnostics* errors) {
  AdfParams p;  // from the defaults, not from *out (see the header)
  if (!ReadParamsOver(json, path, ReadAdfKeys, &p, errors)) return false;
  *out = p;
  return true;
}

base::Json ParamsJson(const AdfParams& params) {
  return ParamTableJson(kAdfParamTable, params, ParamsJson(params.tree));
}

std::string AdfName(int index) { return "ADF" + std::to_string(index); }

AdfMethod::AdfMethod(const AdfParams& params) : PopulationMethod("adf", params) {
  const TreeParams& t = params.tree;
  KGP_ASSERT(t.initDepth <= t.maxDepth && t.mutationDepth <= t.maxDepth);
  KGP_ASSERT(t.maxSize >= 1 && t.maxSize <= kMaxTreeNodes && t.maxDepth <= kMaxTreeDepth);
  KGP_ASSERT(params.adfCount >= 1 && params.adfCount <= kMaxAdfCount);
  KGP_ASSERT(params.adfArgs >= 1 && params.adfArgs <= kMaxAdfArgs);
  KGP_ASSERT(params.adfInitDepth >= 0 && params.adfInitDepth <= params.adfMaxDepth);
  KGP_ASSERT(params.adfMaxDepth <= kMaxTreeDepth && params.adfMaxSize >= 1 && params.adfMaxSize <= kMaxTreeNodes);
  adfAlphabet_.inputs = false;
  adfAlphabet_.args = params.adfArgs;
  for (int k = 0; k < params.adfCount; ++k) resultAlphabet_.calls.push_back({k, params.adfArgs});
}

AdfProgram AdfMethod::RandomIndividual(base::Rng& rng) const {
  AdfProgram p;
  for (int k = 0; k < params_.adfCount; ++k)
    p.adfs.push_back(RandomTree(rng, params_.tree.init, params_.adfInitDepth, params_.AdfLimits(), adfAlphabet_));
  p.program = RandomProgram(rng, params_.tree.init, params_.tree.initDepth, params_.ResultLimits(), resultAlphabet_);
  return p;
}

CompiledIndividual AdfMethod::Compile(int index) {
  const AdfProgram& p = Individual(index);
  return CompileWithFunctions(p.program, p.adfs);
}

ProgramOutputs AdfMethod::Run(int index, const ProgramInputs& in) { return RunCompiled(index, in); }

ProgramOutputs AdfMethod::RunReference(int index, const ProgramInputs& in) {
  const AdfProgram& p = Individual(index);
  return EvaluateProgram(p.program, in, &p.adfs);
}

void AdfMethod::Vary(base::Rng& rng, AdfProgram* a, AdfProgram* b) const {
  if (base::Bernoulli(rng, params_.tree.crossoverProbability)) Crossover(rng, a, b);
  if (params_.tree.subtreeMutationProbability > 0) {
    for (AdfProgram* child : {a, b})
      if (base::Bernoulli(rng, params_.tree.subtreeMutationProbability)) Mutate(rng, child);
  }
}

int AdfMethod::PickBranch(base::Rng& rng, const AdfProgram& program) const {
  if (params_.branchSelection == BranchSelection::kUniform)
    return static_cast<int>(base::UniformInt(rng, static_cast<std::uint32_t>(BranchCount())));
  std::uint32_t total = 0;
  for (int k = 0; k < BranchCount(); ++k) total += static_cast<std::uint32_t>(Branch(program, k).size());
  std::uint32_t node = base::UniformInt(rng, total);
  int k = 0;
  for (; node >= Branch(program, k).size(); ++k) node -= static_cast<std::uint32_t>(Branch(program, k).size());
  return k;
}

TreeLimits AdfMethod::LimitsOf(int branch) const {
  return IsAdfBranch(branch) ? params_.AdfLimits() : params_.ResultLimits();
}

const TreeAlphabet& AdfMethod::AlphabetOf(int branch) const {
  return IsAdfBranch(branch) ? adfAlphabet_ : resultAlphabet_;
}

// The branch is chosen in the first child; the second point lies in the same branch of the
// second child, so material only moves between branches of one type.
void AdfMethod::Crossover(base::Rng& rng, AdfProgram* a, AdfProgram* b) const {
  int k = PickBranch(rng, *a);
  CrossoverTrees(rng, &Branch(a, k), &Branch(b, k), LimitsOf(k), params_.tree.crossoverPoints);
}

void AdfMethod::Mutate(base::Rng& rng, AdfProgram* program) const {
  int k = PickBranch(rng, *program);
  MutateSubtree(rng, &Branch(program, k), params_.tree.mutationDepth, LimitsOf(k), params_.tree.crossoverPoints,
                AlphabetOf(k));
}

Complexity AdfMethod::Measure(int index) const {
  const AdfProgram& p = Individual(index);
  return MeasureWithCalls({&p.program.results[0], &p.program.results[1]}, p.adfs);
}

MethodStats AdfMethod::Stats() const {
  MethodStats s;
  if (!population_.empty()) s.adfCount = params_.adfCount;
  return s;
}

std::string AdfMethod::ProgramText(int index) const {
  const AdfProgram& p = Individual(index);
  DefinedProgram d;
  for (int k = 0; k < params_.adfCount; ++k)
    d.functions.push_back({AdfName(k), params_.adfArgs, p.adfs[static_cast<std::size_t>(k)]});
  d.program = p.program;
  return FormatDefinedProgram(d);
}

bool AdfMethod::Parse(const std::string& text, AdfProgram* out, base::Diagnostics* errors) const {
  DefinedProgram parsed;
  if (!ParseDefinedProgram(text, params_.ResultLimits(), params_.AdfLimits(), &parsed, errors)) return false;
  if (!CheckDefinitions(text, params_, errors)) return false;
  out->adfs.clear();
  for (FunctionDefinition& f : parsed.functions) out->adfs.push_back(std::move(f.body));
  out->program = std::move(parsed.program);
  return true;
}

}  // namespace kgp::gp
