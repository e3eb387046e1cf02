#include "core/gp/arl_method.h"

#include <algorithm>
#include <array>
#include <limits>

#include "core/base/assert.h"
#include "core/gp/detail/method_json.h"
#include "core/gp/detail/population_io.h"
#include "core/gp/tree_calls.h"
#include "core/gp/tree_text.h"

namespace kgp::gp {

// [SECTION] Parameters ---------------------------------------------------------------------

namespace {

// Entropy over 20 bins is at most ln 20 ≈ 2.996: a threshold of 3 starts an epoch every
// generation.
constexpr double kMaxEntropyThreshold = 3;

void ReadArlParamKeys(base::ObjectReader* r, ArlParams* p) {
  ReadTreeParamKeys(r, &p->tree);
  r->Number("entropy_threshold", &p->entropyThreshold, 0, kMaxEntropyThreshold);
  r->Int("block_height", &p->blockHeight, 2, kMaxTreeDepth + 1);
  r->Int("blocks_per_epoch", &p->blocksPerEpoch, 0, 64);
  r->Int("max_arity", &p->maxArity, 1, 64);
  r->Int("max_functions", &p->maxFunctions, 0, 256);
  r->Number("replace_fraction", &p->replaceFraction, 0, 1);
  r->Int("utility", &p->utility, 1, 1000000);
  r->Bool("replace_block", &p->replaceBlock);
  r->Bool("dynamic_threshold", &p->dynamicThreshold);
  r->Number("dynamic_fraction", &p->dynamicFraction, 0, 1);
  if (p->blockHeight - 1 > p->tree.maxDepth)
    r->Error("block_height", "blocks of height " + std::to_string(p->blockHeight) + " (depth " +
                                 std::to_string(p->blockHeight - 1) + ") do not fit in max_depth " +
                                 std::to_string(p->tree.maxDepth));
}

}  // namespace

bool ReadArlParams(const base::Json& json, const std::string& path, ArlParams* out, base::Diagnostics* errors) {
  return ReadParamsOver(json, path, ReadArlParamKeys, out, errors);
}

base::Json ArlParamsJson(const ArlParams& p) {
  base::Json j = base::Json::object();
  WriteTreeParamKeys(p.tree, &j);
  j["entropy_threshold"] = p.entropyThreshold;
  j["block_height"] = p.blockHeight;
  j["blocks_per_epoch"] = p.blocksPerEpoch;
  j["max_arity"] = p.maxArity;
  j["max_functions"] = p.maxFunctions;
  j["replace_fraction"] = p.replaceFraction;
  j["utility"] = p.utility;
  j["replace_block"] = p.replaceBlock;
  j["dynamic_threshold"] = p.dynamicThreshold;
  j["dynamic_fraction"] = p.dynamicFraction;
  return j;
}

// [SECTION] Blocks and function bodies -------------------------------------------------------

namespace {

std::string FunctionName(int id) { return "F" + std::to_string(id); }

// Height of the subtree rooted at every node (0 for a terminal).
std::vector<int> SubtreeHeights(const Tree& tree) {
  std::vector<int> heights(tree.size()), pending;
  for (std::size_t i = 0; i < tree.size(); ++i) {
    int h = 0;
    for (int c = 0; c < tree[i].arity; ++c) {
      h = std::max(h, pending.back() + 1);
      pending.pop_back();
    }
    heights[i] = h;
    pending.push_back(h);
  }
  return heights;
}

// A subtree of an individual generalised into a function body: the k-th terminal occurrence
// (in postfix order) became ARGk, and `args` holds the terminals it replaced, in order.
struct Block {
  int tree = 0;   // result tree of the source individual
  int root = 0;   // the block's root index in that tree
  Tree body;
  Tree args;
};

Block Generalise(const Tree& tree, int treeIndex, int root) {
  Block b;
  b.tree = treeIndex;
  b.root = root;
  b.body.assign(tree.begin() + SubtreeStart(tree, root), tree.begin() + root + 1);
  for (Node& n : b.body) {
    if (n.arity > 0) continue;  // calls always have arguments: every leaf is a terminal
    b.args.push_back(n);
    n = Terminal(Op::kArg, static_cast<std::int32_t>(b.args.size() - 1));
  }
  return b;
}

// The call that computes what the block computed: its terminals, then a call of `function`.
Tree CallOf(const Block& b, int function) {
  Tree call = b.args;
  AppendFunction(&call, Op::kCall, static_cast<int>(b.args.size()), function);
  return call;
}

// Index of the function with body `body`, or −1.
int FindBody(const FunctionTable& functions, const Tree& body) {
  auto it = std::find(functions.begin(), functions.end(), body);
  return it == functions.end() ? -1 : static_cast<int>(it - functions.begin());
}

// Whether `body`, with every call expanded recursively, stays within `limits`. Every body
// uses each of its parameters and is more than a lone parameter (BodyProblem), so expanding
// a call never makes a tree smaller or shallower: a body whose full expansion fits stays
// within the limits whichever of its calls are inlined, which is what lets a removed
// function always be inlined into the functions that call it.
bool ExpandsWithin(const Tree& body, const FunctionTable& functions, const TreeLimits& limits) {
  Tree work = body;
  for (;;) {
    auto last = std::find_if(work.rbegin(), work.rend(), [](const Node& n) { return n.op == Op::kCall; });
    if (last == work.rend()) return true;
    int index = static_cast<int>(work.rend() - last) - 1;
    const Tree& callee = functions[static_cast<std::size_t>(work[static_cast<std::size_t>(index)].value)];
    if (!ExpandCall(&work, index, callee, limits)) return false;
  }
}

// Why `body` (with `arity` parameters, calling only functions in `functions`) cannot join the
// function set, or "" if it can. `name` is how messages call it.
std::string BodyProblem(const std::string& name, const Tree& body, int arity, const FunctionTable& functions,
                        const ArlParams& params) {
  if (arity < 1 || arity > params.maxArity)
    return name + " has " + std::to_string(arity) + " parameters; ARL functions take 1 to " +
           std::to_string(params.maxArity) + " (max_arity)";
  if (body.size() == 1) return name + " is a lone parameter";
  std::vector<bool> usedArgs(static_cast<std::size_t>(arity), false);
  for (const Node& n : body)
    if (n.op == Op::kArg) usedArgs[static_cast<std::size_t>(n.value)] = true;
  for (int a = 0; a < arity; ++a)
    if (!usedArgs[static_cast<std::size_t>(a)]) return name + " does not use its parameter ARG" + std::to_string(a);
  const TreeLimits limits = params.tree.Limits();
  if (!ExpandsWithin(body, functions, limits))
    return "the body of " + name + " with every call expanded exceeds max_depth " + std::to_string(limits.maxDepth) +
           " or max_size " + std::to_string(limits.maxSize);
  return "";
}

// The distinct blocks of `params.blockHeight` node levels (depth blockHeight − 1) in `program`
// whose generalisation could join the function set, m1's first, each in postfix order.
std::vector<Block> CandidateBlocks(const TreeProgram& program, const FunctionTable& functions,
                                   const ArlParams& params) {
  std::vector<Block> blocks;
  for (int k = 0; k < 2; ++k) {
    const Tree& tree = program.results[static_cast<std::size_t>(k)];
    std::vector<int> heights = SubtreeHeights(tree);
    for (int i = 0; i < static_cast<int>(tree.size()); ++i) {
      if (heights[static_cast<std::size_t>(i)] != params.blockHeight - 1) continue;
      Block b = Generalise(tree, k, i);
      bool seen = std::any_of(blocks.begin(), blocks.end(), [&](const Block& o) { return o.body == b.body; });
      if (seen || FindBody(functions, b.body) >= 0) continue;
      if (!BodyProblem("", b.body, static_cast<int>(b.args.size()), functions, params).empty()) continue;
      blocks.push_back(std::move(b));
    }
  }
  return blocks;
}

// `count` of `items` drawn uniformly without replacement, in the order drawn.
template <typename T>
std::vector<T> DrawWithoutReplacement(base::Rng& rng, std::vector<T> items, int count) {
  count = std::min(count, static_cast<int>(items.size()));
  for (int k = 0; k < count; ++k) {
    auto pick = static_cast<std::size_t>(k) + base::UniformInt(rng, static_cast<std::uint32_t>(items.size()) - k);
    std::swap(items[static_cast<std::size_t>(k)], items[pick]);
  }
  items.resize(static_cast<std::size_t>(count));
  return items;
}

// A function set being assembled (program text merged into a copy of the global set).
struct FunctionSet {
  FunctionTable functions;
  std::vector<ArlFunction> info;
  int nextId = 0;
};

// The id a name of the form F<id> asks for, or −1.
int IdFromName(const std::string& name) {
  std::int32_t id = -1;
  return IndexedName(name, "F", std::numeric_limits<std::int32_t>::max(), &id) ? id : -1;
}

// Adds definition `d` (its calls numbered as in the text; `global` maps the text's earlier
// definitions into *set) unless an identical body is there already. Returns its index in
// *set, or −1 with *problem set. A new function keeps the text's F<id> name when that id is
// free, so a program's own text reads back unchanged.
int MergeDefinition(const FunctionDefinition& d, const std::vector<int>& global, const ArlParams& params,
                    FunctionSet* set, std::string* problem) {
  Tree body = d.body;
  RenumberCalls(&body, global);
  int existing = FindBody(set->functions, body);
  if (existing >= 0 && set->info[static_cast<std::size_t>(existing)].arity == d.arity) return existing;
  *problem = BodyProblem(d.name, body, d.arity, set->functions, params);
  if (problem->empty() && static_cast<int>(set->functions.size()) >= params.maxFunctions)
    *problem = "the function set is full (" + std::to_string(params.maxFunctions) + " functions, max_functions)";
  if (!problem->empty()) return -1;
  int id = IdFromName(d.name);
  bool taken = std::any_of(set->info.begin(), set->info.end(), [id](const ArlFunction& f) { return f.id == id; });
  if (id < 0 || taken) id = set->nextId;
  set->nextId = std::max(set->nextId, id + 1);
  set->functions.push_back(std::move(body));
  set->info.push_back({id, d.arity, params.utility, false});
  return static_cast<int>(set->functions.size()) - 1;
}

}  // namespace

// [SECTION] Construction, evaluation, breeding ------------------------------------------------

ArlMethod::ArlMethod(const ArlParams& params) : params_(params) {
  const TreeParams& t = params.tree;
  KGP_ASSERT(t.initDepth <= t.maxDepth && t.mutationDepth <= t.maxDepth);
  KGP_ASSERT(params.blockHeight >= 2 && params.blockHeight - 1 <= t.maxDepth);
  KGP_ASSERT(t.maxSize >= 1 && t.maxSize <= kMaxTreeNodes && t.maxDepth <= kMaxTreeDepth);
  KGP_ASSERT(params.maxArity >= 1 && params.maxFunctions >= 0 && params.utility >= 1);
}

void ArlMethod::Initialize(base::Rng& rng, int size) {
  KGP_ASSERT(size >= 0);
  functions_.clear();
  info_.clear();
  RefreshSymbols();
  nextId_ = 0;
  epochs_ = 0;
  peakEntropy_ = 0;
  population_.clear();
  population_.reserve(static_cast<std::size_t>(size));
  for (int i = 0; i < size; ++i) population_.push_back(Newcomer(rng));
  bredChild_.assign(static_cast<std::size_t>(size), false);
  parentFitness_.assign(static_cast<std::size_t>(size), 0);
}

TreeProgram ArlMethod::Newcomer(base::Rng& rng) const {
  return RandomProgram(rng, params_.tree.init, params_.tree.initDepth, params_.tree.Limits(), alphabet_);
}

void ArlMethod::RefreshSymbols() {
  symbols_ = {};
  alphabet_ = {};
  for (std::size_t f = 0; f < info_.size(); ++f) {
    symbols_.functions.push_back({FunctionName(info_[f].id), info_[f].arity});
    alphabet_.calls.push_back({static_cast<int>(f), info_[f].arity});
  }
}

ProgramOutputs ArlMethod::Run(int index, const ProgramInputs& in) {
  return EvaluateProgram(Individual(index), in, &functions_);
}

void ArlMethod::MarkUsed(const TreeProgram& program) {
  std::vector<bool> reached(functions_.size(), false);
  for (const Tree& tree : program.results) MarkReachable(tree, functions_, &reached);
  for (std::size_t f = 0; f < reached.size(); ++f)
    if (reached[f]) info_[f].used = true;
}

void ArlMethod::Breed(base::Rng& rng, int winnerA, int winnerB, int loserA, int loserB,
                      const BreedingContext& context) {
  const TreeProgram& parentA = Individual(winnerA);
  const TreeProgram& parentB = Individual(winnerB);
  MarkUsed(parentA);
  MarkUsed(parentB);
  TreeProgram a = parentA, b = parentB;
  const TreeParams& t = params_.tree;
  if (base::Bernoulli(rng, t.crossoverProbability)) CrossoverPrograms(rng, &a, &b, t.Limits(), t.crossoverPoints);
  if (t.subtreeMutationProbability > 0) {
    for (TreeProgram* child : {&a, &b})
      if (base::Bernoulli(rng, t.subtreeMutationProbability))
        MutateProgram(rng, child, t.mutationDepth, t.Limits(), t.crossoverPoints, alphabet_);
  }
  // Differential fitness is measured against the least fit parent; a plain copy of a parent
  // carries no new combination of blocks and is no candidate.
  const double leastFit = std::min(context.winnerStandardized[0], context.winnerStandardized[1]);
  for (auto [slot, child] : {std::pair{loserA, &a}, std::pair{loserB, &b}}) {
    bredChild_[static_cast<std::size_t>(slot)] = *child != parentA && *child != parentB;
    parentFitness_[static_cast<std::size_t>(slot)] = leastFit;
  }
  population_[static_cast<std::size_t>(loserA)] = std::move(a);
  population_[static_cast<std::size_t>(loserB)] = std::move(b);
}

// [SECTION] Generations: utility, removal, epochs --------------------------------------------

void ArlMethod::EndGeneration(base::Rng& rng, const std::vector<double>& standardizedFitness, double entropy,
                              std::vector<int>* replaced) {
  KGP_ASSERT(standardizedFitness.size() == population_.size());
  std::vector<int> failed;  // individuals a removed function could not be inlined into
  AgeFunctions(&failed);
  for (int i : failed) {
    population_[static_cast<std::size_t>(i)] = Newcomer(rng);
    bredChild_[static_cast<std::size_t>(i)] = false;
    replaced->push_back(i);
  }
  if (EpochDue(entropy)) StartEpoch(rng, standardizedFitness, failed, replaced);
  std::fill(bredChild_.begin(), bredChild_.end(), false);
  for (ArlFunction& f : info_) f.used = false;
}

void ArlMethod::AgeFunctions(std::vector<int>* failed) {
  // From the newest down: a removal renumbers only the functions after it.
  for (int f = static_cast<int>(info_.size()) - 1; f >= 0; --f) {
    ArlFunction& info = info_[static_cast<std::size_t>(f)];
    info.utility = info.used ? params_.utility : info.utility - 1;
    if (info.utility <= 0) RemoveFunction(f, failed);
  }
}

void ArlMethod::RemoveFunction(int function, std::vector<int>* failed) {
  const Tree body = functions_[static_cast<std::size_t>(function)];
  const TreeLimits limits = params_.tree.Limits();
  // Only later functions can call it, and their expansion always fits (see ExpandsWithin).
  for (std::size_t g = static_cast<std::size_t>(function) + 1; g < functions_.size(); ++g) {
    bool inlined = InlineFunction(&functions_[g], function, body, limits);
    KGP_ASSERT(inlined);
    (void)inlined;
  }
  for (std::size_t i = 0; i < population_.size(); ++i) {
    std::array<Tree, 2>& trees = population_[i].results;
    std::array<Tree, 2> work = trees;
    if (InlineFunction(&work[0], function, body, limits) && InlineFunction(&work[1], function, body, limits)) {
      trees = std::move(work);
      continue;
    }
    // Too big once expanded: a placeholder without calls until a newcomer takes the slot.
    trees = {Tree{Terminal(Op::kConst, 0)}, Tree{Terminal(Op::kConst, 0)}};
    failed->push_back(static_cast<int>(i));
  }
  functions_.erase(functions_.begin() + function);
  info_.erase(info_.begin() + function);
  std::vector<int> newIndex(functions_.size() + 1);
  for (int f = 0; f < static_cast<int>(newIndex.size()); ++f)
    newIndex[static_cast<std::size_t>(f)] = f < function ? f : (f == function ? -1 : f - 1);
  for (Tree& b : functions_) RenumberCalls(&b, newIndex);
  for (TreeProgram& p : population_)
    for (Tree& tree : p.results) RenumberCalls(&tree, newIndex);
  RefreshSymbols();
}

bool ArlMethod::EpochDue(double entropy) {
  if (!params_.dynamicThreshold) return entropy < params_.entropyThreshold;
  bool due = entropy < params_.dynamicFraction * peakEntropy_;
  peakEntropy_ = due ? 0 : std::max(peakEntropy_, entropy);
  return due;
}

void ArlMethod::StartEpoch(base::Rng& rng, const std::vector<double>& standardizedFitness,
                           const std::vector<int>& fresh, std::vector<int>* replaced) {
  ++epochs_;
  int source = MostPromising(standardizedFitness);
  if (source >= 0) DiscoverFunctions(rng, source);
  ReplaceWorst(rng, standardizedFitness, source, fresh, replaced);
}

int ArlMethod::MostPromising(const std::vector<double>& standardizedFitness) const {
  int best = -1;
  double bestGain = 0;  // only a positive differential fitness is promising
  for (std::size_t i = 0; i < population_.size(); ++i) {
    if (!bredChild_[i]) continue;
    double gain = standardizedFitness[i] - parentFitness_[i];
    if (gain > bestGain) {  // ties: the lowest index
      bestGain = gain;
      best = static_cast<int>(i);
    }
  }
  return best;
}

void ArlMethod::DiscoverFunctions(base::Rng& rng, int source) {
  int room = std::min(params_.blocksPerEpoch, params_.maxFunctions - static_cast<int>(functions_.size()));
  if (room <= 0) return;
  TreeProgram& program = population_[static_cast<std::size_t>(source)];
  std::vector<Block> chosen = DrawWithoutReplacement(rng, CandidateBlocks(program, functions_, params_), room);
  std::vector<std::pair<const Block*, int>> calls;  // each block and its new function
  for (const Block& b : chosen) {
    calls.push_back({&b, static_cast<int>(functions_.size())});
    functions_.push_back(b.body);
    info_.push_back({nextId_++, static_cast<int>(b.args.size()), params_.utility, false});
  }
  RefreshSymbols();
  if (!params_.replaceBlock) return;
  // Blocks of one height never nest; replacing the later ones first keeps the earlier indices.
  std::sort(calls.begin(), calls.end(), [](const auto& x, const auto& y) {
    return x.first->tree != y.first->tree ? x.first->tree < y.first->tree : x.first->root > y.first->root;
  });
  for (const auto& [block, function] : calls) {
    Tree& tree = program.results[static_cast<std::size_t>(block->tree)];
    Tree call = CallOf(*block, function);
    tree = ReplaceSubtree(tree, block->root, call, static_cast<int>(call.size()) - 1);
  }
}

void ArlMethod::ReplaceWorst(base::Rng& rng, const std::vector<double>& standardizedFitness, int keep,
                             const std::vector<int>& fresh, std::vector<int>* replaced) {
  const int n = PopulationSize();
  int count = static_cast<int>(params_.replaceFraction * n + 0.5);
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return standardizedFitness[static_cast<std::size_t>(a)] < standardizedFitness[static_cast<std::size_t>(b)];
  });
  for (int i : order) {
    if (count == 0) break;
    if (i == keep || std::find(fresh.begin(), fresh.end(), i) != fresh.end()) continue;
    population_[static_cast<std::size_t>(i)] = Newcomer(rng);
    replaced->push_back(i);
    --count;
  }
}

