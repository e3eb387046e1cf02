// Random trees and the tree variation operators: subtree crossover and subtree mutation.
//
// Every operator keeps its result within TreeLimits. Random trees are built from a
// TreeAlphabet. The standard one (the tree method's) has 17 terminal symbols drawn with equal
// probability: s0..s7, l0..l7 and one "random constant" symbol whose value is then drawn
// uniformly from 0..8192 (Koza's ephemeral random constant); functions are drawn uniformly from
// the 10 of the function set. The hierarchical methods add calls and ARG terminals, or drop the
// inputs (ADF bodies); every symbol of an alphabet is equally likely.
#ifndef KGP_GP_TREE_OPS_H
#define KGP_GP_TREE_OPS_H

#include <cstddef>
#include <iterator>
#include <string_view>
#include <vector>

#include "core/base/rng.h"
#include "core/gp/tree.h"

namespace kgp::gp {

/// How initial trees are built (Koza 1992).
enum class TreeInit {
  kFull,    ///< every leaf exactly at the initial depth (the paper's choice)
  kGrow,    ///< a function root; below it, above the depth limit, a function or a terminal
            ///< with odds 10 : 17 (one per symbol)
  kRamped,  ///< ramped half-and-half: depth uniform in [min(2, d), d], full or grow by a coin
};
/// The names of TreeInit's values, in its order (ORDER: TreeInit).
inline constexpr std::string_view kTreeInitNames[] = {"full", "grow", "ramped"};
static_assert(std::size(kTreeInitNames) == static_cast<std::size_t>(TreeInit::kRamped) + 1, "ORDER: TreeInit");
/// "full", "grow", "ramped".
std::string_view TreeInitName(TreeInit init);

/// How crossover and mutation points are chosen.
enum class PointSelection {
  kKoza,     ///< a function node with probability 0.9, a leaf with 0.1 (a leaf if no function)
  kUniform,  ///< every node equally likely
};
/// The names of PointSelection's values, in its order (ORDER: PointSelection).
inline constexpr std::string_view kPointSelectionNames[] = {"koza", "uniform"};
static_assert(std::size(kPointSelectionNames) == static_cast<std::size_t>(PointSelection::kUniform) + 1,
              "ORDER: PointSelection");
/// "koza", "uniform".
std::string_view PointSelectionName(PointSelection selection);

/// A call a random tree may contain: function `function` of the method's table, `arity` arguments.
struct CallSymbol {
  int function = 0;
  int arity = 0;
};

/// The symbols random trees are built from. Functions: the tree function set, then `calls`.
/// Terminals: s0..s7 and l0..l7 (if `inputs`), the random constant (if `constants`), then
/// ARG0..ARG<args−1>. At least one terminal symbol must remain.
struct TreeAlphabet {
  std::vector<CallSymbol> calls;
  bool inputs = true;
  bool constants = true;
  int args = 0;

  int FunctionSymbols() const { return kFunctionSetSize + static_cast<int>(calls.size()); }
  int TerminalSymbols() const { return (inputs ? 2 * kInputsPerKind : 0) + (constants ? 1 : 0) + args; }
};

/// Attempts a limited operator makes before giving up (the operand then stays unchanged).
inline constexpr int kOperatorAttempts = 8;

/// A random terminal node (see the header comment for the odds).
Node RandomTerminal(base::Rng& rng, const TreeAlphabet& alphabet = {});
/// A random tree of the given method and depth (depth ≤ limits.maxDepth). A tree larger than
/// limits.maxSize is drawn again, up to kOperatorAttempts times; then the depth is lowered by
/// one and the draws repeat, so a tree within the limits always comes back.
Tree RandomTree(base::Rng& rng, TreeInit init, int depth, const TreeLimits& limits, const TreeAlphabet& alphabet = {});
/// An individual: RandomTree for m1, then for m2.
TreeProgram RandomProgram(base::Rng& rng, TreeInit init, int depth, const TreeLimits& limits,
                          const TreeAlphabet& alphabet = {});

/// Index of a random node of `tree` under `selection`.
int SelectPoint(base::Rng& rng, const Tree& tree, PointSelection selection);

/// Single subtree-swapping crossover between *a and *b (the same result tree of two parents):
/// a point is chosen in each and the subtrees are swapped. If either child breaks `limits`,
/// new points are drawn, up to kOperatorAttempts times; if no attempt fits, both trees stay
/// as they were. Returns true if the trees were crossed.
bool CrossoverTrees(base::Rng& rng, Tree* a, Tree* b, const TreeLimits& limits, PointSelection selection);
/// Crosses result tree k of *a and *b, k ∈ {m1, m2} drawn uniformly (one swap per crossover).
bool CrossoverPrograms(base::Rng& rng, TreeProgram* a, TreeProgram* b, const TreeLimits& limits,
                       PointSelection selection);

/// Subtree mutation: the subtree at a random point of *tree is replaced by a grown random
/// subtree of depth ≤ `depth` (its root may be a terminal), drawn within what the limits leave
/// at that point, so the result always fits: near the limits the new subtree is smaller, at
/// worst a terminal.
void MutateSubtree(base::Rng& rng, Tree* tree, int depth, const TreeLimits& limits, PointSelection selection,
                   const TreeAlphabet& alphabet = {});
/// MutateSubtree on result tree k ∈ {m1, m2} drawn uniformly.
void MutateProgram(base::Rng& rng, TreeProgram* program, int depth, const TreeLimits& limits,
                   PointSelection selection, const TreeAlphabet& alphabet = {});

}  // namespace kgp::gp

#endif
