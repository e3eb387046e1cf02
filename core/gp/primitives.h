// The primitives of the tree methods and their total integer semantics (docs/gp-methods.md, paper
// Table 3.1).
//
// Every value is an int32 and every operation is defined for every input, identically on every
// platform: arithmetic wraps modulo 2^32 (computed in uint32), Div is protected, shifts use the
// low 5 bits of the count, and SHR is an arithmetic (sign-propagating) shift. The linear method
// (gp/linear.h) uses the same functions for the operators it shares with the tree methods.
#ifndef KGP_GP_PRIMITIVES_H
#define KGP_GP_PRIMITIVES_H

#include <cstdint>
#include <string_view>

namespace kgp::gp {

/// Sensor inputs of each kind (s0..s7, l0..l7).
inline constexpr int kInputsPerKind = 8;
/// Tree constants are 0..kMaxTreeConstant (paper Table 3.1).
inline constexpr std::int32_t kMaxTreeConstant = 8192;

// [SECTION] Integer semantics ---------------------------------------------------------------------

/// a + b modulo 2^32.
inline std::int32_t WrapAdd(std::int32_t a, std::int32_t b) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(a) + static_cast<std::uint32_t>(b));
}
/// a − b modulo 2^32.
inline std::int32_t WrapSub(std::int32_t a, std::int32_t b) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(a) - static_cast<std::uint32_t>(b));
}
/// a × b modulo 2^32.
inline std::int32_t WrapMul(std::int32_t a, std::int32_t b) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(a) * static_cast<std::uint32_t>(b));
}
/// Protected division truncating toward zero: 1 when b = 0, a when a = INT_MIN and b = −1.
inline std::int32_t ProtectedDiv(std::int32_t a, std::int32_t b) {
  if (b == 0) return 1;
  if (b == -1) return WrapSub(0, a);  // −INT_MIN wraps to INT_MIN: the dividend
  return a / b;
}
/// a << (b & 31), bits shifted out are lost.
inline std::int32_t ShiftLeft(std::int32_t a, std::int32_t b) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(a) << (static_cast<std::uint32_t>(b) & 31u));
}
/// Arithmetic a >> (b & 31): copies of the sign bit shift in (rounds toward −∞).
inline std::int32_t ShiftRight(std::int32_t a, std::int32_t b) {
  unsigned n = static_cast<std::uint32_t>(b) & 31u;
  auto u = static_cast<std::uint32_t>(a);
  // ~(~u >> n) for negative a, u >> n otherwise, without a branch and without signed >>
  // (implementation-defined before C++20).
  std::uint32_t sign = 0u - (u >> 31);
  return static_cast<std::int32_t>(((u ^ sign) >> n) ^ sign);
}
/// IFLTE(a, b, c, d) = a ≤ b ? c : d (signed comparison).
inline std::int32_t IfLte(std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d) {
  return a <= b ? c : d;
}

/// The eight two-operand operators the tree and linear function sets share (the linear set is
/// exactly these). ORDER BINARY: this enum, ApplyBinary, the tree Op enum from Op::kAdd and
/// the linear name table list them in the same order.
enum class BinaryOp : std::uint8_t { kAdd, kSub, kMul, kShl, kShr, kXor, kOr, kAnd, kCount };
inline constexpr int kBinaryOpCount = static_cast<int>(BinaryOp::kCount);
static_assert(kBinaryOpCount == 8, "ORDER BINARY: ApplyBinary picks one of eight results");

/// a op b. Computes all eight and picks one, without a branch: in an interpreter running a
/// varied population the operator is unpredictable, and a mispredicted dispatch costs more
/// than the arithmetic.
inline std::int32_t ApplyBinary(BinaryOp op, std::int32_t a, std::int32_t b) {
  const std::int32_t results[kBinaryOpCount] = {WrapAdd(a, b),    WrapSub(a, b), WrapMul(a, b), ShiftLeft(a, b),
                                                ShiftRight(a, b), a ^ b,         a | b,         a & b};
  return results[static_cast<unsigned>(op) & 7u];
}

// [SECTION] Tree opcodes --------------------------------------------------------------------------

/// The node kinds of a tree. ORDER OP: this enum, kOpInfo in primitives.cpp and the switch in
/// EvaluateNodes (tree.cpp) list the opcodes in the same order.
enum class Op : std::uint8_t {
  // Terminals
  kConst,   ///< an integer constant (Node::value)
  kSensor,  ///< proximity sensor s<value>
  kLight,   ///< ambient light sensor l<value>
  kArg,     ///< argument ARG<value> of the function body being evaluated (ADF, module, ARL)
  // Functions of the tree function set: first the eight BinaryOps (ORDER BINARY), then the rest
  kAdd,
  kSub,
  kMul,
  kShl,
  kShr,
  kXor,
  kOr,
  kAnd,
  kDiv,
  kIflte,
  // A call of function <value> of the individual's or population's function table, with
  // Node::arity arguments.
  kCall,
  kCount
};
inline constexpr int kOpCount = static_cast<int>(Op::kCount);
static_assert(kOpCount == 15, "ORDER OP: update kOpInfo and EvaluateNodes");

/// The tree opcode of a BinaryOp.
constexpr Op TreeOp(BinaryOp op) { return static_cast<Op>(static_cast<int>(Op::kAdd) + static_cast<int>(op)); }
static_assert(TreeOp(BinaryOp::kAdd) == Op::kAdd && TreeOp(BinaryOp::kSub) == Op::kSub &&
                  TreeOp(BinaryOp::kMul) == Op::kMul && TreeOp(BinaryOp::kShl) == Op::kShl &&
                  TreeOp(BinaryOp::kShr) == Op::kShr && TreeOp(BinaryOp::kXor) == Op::kXor &&
                  TreeOp(BinaryOp::kOr) == Op::kOr && TreeOp(BinaryOp::kAnd) == Op::kAnd,
              "ORDER BINARY: the tree opcodes from kAdd follow BinaryOp");
/// The BinaryOp of a tree opcode in Op::kAdd..Op::kAnd.
constexpr BinaryOp BinaryOf(Op op) { return static_cast<BinaryOp>(static_cast<int>(op) - static_cast<int>(Op::kAdd)); }

/// The first and last opcodes of the tree function set (Add..IFLTE, contiguous).
inline constexpr Op kFirstFunction = Op::kAdd;
inline constexpr Op kLastFunction = Op::kIflte;
/// Functions in the tree function set (10).
inline constexpr int kFunctionSetSize = static_cast<int>(kLastFunction) - static_cast<int>(kFirstFunction) + 1;

/// The printed name ("Add", "IFLTE", ...); "const", "s", "l", "ARG", "call" for the rest.
std::string_view OpName(Op op);
/// Fixed arity of `op`; −1 for kCall (its arity is the node's).
int OpArity(Op op);
/// The function-set opcode named `name` (case-sensitive), or Op::kCount.
Op FunctionByName(std::string_view name);

}  // namespace kgp::gp

#endif