// [SECTION] Measures and text -----------------------------------------------------------------

Complexity ArlMethod::Measure(int index) const {
  const TreeProgram& p = Individual(index);
  return MeasureWithCalls({&p.results[0], &p.results[1]}, functions_);
}

MethodStats ArlMethod::Stats() const {
  MethodStats s;
  s.functionSetSize = static_cast<double>(functions_.size());
  s.epochs = epochs_;
  return s;
}

std::string ArlMethod::ProgramText(int index) const {
  const TreeProgram& p = Individual(index);
  std::vector<bool> reached(functions_.size(), false);
  for (const Tree& tree : p.results) MarkReachable(tree, functions_, &reached);
  std::vector<int> local(functions_.size(), -1);
  DefinedProgram out;
  for (std::size_t f = 0; f < functions_.size(); ++f) {
    if (!reached[f]) continue;
    local[f] = static_cast<int>(out.functions.size());
    FunctionDefinition d{FunctionName(info_[f].id), info_[f].arity, functions_[f]};
    RenumberCalls(&d.body, local);  // a body calls only earlier functions, already numbered
    out.functions.push_back(std::move(d));
  }
  out.program = p;
  for (Tree& tree : out.program.results) RenumberCalls(&tree, local);
  return FormatDefinedProgram(out);
}

