#include "core/gp/ma_method.h"

#include <algorithm>

#include "core/base/assert.h"
#include "core/gp/detail/method_json.h"
#include "core/gp/tree_calls.h"
#include "core/gp/tree_ops.h"
#include "core/gp/tree_text.h"

namespace kgp::gp {
namespace {

// [SECTION] Parameters ----------------------------------------------------------------------------

void ReadMaParamKeys(base::ObjectReader* r, MaParams* p) {
  ReadTreeParamKeys(r, &p->tree);
  ReadParamTable(r, kMaParamTable, p);
  if (p->compressionMinDepth > p->compressionMaxDepth)
    r->Error("compression_min_depth", "compression_min_depth " + std::to_string(p->compressionMinDepth) +
                                          " exceeds compression_max_depth " + std::to_string(p->compressionMaxDepth));
}

// [SECTION] Canonical form ------------------------------------------------------------------------

// Builds the canonical module list of `from` (see CanonicalizeModules): Place numbers a module
// after the modules its body calls, so every body calls only earlier modules.
class ModuleRenumbering {
 public:
  explicit ModuleRenumbering(const MaProgram& from) : from_(from), newIndex_(from.modules.size(), -1) {}

  MaProgram Result() {
    MaProgram out;
    out.trees = from_.trees;
    for (Tree& tree : out.trees.results) {
      PlaceCallees(tree);
      RenumberCalls(&tree, newIndex_);
    }
    out.modules = std::move(modules_);
    out.arities = std::move(arities_);
    return out;
  }

 private:
  void PlaceCallees(const Tree& tree) {
    for (const Node& n : tree)
      if (n.op == Op::kCall) Place(n.value);
  }

  void Place(int f) {
    auto old = static_cast<std::size_t>(f);
    if (newIndex_[old] >= 0) return;
    PlaceCallees(from_.modules[old]);
    Tree body = from_.modules[old];
    RenumberCalls(&body, newIndex_);
    int arity = from_.arities[old];
    for (std::size_t g = 0; g < modules_.size(); ++g) {
      if (arities_[g] != arity || modules_[g] != body) continue;
      newIndex_[old] = static_cast<int>(g);
      return;
    }
    newIndex_[old] = static_cast<int>(modules_.size());
    modules_.push_back(std::move(body));
    arities_.push_back(arity);
  }

