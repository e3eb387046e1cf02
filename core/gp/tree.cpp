#include "core/gp/tree.h"

#include <algorithm>

#include "core/base/assert.h"

namespace kgp::gp {
namespace {

// Depth of the postfix range [first, last): a height stack, one entry per pending subtree.
int RangeDepth(const Node* first, const Node* last) {
  std::vector<int> heights;
  for (const Node* n = first; n != last; ++n) {
    int h = 0;
    for (int c = 0; c < n->arity; ++c) {
      h = std::max(h, heights.back() + 1);
      heights.pop_back();
    }
    heights.push_back(h);
  }
  return heights.empty() ? 0 : heights.back();
}

// The interpreter. The top of the value stack lives in `top` (a register), the values below
// it in `below`; a tree of n nodes never has more than n pending values, so the fixed array
// never overflows for a validated tree. A call's arguments are its top stack values, passed to
// the body in place.
std::int32_t EvaluateNodes(const Node* node, const Node* end, const ProgramInputs& in, const FunctionTable* functions,
                           const std::int32_t* args) {
  static_assert(Op::kConst < Op::kLight && Op::kSensor < Op::kLight && Op::kLight < Op::kArg,
                "ORDER OP: the constant and input terminals come first");
  std::int32_t inputs[2 * kInputsPerKind];
  for (int i = 0; i < kInputsPerKind; ++i) {
    inputs[i] = in.s[i];
    inputs[kInputsPerKind + i] = in.l[i];
  }
  std::int32_t below[kMaxTreeNodes];
  std::int32_t* sp = below;  // one past the last value below the top
  std::int32_t top = 0;      // pushed into below[0] by the first terminal and never read back
  for (; node != end; ++node) {
    // The common nodes are evaluated without a branch on their kind (see ApplyBinary); the
    // switch handles the rest.
    if (node->op <= Op::kLight) {
      // Computed with masks: kConst 0 → the value, kSensor 1 → inputs[v], kLight 2 → inputs[8 + v].
      *sp++ = top;
      auto kind = static_cast<std::uint32_t>(node->op);
      auto value = static_cast<std::uint32_t>(node->value);
      auto input = static_cast<std::uint32_t>(inputs[(value + (kind >> 1) * kInputsPerKind) & 15u]);
      std::uint32_t constMask = 0u - static_cast<std::uint32_t>(kind == 0);
      top = static_cast<std::int32_t>((value & constMask) | (input & ~constMask));
      continue;
    }
    if (node->op >= Op::kAdd && node->op <= Op::kAnd) {
      std::int32_t a = *--sp;
      top = ApplyBinary(BinaryOf(node->op), a, top);
      continue;
    }
    switch (node->op) {  // ORDER OP
      case Op::kConst: case Op::kSensor: case Op::kLight: break;  // above
      case Op::kAdd: case Op::kSub: case Op::kMul: case Op::kShl: case Op::kShr:
      case Op::kXor: case Op::kOr: case Op::kAnd: break;  // above
      case Op::kArg: *sp++ = top; top = args[node->value]; break;
      case Op::kDiv: top = ProtectedDiv(*--sp, top); break;
      case Op::kIflte: sp -= 3; top = IfLte(sp[0], sp[1], sp[2], top); break;
      case Op::kCall: {
        *sp++ = top;  // the arguments are now below[sp − arity, sp)
        sp -= node->arity;
        const Tree& body = (*functions)[static_cast<std::size_t>(node->value)];
        top = EvaluateNodes(body.data(), body.data() + body.size(), in, functions, sp);
        break;
      }
      case Op::kCount: break;
    }
  }
  return top;
}

// "" if node's opcode, arity and value are in range.
std::string CheckNode(const Node& n, const TreeSymbols& symbols) {
  if (static_cast<int>(n.op) >= kOpCount) return "invalid opcode " + std::to_string(static_cast<int>(n.op));
  std::string name(OpName(n.op));
  if (n.op == Op::kCall) {
    if (n.value < 0 || n.value >= static_cast<int>(symbols.functions.size()))
      return "call of function " + std::to_string(n.value) + ", which does not exist";
    const FunctionSignature& f = symbols.functions[static_cast<std::size_t>(n.value)];
    if (n.arity != f.arity)
      return "call of " + f.name + " with " + std::to_string(n.arity) + " arguments; it takes " +
             std::to_string(f.arity);
    return "";
  }
  if (n.arity != OpArity(n.op)) return name + " with arity " + std::to_string(n.arity);
  if (n.op == Op::kArg && symbols.argCount == 0)
    return "argument ARG" + std::to_string(n.value) + " outside a function body";
  int hi = 0;
  switch (n.op) {
    case Op::kConst: hi = kMaxTreeConstant; break;
    case Op::kSensor: case Op::kLight: hi = kInputsPerKind - 1; break;
    case Op::kArg: hi = symbols.argCount - 1; break;
    default: hi = 0; break;
  }
  if (n.value < 0 || n.value > hi)
    return name + " with value " + std::to_string(n.value) + " (allowed 0.." + std::to_string(hi) + ")";
  return "";
}

// "" if the lengths match the postfix structure and there is a single root.
std::string CheckStructure(const Tree& tree) {
  std::vector<int> sizes;  // sizes of the pending subtrees
  for (std::size_t i = 0; i < tree.size(); ++i) {
    const Node& n = tree[i];
    if (static_cast<int>(sizes.size()) < n.arity)
      return "node " + std::to_string(i) + " needs " + std::to_string(n.arity) + " children, " +
             std::to_string(sizes.size()) + " are available";
    int below = 0;
    for (int c = 0; c < n.arity; ++c) {
      below += sizes.back();
      sizes.pop_back();
    }
    if (n.length != below)
      return "node " + std::to_string(i) + " has length " + std::to_string(n.length) + " but " + std::to_string(below) +
             " nodes below it";
    sizes.push_back(below + 1);
  }
  if (sizes.size() != 1) return std::to_string(sizes.size()) + " roots instead of one";
  return "";
}

}  // namespace

Node Terminal(Op op, std::int32_t value) {
  KGP_ASSERT(OpArity(op) == 0);
  Node n;
  n.op = op;
  n.value = value;
  return n;
}

void AppendFunction(Tree* tree, Op op, int arity, std::int32_t value) {
  KGP_ASSERT(arity >= 0 && arity <= kMaxNodeArity && arity <= static_cast<int>(tree->size()));
  int end = static_cast<int>(tree->size());
  int start = end;
  for (int c = 0; c < arity; ++c) start = SubtreeStart(*tree, start - 1);
  Node n;
  n.op = op;
  n.arity = static_cast<std::uint8_t>(arity);
  n.length = static_cast<std::uint16_t>(end - start);
  n.value = value;
  tree->push_back(n);
}

int TreeDepth(const Tree& tree) { return RangeDepth(tree.data(), tree.data() + tree.size()); }

int SubtreeDepth(const Tree& tree, int index) {
  return RangeDepth(tree.data() + SubtreeStart(tree, index), tree.data() + index + 1);
}

int NodeLevel(const Tree& tree, int index) {
  int level = 0;
  for (int k = index + 1; k < static_cast<int>(tree.size()); ++k)
    if (SubtreeStart(tree, k) <= index) ++level;
  return level;
}

int ProgramSize(const TreeProgram& program) {
  return static_cast<int>(program.results[0].size() + program.results[1].size());
}

std::int32_t EvaluateTree(const Tree& tree, const ProgramInputs& in, const FunctionTable* functions,
                          const std::int32_t* args) {
  return EvaluateNodes(tree.data(), tree.data() + tree.size(), in, functions, args);
}

ProgramOutputs EvaluateProgram(const TreeProgram& program, const ProgramInputs& in, const FunctionTable* functions) {
  ProgramOutputs out;
  out.m1 = EvaluateTree(program.results[0], in, functions);
  out.m2 = EvaluateTree(program.results[1], in, functions);
  return out;
}

Tree ReplaceSubtree(const Tree& host, int index, const Tree& donor, int donorIndex) {
  int start = SubtreeStart(host, index);
  int donorStart = SubtreeStart(donor, donorIndex);
  int delta = (donorIndex - donorStart) - (index - start);
  Tree out;
  out.reserve(host.size() + static_cast<std::size_t>(std::max(delta, 0)));
  out.insert(out.end(), host.begin(), host.begin() + start);
  out.insert(out.end(), donor.begin() + donorStart, donor.begin() + donorIndex + 1);
  for (int k = index + 1; k < static_cast<int>(host.size()); ++k) {
    Node n = host[static_cast<std::size_t>(k)];
    if (k - n.length <= start) n.length = static_cast<std::uint16_t>(n.length + delta);  // an ancestor
    out.push_back(n);
  }
  return out;
}

std::string ValidateTree(const Tree& tree, const TreeLimits& limits, const TreeSymbols& symbols) {
  if (tree.empty()) return "empty tree";
  int maxSize = std::min(limits.maxSize, kMaxTreeNodes);
  if (static_cast<int>(tree.size()) > maxSize)
    return std::to_string(tree.size()) + " nodes; the maximum is " + std::to_string(maxSize);
  for (std::size_t i = 0; i < tree.size(); ++i) {
    std::string problem = CheckNode(tree[i], symbols);
    if (!problem.empty()) return "node " + std::to_string(i) + ": " + problem;
  }
  std::string problem = CheckStructure(tree);
  if (!problem.empty()) return problem;
  int depth = TreeDepth(tree);
  int maxDepth = std::min(limits.maxDepth, kMaxTreeDepth);
  if (depth > maxDepth) return "depth " + std::to_string(depth) + "; the maximum is " + std::to_string(maxDepth);
  return "";
}

std::string ValidateProgram(const TreeProgram& program, const TreeLimits& limits, const TreeSymbols& symbols) {
  for (int k = 0; k < 2; ++k) {
    std::string problem = ValidateTree(program.results[static_cast<std::size_t>(k)], limits, symbols);
    if (!problem.empty()) return (k == 0 ? "m1: " : "m2: ") + problem;
  }
  return "";
}

}  // namespace kgp::gp