bool ArlMethod::SetProgramText(int index, const std::string& text, base::Diagnostics* errors) {
  KGP_ASSERT(index >= 0 && index < PopulationSize());
  DefinedProgram parsed;
  const TreeLimits limits = params_.tree.Limits();
  if (!ParseDefinedProgram(text, limits, limits, &parsed, errors)) return false;
  // Merge into a copy of the set; commit only when every definition fits.
  FunctionSet set{functions_, info_, nextId_};
  std::vector<int> global(parsed.functions.size());
  for (std::size_t k = 0; k < parsed.functions.size(); ++k) {
    std::string problem;
    global[k] = MergeDefinition(parsed.functions[k], global, params_, &set, &problem);
    if (global[k] < 0) {
      errors->push_back(ErrorAtName(parsed.functions[k], problem));
      return false;
    }
  }
  for (Tree& tree : parsed.program.results) RenumberCalls(&tree, global);
  functions_ = std::move(set.functions);
  info_ = std::move(set.info);
  nextId_ = set.nextId;
  RefreshSymbols();
  population_[static_cast<std::size_t>(index)] = std::move(parsed.program);
  bredChild_[static_cast<std::size_t>(index)] = false;
  return true;
}

const TreeProgram& ArlMethod::Individual(int index) const {
  KGP_ASSERT(index >= 0 && index < PopulationSize());
  return population_[static_cast<std::size_t>(index)];
}