  const MaProgram& from_;
  std::vector<int> newIndex_;  // old module index → new, −1 until placed
  FunctionTable modules_;
  std::vector<int> arities_;
};

std::string ModuleName(int index) { return "MOD" + std::to_string(index); }

// The call names and arities of the first `count` modules.
TreeSymbols ModuleSymbols(const MaProgram& program, int count) {
  TreeSymbols symbols;
  for (int i = 0; i < count; ++i)
    symbols.functions.push_back({ModuleName(i), program.arities[static_cast<std::size_t>(i)]});
  return symbols;
}

std::string ValidateModules(const MaProgram& program, const MaParams& params) {
  if (program.arities.size() != program.modules.size()) return "a module without an arity";
  if (program.ModuleCount() > params.maxModules)
    return std::to_string(program.ModuleCount()) + " modules; max_modules is " + std::to_string(params.maxModules);
  for (int i = 0; i < program.ModuleCount(); ++i) {
    int arity = program.arities[static_cast<std::size_t>(i)];
    if (arity < 0 || arity > params.maxModuleArity)
      return ModuleName(i) + " takes " + std::to_string(arity) + " arguments; max_module_arity is " +
             std::to_string(params.maxModuleArity);
    TreeSymbols symbols = ModuleSymbols(program, i);  // earlier modules only: no recursion
    symbols.argCount = arity;
    std::string problem = ValidateTree(program.modules[static_cast<std::size_t>(i)], params.BodyLimits(), symbols);
    if (!problem.empty()) return ModuleName(i) + ": " + problem;
  }
  return "";
}

// [SECTION] Operators -----------------------------------------------------------------------------

bool Chance(base::Rng& rng, double p) { return p > 0 && base::Bernoulli(rng, p); }

// Appends to *body the subtree of `host` at `index` (at `level` below the compressed root) cut
// at `depth`: a function node at that depth becomes ARG<k> and its index is appended to *cuts.
void AppendCutSubtree(const Tree& host, int index, int level, int depth, Tree* body, std::vector<int>* cuts) {
  const Node& n = host[static_cast<std::size_t>(index)];
  if (level == depth && n.arity > 0) {
    body->push_back(Terminal(Op::kArg, static_cast<std::int32_t>(cuts->size())));
    cuts->push_back(index);
    return;
  }
  for (int child : ChildIndices(host, index)) AppendCutSubtree(host, child, level + 1, depth, body, cuts);
  body->push_back(n);  // lengths are rebuilt once the body is complete
}

// A call of `module` over the subtrees of `host` rooted at `arguments`.
Tree CallOver(const Tree& host, const std::vector<int>& arguments, int module) {
  Tree call;
  for (int a : arguments) call.insert(call.end(), host.begin() + SubtreeStart(host, a), host.begin() + a + 1);
  AppendFunction(&call, Op::kCall, static_cast<int>(arguments.size()), module);
  return call;
}

// The `k`-th node (0-based, m1 first) of the result trees that satisfies `is`.
template <typename Predicate>
void NthNode(const TreeProgram& trees, std::uint32_t k, Predicate is, int* tree, int* index) {
  for (int t = 0; t < 2; ++t) {
    const Tree& nodes = trees.results[static_cast<std::size_t>(t)];
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (!is(nodes[i]) || k-- != 0) continue;
      *tree = t;
      *index = static_cast<int>(i);
      return;
    }
  }
  KGP_ASSERT(false);
}

template <typename Predicate>
std::uint32_t CountNodes(const TreeProgram& trees, Predicate is) {
  std::uint32_t count = 0;
  for (const Tree& t : trees.results) count += static_cast<std::uint32_t>(std::count_if(t.begin(), t.end(), is));
  return count;
}

bool IsFunction(const Node& n) { return n.arity > 0; }
bool IsCall(const Node& n) { return n.op == Op::kCall; }

// Up to kOperatorAttempts times, `apply(tree, index)` at a node of `trees` drawn uniformly
// among those that satisfy `is`, until it succeeds; `apply` changes nothing when it fails.
// False if no node qualifies or no attempt succeeded.
template <typename Predicate, typename Apply>
bool ApplyAtRandomNode(base::Rng& rng, const TreeProgram& trees, Predicate is, Apply apply) {
  std::uint32_t count = CountNodes(trees, is);
  if (count == 0) return false;
  for (int attempt = 0; attempt < kOperatorAttempts; ++attempt) {
    int tree = 0, index = 0;
    NthNode(trees, base::UniformInt(rng, count), is, &tree, &index);
    if (apply(tree, index)) return true;
  }
  return false;
}

// `host` with the subtree at `index` of result tree `tree` replaced by `donor`'s subtree at
// `donorIndex`, owning copies of the donor's modules (numbered after its own), canonical.
MaProgram Graft(const MaProgram& host, int tree, int index, const MaProgram& donor, int donorIndex) {
  MaProgram child = host;
  std::vector<int> shifted(donor.modules.size());
  for (std::size_t f = 0; f < shifted.size(); ++f) shifted[f] = host.ModuleCount() + static_cast<int>(f);
  for (std::size_t f = 0; f < donor.modules.size(); ++f) {
    child.modules.push_back(donor.modules[f]);
    RenumberCalls(&child.modules.back(), shifted);
    child.arities.push_back(donor.arities[f]);
  }
  const Tree& from = donor.trees.results[static_cast<std::size_t>(tree)];
  Tree piece(from.begin() + SubtreeStart(from, donorIndex), from.begin() + donorIndex + 1);
  RenumberCalls(&piece, shifted);
  Tree& target = child.trees.results[static_cast<std::size_t>(tree)];
  target = ReplaceSubtree(target, index, piece, static_cast<int>(piece.size()) - 1);
  CanonicalizeModules(&child);
  return child;
}

bool Fits(const MaProgram& child, int tree, const MaParams& params) {
  const Tree& t = child.trees.results[static_cast<std::size_t>(tree)];
  return static_cast<int>(t.size()) <= params.tree.maxSize && TreeDepth(t) <= params.tree.maxDepth &&
         child.ModuleCount() <= params.maxModules;
}

// [SECTION] Text ----------------------------------------------------------------------------------

// The module limits, checked on the definitions as written.
bool CheckDefinitions(const std::vector<FunctionDefinition>& functions, const MaParams& params,
                      base::Diagnostics* errors) {
  if (static_cast<int>(functions.size()) > params.maxModules) {
    errors->push_back(ErrorAtName(functions[static_cast<std::size_t>(params.maxModules)],
                                  "more than " + std::to_string(params.maxModules) + " modules (max_modules)"));
    return false;
  }
  for (const FunctionDefinition& f : functions) {
    if (f.arity <= params.maxModuleArity) continue;
    errors->push_back(ErrorAtName(f, f.name + " takes " + std::to_string(f.arity) +
                                         " arguments; max_module_arity is " + std::to_string(params.maxModuleArity)));
    return false;
  }
  return true;
}

}  // namespace

