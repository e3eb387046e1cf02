#include "core/gp/tree_ops.h"

#include <algorithm>

#include "core/base/assert.h"

namespace kgp::gp {
namespace {

constexpr double kKozaFunctionPointProbability = 0.9;

Node TerminalFromSymbol(base::Rng& rng, std::uint32_t symbol, const TreeAlphabet& alphabet) {
  auto index = static_cast<std::int32_t>(symbol);
  if (alphabet.inputs) {
    if (index < kInputsPerKind) return Terminal(Op::kSensor, index);
    if (index < 2 * kInputsPerKind) return Terminal(Op::kLight, index - kInputsPerKind);
    index -= 2 * kInputsPerKind;
  }
  if (alphabet.constants) {
    if (index == 0) {
      auto value = static_cast<std::int32_t>(base::UniformInt(rng, kMaxTreeConstant + 1));
      return Terminal(Op::kConst, value);
    }
    --index;
  }
  KGP_ASSERT(index < alphabet.args);
  return Terminal(Op::kArg, index);
}

// Appends function symbol `pick` (0 .. FunctionSymbols − 1) over the `arity` subtrees that end *out.
void AppendFunctionSymbol(Tree* out, int pick, const TreeAlphabet& alphabet) {
  if (pick < kFunctionSetSize) {
    auto op = static_cast<Op>(static_cast<int>(kFirstFunction) + pick);
    AppendFunction(out, op, OpArity(op));
    return;
  }
  const CallSymbol& call = alphabet.calls[static_cast<std::size_t>(pick - kFunctionSetSize)];
  AppendFunction(out, Op::kCall, call.arity, call.function);
}

int FunctionSymbolArity(int pick, const TreeAlphabet& alphabet) {
  if (pick < kFunctionSetSize) return OpArity(static_cast<Op>(static_cast<int>(kFirstFunction) + pick));
  return alphabet.calls[static_cast<std::size_t>(pick - kFunctionSetSize)].arity;
}

// Appends a random subtree of depth ≤ depthLeft to *out (exactly depthLeft when full; its
// root a function when `functionRoot` and depthLeft > 0). Gives up, returning false, when the
// subtree would take *out beyond maxSize nodes.
bool Build(base::Rng& rng, int depthLeft, bool full, bool functionRoot, int maxSize, const TreeAlphabet& alphabet,
           Tree* out) {
  if (static_cast<int>(out->size()) >= maxSize) return false;
  if (depthLeft == 0) {
    out->push_back(RandomTerminal(rng, alphabet));
    return true;
  }
  const auto functions = static_cast<std::uint32_t>(alphabet.FunctionSymbols());
  std::uint32_t symbols = full || functionRoot ? functions : functions + alphabet.TerminalSymbols();
  std::uint32_t pick = base::UniformInt(rng, symbols);
  if (pick >= functions) {
    out->push_back(TerminalFromSymbol(rng, pick - functions, alphabet));
    return true;
  }
  int arity = FunctionSymbolArity(static_cast<int>(pick), alphabet);
  for (int c = 0; c < arity; ++c)
    if (!Build(rng, depthLeft - 1, full, false, maxSize, alphabet, out)) return false;
  if (static_cast<int>(out->size()) >= maxSize) return false;
  AppendFunctionSymbol(out, static_cast<int>(pick), alphabet);
  return true;
}

// The `k`-th node (0-based) whose function-ness is `function`.
int NthNode(const Tree& tree, bool function, std::uint32_t k) {
  for (std::size_t i = 0; i < tree.size(); ++i)
    if ((tree[i].arity > 0) == function && k-- == 0) return static_cast<int>(i);
  KGP_ASSERT(false);
  return 0;
}

// Whether replacing the subtree at `index` of `host` by a subtree of `size` nodes and depth
// `depth` stays within the limits (host itself being within them).
bool ReplacementFits(const Tree& host, int index, int size, int depth, const TreeLimits& limits) {
  int newSize = static_cast<int>(host.size()) - (host[static_cast<std::size_t>(index)].length + 1) + size;
  return newSize <= limits.maxSize && NodeLevel(host, index) + depth <= limits.maxDepth;
}

// Build with retries: kOperatorAttempts draws per depth, then one level shallower.
Tree Generate(base::Rng& rng, int depth, bool full, bool functionRoot, int maxSize, const TreeAlphabet& alphabet) {
  KGP_ASSERT(maxSize >= 1 && depth >= 0);
  // A full tree of depth d has at least 2^(d+1) − 1 nodes: skip the depths that cannot fit.
  while (full && depth > 0 && (depth >= 30 || (1 << (depth + 1)) - 1 > maxSize)) --depth;
  Tree tree;
  for (;; --depth) {
    for (int attempt = 0; attempt < kOperatorAttempts; ++attempt) {
      tree.clear();
      if (Build(rng, depth, full, functionRoot, maxSize, alphabet, &tree)) return tree;
    }
  }
}

}  // namespace

std::string_view TreeInitName(TreeInit init) { return kTreeInitNames[static_cast<std::size_t>(init)]; }

std::string_view PointSelectionName(PointSelection selection) {
  return kPointSelectionNames[static_cast<std::size_t>(selection)];
}

Node RandomTerminal(base::Rng& rng, const TreeAlphabet& alphabet) {
  KGP_ASSERT(alphabet.TerminalSymbols() > 0);
  auto symbols = static_cast<std::uint32_t>(alphabet.TerminalSymbols());
  return TerminalFromSymbol(rng, base::UniformInt(rng, symbols), alphabet);
}

Tree RandomTree(base::Rng& rng, TreeInit init, int depth, const TreeLimits& limits, const TreeAlphabet& alphabet) {
  depth = std::max(0, std::min(depth, limits.maxDepth));
  bool full = init == TreeInit::kFull;
  if (init == TreeInit::kRamped) {
    int lo = std::min(2, depth);
    depth = base::UniformIntRange(rng, lo, depth);
    full = base::UniformInt(rng, 2) == 0;
  }
  return Generate(rng, depth, full, true, limits.maxSize, alphabet);
}

TreeProgram RandomProgram(base::Rng& rng, TreeInit init, int depth, const TreeLimits& limits,
                          const TreeAlphabet& alphabet) {
  TreeProgram p;
  p.results[0] = RandomTree(rng, init, depth, limits, alphabet);
  p.results[1] = RandomTree(rng, init, depth, limits, alphabet);
  return p;
}

int SelectPoint(base::Rng& rng, const Tree& tree, PointSelection selection) {
  KGP_ASSERT(!tree.empty());
  auto n = static_cast<std::uint32_t>(tree.size());
  if (selection == PointSelection::kUniform) return static_cast<int>(base::UniformInt(rng, n));
  std::uint32_t functions = 0;
  for (const Node& node : tree) functions += node.arity > 0 ? 1u : 0u;
  bool function = functions > 0 && base::Bernoulli(rng, kKozaFunctionPointProbability);
  std::uint32_t k = base::UniformInt(rng, function ? functions : n - functions);
  return NthNode(tree, function, k);
}

bool CrossoverTrees(base::Rng& rng, Tree* a, Tree* b, const TreeLimits& limits, PointSelection selection) {
  for (int attempt = 0; attempt < kOperatorAttempts; ++attempt) {
    int i = SelectPoint(rng, *a, selection);
    int j = SelectPoint(rng, *b, selection);
    int sizeI = (*a)[static_cast<std::size_t>(i)].length + 1;
    int sizeJ = (*b)[static_cast<std::size_t>(j)].length + 1;
    if (!ReplacementFits(*a, i, sizeJ, SubtreeDepth(*b, j), limits) ||
        !ReplacementFits(*b, j, sizeI, SubtreeDepth(*a, i), limits))
      continue;
    Tree childA = ReplaceSubtree(*a, i, *b, j);
    Tree childB = ReplaceSubtree(*b, j, *a, i);
    *a = std::move(childA);
    *b = std::move(childB);
    return true;
  }
  return false;
}

bool CrossoverPrograms(base::Rng& rng, TreeProgram* a, TreeProgram* b, const TreeLimits& limits,
                       PointSelection selection) {
  std::size_t k = base::UniformInt(rng, 2);
  return CrossoverTrees(rng, &a->results[k], &b->results[k], limits, selection);
}

void MutateSubtree(base::Rng& rng, Tree* tree, int depth, const TreeLimits& limits, PointSelection selection,
                   const TreeAlphabet& alphabet) {
  int i = SelectPoint(rng, *tree, selection);
  int replaced = (*tree)[static_cast<std::size_t>(i)].length + 1;
  TreeLimits room;  // what the limits leave at point i
  room.maxDepth = std::max(0, limits.maxDepth - NodeLevel(*tree, i));
  room.maxSize = std::max(1, limits.maxSize - (static_cast<int>(tree->size()) - replaced));
  Tree subtree = Generate(rng, std::min(depth, room.maxDepth), false, false, room.maxSize, alphabet);
  *tree = ReplaceSubtree(*tree, i, subtree, static_cast<int>(subtree.size()) - 1);
}

void MutateProgram(base::Rng& rng, TreeProgram* program, int depth, const TreeLimits& limits,
                   PointSelection selection, const TreeAlphabet& alphabet) {
  std::size_t k = base::UniformInt(rng, 2);
  MutateSubtree(rng, &program->results[k], depth, limits, selection, alphabet);
}

}  // namespace kgp::gp
