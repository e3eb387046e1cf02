// Trees that call functions (ADF, Module Acquisition, ARL): expanding a call into its body,
// inlining a function everywhere, renumbering calls, finding the functions a program reaches,
// and the complexity measures of docs/gp-methods.md, "Complexity".
//
// A call node's arguments are the `arity` subtrees just before it; the body reads them as
// ARG0..ARG<arity−1>. The evaluator computes every argument once, then the body, so the work
// of one evaluation is the tree's non-call nodes plus, for each call, the work of its body:
// that is the evaluational complexity (EC). Structural complexity (SC) is the size plus the
// size of every distinct function body reachable from the program, each counted once.
#ifndef KGP_GP_TREE_CALLS_H
#define KGP_GP_TREE_CALLS_H

#include <string>
#include <vector>

#include "core/gp/method.h"
#include "core/gp/tree.h"

namespace kgp::gp {

/// Rebuilds every node's `length` from the arities (after splicing nodes together).
void RecomputeLengths(Tree* tree);

/// The root indices of the call (or any function node) at `index`'s argument subtrees, first
/// argument first.
std::vector<int> ChildIndices(const Tree& tree, int index);

/// Replaces the call at `callIndex` by `body` with every ARGk replaced by a copy of the call's
/// k-th argument subtree (an argument the body does not use disappears). Returns false and
/// leaves *tree unchanged if the result would break `limits`.
bool ExpandCall(Tree* tree, int callIndex, const Tree& body, const TreeLimits& limits);

/// Expands every call of `function` in *tree (including calls inside its own arguments) with
/// ExpandCall. Returns false and leaves *tree unchanged if the result would break `limits`.
bool InlineFunction(Tree* tree, int function, const Tree& body, const TreeLimits& limits);

/// Rewrites every call's function index i to newIndex[i] (which must be ≥ 0 for every
/// function the tree calls).
void RenumberCalls(Tree* tree, const std::vector<int>& newIndex);

/// Whether `tree` calls `function` directly.
bool Calls(const Tree& tree, int function);

/// Marks in *reached (sized to functions.size()) every function `tree` calls, directly or
/// through other functions.
void MarkReachable(const Tree& tree, const FunctionTable& functions, std::vector<bool>* reached);

/// Size, SC and EC of a program made of `trees` (the result branches) over `functions`.
Complexity MeasureWithCalls(const std::vector<const Tree*>& trees, const FunctionTable& functions);

/// Most node evaluations one run of a program read from text or a snapshot may take (its EC).
/// Calls can nest so that the work doubles at each level (a function that calls the one
/// before it twice); past this a program would take a good part of a second per control step.
/// Evolved programs stay far below it (their EC is in the hundreds or thousands), and the
/// largest ADF program the limits allow (2 result trees of 2048 calls of 2048-node bodies)
/// fits.
inline constexpr double kMaxEvaluationalComplexity = 16777216;  // 2^24
/// "" if `c` is within kMaxEvaluationalComplexity, else why not (for an error message).
std::string EvaluationalComplexityProblem(const Complexity& c);

}  // namespace kgp::gp

#endif