// [SECTION] Parameters ----------------------------------------------------------------------------

bool ReadParams(const base::Json& json, const std::string& path, MaParams* out, base::Diagnostics* errors) {
  return ReadParamsOver(json, path, ReadMaParamKeys, out, errors);
}

base::Json ParamsJson(const MaParams& params) {
  return ParamTableJson(kMaParamTable, params, ParamsJson(params.tree));
}

// [SECTION] Individuals ---------------------------------------------------------------------------

void CanonicalizeModules(MaProgram* program) { *program = ModuleRenumbering(*program).Result(); }

std::string ValidateMaProgram(const MaProgram& program, const MaParams& params) {
  std::string problem = ValidateModules(program, params);
  if (!problem.empty()) return problem;
  problem = ValidateProgram(program.trees, params.tree.Limits(), ModuleSymbols(program, program.ModuleCount()));
  if (!problem.empty()) return problem;
  MaProgram canonical = program;
  CanonicalizeModules(&canonical);
  if (canonical != program) return "the modules are not in canonical form (unused, repeated or out of order)";
  return "";
}

Complexity MeasureMaProgram(const MaProgram& program) {
  return MeasureWithCalls({&program.trees.results[0], &program.trees.results[1]}, program.modules);
}

// [SECTION] Operators -----------------------------------------------------------------------------

bool CompressAt(MaProgram* program, int tree, int index, int depth, const MaParams& params) {
  const Tree& host = program->trees.results[static_cast<std::size_t>(tree)];
  KGP_ASSERT(host[static_cast<std::size_t>(index)].arity > 0 && depth >= 1);
  Tree body;
  std::vector<int> cuts;
  AppendCutSubtree(host, index, 0, depth, &body, &cuts);
  if (static_cast<int>(cuts.size()) > params.maxModuleArity) return false;
  RecomputeLengths(&body);
  MaProgram result = *program;
  Tree call = CallOver(host, cuts, result.ModuleCount());
  Tree& target = result.trees.results[static_cast<std::size_t>(tree)];
  target = ReplaceSubtree(target, index, call, static_cast<int>(call.size()) - 1);
  result.modules.push_back(std::move(body));
  result.arities.push_back(static_cast<int>(cuts.size()));
  CanonicalizeModules(&result);  // may merge the new module with an identical one
  if (result.ModuleCount() > params.maxModules) return false;
  *program = std::move(result);
  return true;
}

bool Compress(base::Rng& rng, MaProgram* program, const MaParams& params) {
  return ApplyAtRandomNode(rng, program->trees, IsFunction, [&](int tree, int index) {
    int depth = base::UniformIntRange(rng, params.compressionMinDepth, params.compressionMaxDepth);
    return CompressAt(program, tree, index, depth, params);
  });
}

