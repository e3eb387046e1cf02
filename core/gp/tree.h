// Tree genomes as flat postfix arrays, their evaluator and their validator.
//
// A Tree is a std::vector<Node> in postfix order: every node follows its children, the root is
// the last node, and the subtree rooted at node i is the contiguous range
// [i − nodes[i].length, i]. Crossover and mutation are therefore a few range copies.
//
// Depth counts edges: a lone terminal has depth 0, Add(s0, 3) depth 1.
//
// Calls and arguments (Op::kCall, Op::kArg) are part of the node set so that the hierarchical
// methods (ADF, Module Acquisition, ARL) can add function bodies: a call node holds a function
// index in `value` and its own arity; an argument terminal holds its index. The evaluator takes
// an optional function table and recurses into the bodies. The plain tree method never makes
// calls, and the validator rejects them unless a TreeSymbols with functions is given.
#ifndef KGP_GP_TREE_H
#define KGP_GP_TREE_H

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/gp/method.h"
#include "core/gp/primitives.h"

namespace kgp::gp {

/// One node of a postfix tree (8 bytes).
struct Node {
  Op op = Op::kConst;
  std::uint8_t arity = 0;    ///< children (equals OpArity(op) except for calls)
  std::uint16_t length = 0;  ///< nodes below this one: the subtree's size minus one
  std::int32_t value = 0;    ///< constant, input index 0..7, argument index or function index

  friend bool operator==(const Node& a, const Node& b) {
    return a.op == b.op && a.arity == b.arity && a.length == b.length && a.value == b.value;
  }
  friend bool operator!=(const Node& a, const Node& b) { return !(a == b); }
};

/// Most children a node may have (Node::arity is one byte): the most arguments of a call, and so
/// the most parameters of a function.
inline constexpr int kMaxNodeArity = 255;

/// A tree in postfix order; the root is back().
using Tree = std::vector<Node>;

/// Hard ceiling on the nodes of one tree: bounds the evaluator's fixed stack and
/// Node::length.
inline constexpr int kMaxTreeNodes = 2048;
/// Hard ceiling on a tree's depth (bounds recursion in the text parser and formatter).
inline constexpr int kMaxTreeDepth = 64;

/// The two result-producing trees of one individual, [0] → m1 (left motor), [1] → m2.
struct TreeProgram {
  std::array<Tree, 2> results;

  friend bool operator==(const TreeProgram& a, const TreeProgram& b) { return a.results == b.results; }
  friend bool operator!=(const TreeProgram& a, const TreeProgram& b) { return !(a == b); }
};

/// Limits every tree operator enforces, per result tree.
struct TreeLimits {
  int maxDepth = 8;    ///< 0..kMaxTreeDepth
  int maxSize = 256;   ///< nodes, 1..kMaxTreeNodes
};

/// A function a call may name.
struct FunctionSignature {
  std::string name;  ///< as printed, e.g. "ADF0"
  int arity = 0;
};
/// The names a tree's calls and arguments may use (empty for the plain tree method).
struct TreeSymbols {
  std::vector<FunctionSignature> functions;  ///< indexed by a call node's value
  int argCount = 0;                          ///< ARG0..ARG<argCount−1> allowed
};

/// Function bodies a call node indexes (by value). The table must be free of recursion.
using FunctionTable = std::vector<Tree>;

// [SECTION] Construction helpers ------------------------------------------------------------------

/// A terminal node (kConst, kSensor, kLight or kArg) with `value`.
Node Terminal(Op op, std::int32_t value);
/// Appends a function node of `op` over the `arity` subtrees that end `tree`, setting its length.
void AppendFunction(Tree* tree, Op op, int arity, std::int32_t value = 0);
/// Index of the first node of the subtree rooted at `index`.
inline int SubtreeStart(const Tree& tree, int index) { return index - tree[index].length; }

// [SECTION] Measures ------------------------------------------------------------------------------

/// Depth of the tree (0 for a lone terminal); 0 for an empty tree.
int TreeDepth(const Tree& tree);
/// Depth of the subtree rooted at `index`.
int SubtreeDepth(const Tree& tree, int index);
/// Depth of node `index` below the root (the root is at level 0).
int NodeLevel(const Tree& tree, int index);
/// Nodes of both result trees (calls count as one).
int ProgramSize(const TreeProgram& program);

// [SECTION] Evaluation ----------------------------------------------------------------------------

/// Evaluates `tree` on `in`. `functions` (may be null when the tree makes no calls) holds the
/// call targets; `args` the values of ARG0.. when evaluating a function body. Never allocates.
std::int32_t EvaluateTree(const Tree& tree, const ProgramInputs& in, const FunctionTable* functions = nullptr,
                          const std::int32_t* args = nullptr);
/// Both result trees: {m1, m2}.
ProgramOutputs EvaluateProgram(const TreeProgram& program, const ProgramInputs& in,
                               const FunctionTable* functions = nullptr);

// [SECTION] Editing -------------------------------------------------------------------------------

/// `host` with the subtree rooted at `index` replaced by `donor`'s subtree rooted at
/// `donorIndex`; lengths of the ancestors are adjusted.
Tree ReplaceSubtree(const Tree& host, int index, const Tree& donor, int donorIndex);

// [SECTION] Validation ----------------------------------------------------------------------------

/// Checks every invariant: non-empty, size and depth within `limits`, each node's opcode,
/// arity and value in range (calls and arguments against `symbols`), lengths consistent with
/// the postfix structure and a single root. Returns "" when valid, else the first problem.
std::string ValidateTree(const Tree& tree, const TreeLimits& limits, const TreeSymbols& symbols = {});
/// ValidateTree on both result trees; the message names the tree ("m2: ...").
std::string ValidateProgram(const TreeProgram& program, const TreeLimits& limits, const TreeSymbols& symbols = {});

}  // namespace kgp::gp

#endif