// [SECTION] Saving and loading ----------------------------------------------------------------

base::Json ArlMethod::Save() const {
  std::vector<std::string> texts;
  for (const TreeProgram& p : population_) texts.push_back(FormatTreeProgram(p, symbols_));
  base::Json j = PopulationJson(Name(), texts);
  base::Json functions = base::Json::array();
  for (std::size_t f = 0; f < functions_.size(); ++f) {
    const ArlFunction& i = info_[f];
    functions.push_back({{"id", i.id}, {"arity", i.arity}, {"body", FormatTree(functions_[f], symbols_)},
                         {"utility", i.utility}, {"used", i.used}});
  }
  base::Json children = base::Json::array();
  for (std::size_t i = 0; i < bredChild_.size(); ++i)
    if (bredChild_[i]) children.push_back({{"slot", i}, {"parent_fitness", parentFitness_[i]}});
  j["functions"] = functions;
  j["next_id"] = nextId_;
  j["epochs"] = epochs_;
  j["peak_entropy"] = peakEntropy_;
  j["children"] = children;
  return j;
}

namespace {

// What Load builds before committing anything.
struct LoadedState {
  FunctionTable functions;
  std::vector<ArlFunction> info;
  TreeSymbols symbols;
  std::vector<TreeProgram> population;
  std::vector<bool> bredChild;
  std::vector<double> parentFitness;
  int nextId = 0, epochs = 0;
  double peakEntropy = 0;
};

// One saved function {id, arity, body, utility, used} at `path`; its body may call only the
// functions already in *state.
bool ReadFunction(const base::Json& item, const std::string& path, const ArlParams& params, LoadedState* state,
                  base::Diagnostics* errors) {
  const std::size_t before = errors->size();
  ArlFunction info;
  std::string text;
  {
    base::ObjectReader r(item, path, errors);
    if (!r.Ok()) return false;
    for (const char* key : {"id", "arity", "body", "utility"}) r.Require(key);
    r.Int("id", &info.id, 0, std::numeric_limits<int>::max() - 1);
    r.Int("arity", &info.arity, 1, params.maxArity);
    r.Int("utility", &info.utility, 1, params.utility);
    r.Bool("used", &info.used);
    r.String("body", &text);
    for (const ArlFunction& f : state->info)
      if (f.id == info.id) r.Error("id", "function id " + std::to_string(info.id) + " appears twice");
  }
  if (base::HasErrorsSince(*errors, before)) return false;
  TreeSymbols symbols = state->symbols;
  symbols.argCount = info.arity;
  TextScanner scanner(text, false);
  Tree body;
  base::Diagnostics textErrors;
  std::string problem;
  if (ParseTree(&scanner, symbols, &body, &textErrors)) {
    if (scanner.Peek().kind != TokenKind::kEnd)
      textErrors.push_back(ErrorAt(scanner.Peek(), "expected the end of the body, found " + Describe(scanner.Peek())));
    else if (!(problem = ValidateTree(body, params.tree.Limits(), symbols)).empty())
      problem = "the body has " + problem;
    else
      problem = BodyProblem(FunctionName(info.id), body, info.arity, state->functions, params);
  }
  if (!problem.empty()) errors->push_back(base::PathError(base::JoinPath(path, "body"), problem));
  AddressTextErrors(textErrors, base::JoinPath(path, "body"), errors);
  if (base::HasErrorsSince(*errors, before)) return false;
  state->functions.push_back(std::move(body));
  state->info.push_back(info);
  state->symbols.functions.push_back({FunctionName(info.id), info.arity});
  return true;
}

bool ReadFunctions(base::ObjectReader* r, const ArlParams& params, LoadedState* state) {
  const base::Json* functions = r->Get("functions");
  if (!functions) return r->Require("functions");
  if (!functions->is_array() || functions->size() > static_cast<std::size_t>(params.maxFunctions)) {
    r->Error("functions", "expected an array of at most " + std::to_string(params.maxFunctions) +
                              " functions (max_functions), found " + std::string(base::JsonTypeName(*functions)) +
                              (functions->is_array() ? " of " + std::to_string(functions->size()) : ""));
    return false;
  }
  for (std::size_t f = 0; f < functions->size(); ++f)
    if (!ReadFunction((*functions)[f], base::JoinPath(r->PathOf("functions"), f), params, state, r->Errors()))
      return false;
  return true;
}

// The pending differential-fitness records [{slot, parent_fitness}], for a population of `n`.
bool ReadChildren(base::ObjectReader* r, std::size_t n, LoadedState* state) {
  state->bredChild.assign(n, false);
  state->parentFitness.assign(n, 0);
  const base::Json* children = r->Get("children");
  if (!children) return true;
  if (!children->is_array()) {
    r->Error("children", "expected an array, found " + std::string(base::JsonTypeName(*children)));
    return false;
  }
  const std::size_t before = r->Errors()->size();
  for (std::size_t c = 0; c < children->size(); ++c) {
    base::ObjectReader cr((*children)[c], base::JoinPath(r->PathOf("children"), c), r->Errors());
    int slot = 0;
    double parent = 0;
    if (!cr.Ok() || !cr.Require("slot") || !cr.Require("parent_fitness")) continue;
    if (!cr.Int("slot", &slot, 0, static_cast<int>(n) - 1) || !cr.Number("parent_fitness", &parent)) continue;
    if (state->bredChild[static_cast<std::size_t>(slot)])
      cr.Error("slot", "slot " + std::to_string(slot) + " appears twice");
    state->bredChild[static_cast<std::size_t>(slot)] = true;
    state->parentFitness[static_cast<std::size_t>(slot)] = parent;
  }
  return !base::HasErrorsSince(*r->Errors(), before);
}

// next_id, epochs and peak_entropy.
void ReadCounters(base::ObjectReader* r, LoadedState* state) {
  for (const char* key : {"next_id", "epochs", "peak_entropy"}) r->Require(key);
  int maxId = -1;
  for (const ArlFunction& f : state->info) maxId = std::max(maxId, f.id);
  if (r->Int("next_id", &state->nextId, 0) && state->nextId <= maxId)
    r->Error("next_id", "next_id " + std::to_string(state->nextId) + " is not above the largest function id " +
                            std::to_string(maxId));
  r->Int("epochs", &state->epochs, 0);
  r->Number("peak_entropy", &state->peakEntropy, 0, kMaxEntropyThreshold);
}

// The whole saved state of method `method`: the functions first, since the program texts call
// them.
void ReadState(base::ObjectReader* r, std::string_view method, const ArlParams& params, LoadedState* state) {
  if (!ReadFunctions(r, params, state)) {
    // Not reported as unknown when the function set itself failed.
    for (const char* key : {"method", "population", "next_id", "epochs", "peak_entropy", "children"}) r->Get(key);
    return;
  }
  ReadCounters(r, state);
  bool read = ReadPopulation(r, method, [&](const std::string& text, base::Diagnostics* textErrors) {
    state->population.emplace_back();
    return ParseTreeProgram(text, params.tree.Limits(), &state->population.back(), textErrors, state->symbols);
  }, r->Errors());
  if (read) ReadChildren(r, state->population.size(), state);
  else r->Get("children");
}

}  // namespace

bool ArlMethod::Load(const base::Json& json, base::Diagnostics* errors) {
  LoadedState s;
  auto read = [&](base::ObjectReader* r) { ReadState(r, Name(), params_, &s); };
  if (!ReadWholeObject(json, "", read, errors)) return false;
  functions_ = std::move(s.functions);
  info_ = std::move(s.info);
  RefreshSymbols();
  population_ = std::move(s.population);
  bredChild_ = std::move(s.bredChild);
  parentFitness_ = std::move(s.parentFitness);
  nextId_ = s.nextId;
  epochs_ = s.epochs;
  peakEntropy_ = s.peakEntropy;
  return true;
}

std::unique_ptr<Method> CreateArlMethod(const base::Json& params, const std::string& path, base::Diagnostics* errors) {
  ArlParams p;
  if (!ReadArlParams(params, path, &p, errors)) return nullptr;
  return std::make_unique<ArlMethod>(p);
}

}  // namespace kgp::gp