bool ExpandAt(MaProgram* program, int tree, int index, const TreeLimits& limits) {
  Tree& target = program->trees.results[static_cast<std::size_t>(tree)];
  const Node& call = target[static_cast<std::size_t>(index)];
  KGP_ASSERT(call.op == Op::kCall);
  if (!ExpandCall(&target, index, program->modules[static_cast<std::size_t>(call.value)], limits)) return false;
  CanonicalizeModules(program);
  return true;
}

bool Expand(base::Rng& rng, MaProgram* program, const TreeLimits& limits) {
  return ApplyAtRandomNode(rng, program->trees, IsCall,
                           [&](int tree, int index) { return ExpandAt(program, tree, index, limits); });
}

bool CrossoverMa(base::Rng& rng, MaProgram* a, MaProgram* b, const MaParams& params) {
  // The draws of CrossoverPrograms, so that individuals without modules cross exactly as in
  // the tree method; the limits are checked on the built children because they include the
  // module count.
  auto k = static_cast<int>(base::UniformInt(rng, 2));
  const auto tree = static_cast<std::size_t>(k);
  for (int attempt = 0; attempt < kOperatorAttempts; ++attempt) {
    int i = SelectPoint(rng, a->trees.results[tree], params.tree.crossoverPoints);
    int j = SelectPoint(rng, b->trees.results[tree], params.tree.crossoverPoints);
    MaProgram childA = Graft(*a, k, i, *b, j);
    MaProgram childB = Graft(*b, k, j, *a, i);
    if (!Fits(childA, k, params) || !Fits(childB, k, params)) continue;
    *a = std::move(childA);
    *b = std::move(childB);
    return true;
  }
  return false;
}

MaRates BaseRates(const MaParams& params) { return {params.compressionProbability, params.expansionProbability}; }

MaRates NeedBasedRates(const MaParams& params, double entropy, double meanSize, double meanEc) {
  double diversity = std::min(1.0, std::max(0.0, entropy) / params.adaptiveEntropyThreshold);
  double hidden = meanEc > 0 ? std::max(0.0, 1 - meanSize / meanEc) : 0;
  double need = std::max(1 - diversity, hidden);
  MaRates rates;
  rates.compression = params.compressionProbability * (1 - need);
  rates.expansion = std::max(params.expansionProbability, params.compressionProbability * need);
  return rates;
}

// [SECTION] Text ----------------------------------------------------------------------------------

std::string FormatMaProgram(const MaProgram& program) {
  DefinedProgram defined;
  for (int i = 0; i < program.ModuleCount(); ++i) {
    auto f = static_cast<std::size_t>(i);
    defined.functions.push_back({ModuleName(i), program.arities[f], program.modules[f]});
  }
  defined.program = program.trees;
  return FormatDefinedProgram(defined);
}

bool ParseMaProgram(std::string_view text, const MaParams& params, MaProgram* out, base::Diagnostics* errors) {
  DefinedProgram defined;
  if (!ParseDefinedProgram(text, params.tree.Limits(), params.BodyLimits(), &defined, errors)) return false;
  if (!CheckDefinitions(defined.functions, params, errors)) return false;
  MaProgram program;
  program.trees = std::move(defined.program);
  for (FunctionDefinition& f : defined.functions) {
    program.modules.push_back(std::move(f.body));
    program.arities.push_back(f.arity);
  }
  CanonicalizeModules(&program);
  const std::string problem = EvaluationalComplexityProblem(MeasureMaProgram(program));
  if (!problem.empty()) {
    errors->push_back(base::TextError(1, 1, problem));
    return false;
  }
  *out = std::move(program);
  return true;
}

// [SECTION] The method ----------------------------------------------------------------------------

MaMethod::MaMethod(const MaParams& params) : PopulationMethod("ma", params), rates_(BaseRates(params)) {
  const TreeParams& t = params.tree;
  KGP_ASSERT(t.initDepth <= t.maxDepth && t.mutationDepth <= t.maxDepth);
  KGP_ASSERT(t.maxSize >= 1 && t.maxSize <= kMaxTreeNodes && t.maxDepth <= kMaxTreeDepth);
  KGP_ASSERT(params.compressionMinDepth >= 1 && params.compressionMinDepth <= params.compressionMaxDepth);
  KGP_ASSERT(params.maxModuleArity <= kMaxModuleArityLimit && params.adaptiveEntropyThreshold > 0);
}

MaProgram MaMethod::RandomIndividual(base::Rng& rng) const {
  MaProgram p;
  p.trees = RandomProgram(rng, params_.tree.init, params_.tree.initDepth, params_.tree.Limits());
  return p;
}

void MaMethod::Restart(int) { rates_ = BaseRates(params_); }

CompiledIndividual MaMethod::Compile(int index) {
  const MaProgram& p = Individual(index);
  return CompileWithFunctions(p.trees, p.modules);
}

ProgramOutputs MaMethod::Run(int index, const ProgramInputs& in) { return RunCompiled(index, in); }

ProgramOutputs MaMethod::RunReference(int index, const ProgramInputs& in) {
  const MaProgram& p = Individual(index);
  return EvaluateProgram(p.trees, in, &p.modules);
}

void MaMethod::Vary(base::Rng& rng, MaProgram* a, MaProgram* b) const {
  if (base::Bernoulli(rng, params_.tree.crossoverProbability)) CrossoverMa(rng, a, b, params_);
  MutateChild(rng, a);
  MutateChild(rng, b);
}

// An operator whose probability is 0 draws nothing, so with compression and expansion off the
// method makes exactly the tree method's draws.
void MaMethod::MutateChild(base::Rng& rng, MaProgram* child) const {
  const TreeParams& t = params_.tree;
  if (Chance(rng, t.subtreeMutationProbability)) {
    MutateProgram(rng, &child->trees, t.mutationDepth, t.Limits(), t.crossoverPoints);
    CanonicalizeModules(child);  // the replaced subtree may have held the last call of a module
  }
  if (Chance(rng, rates_.compression)) Compress(rng, child, params_);
  if (Chance(rng, rates_.expansion)) Expand(rng, child, t.Limits());
}

void MaMethod::EndGeneration(base::Rng&, const std::vector<double>&, double entropy, std::vector<int>*) {
  if (!params_.adaptiveRates || population_.empty()) return;
  double size = 0, ec = 0;
  for (const MaProgram& p : population_) {
    Complexity c = MeasureMaProgram(p);
    size += c.size;
    ec += c.evaluational;
  }
  const auto n = static_cast<double>(population_.size());
  rates_ = NeedBasedRates(params_, entropy, size / n, ec / n);
}

Complexity MaMethod::Measure(int index) const { return MeasureMaProgram(Individual(index)); }

MethodStats MaMethod::Stats() const {
  MethodStats s;
  if (population_.empty()) return s;
  double modules = 0;
  for (const MaProgram& p : population_) modules += p.ModuleCount();
  s.modulesPerIndividual = modules / static_cast<double>(population_.size());
  return s;
}

std::string MaMethod::ProgramText(int index) const { return FormatMaProgram(Individual(index)); }

bool MaMethod::Parse(const std::string& text, MaProgram* out, base::Diagnostics* errors) const {
  return ParseMaProgram(text, params_, out, errors);
}

void MaMethod::WriteSavedKeys(base::Json* saved) const {
  if (params_.adaptiveRates) (*saved)["rates"] = {{"compression", rates_.compression}, {"expansion", rates_.expansion}};
}

SavedKeys MaMethod::ReadSavedKeys() {
  return {{"rates"}, nullptr, [this](base::ObjectReader* r, std::size_t) { ReadRates(r); }};
}

void MaMethod::ReadRates(base::ObjectReader* reader) {
  const base::Json* rates = reader->Get("rates");
  if (!rates && params_.adaptiveRates)
    return reader->Error("", "missing 'rates': a population with adaptive_rates saves them");
  if (!rates) return;
  if (!params_.adaptiveRates) return reader->Error("rates", "rates are saved only with the adaptive_rates option");
  base::ObjectReader r(*rates, reader->PathOf("rates"), reader->Errors());
  if (!r.Ok()) return;
  if (r.Require("compression")) r.Number("compression", &rates_.compression, 0, 1);
  if (r.Require("expansion")) r.Number("expansion", &rates_.expansion, 0, 1);
}

}  // namespace kgp::gp
