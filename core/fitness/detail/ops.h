// The value semantics of every operation, shared by the VM and the constant folder so a folded
// constant is bit-identical to what evaluation would compute. NaN is contagious: any operation
// given a NaN returns NaN (comparisons and min/max included, unlike raw IEEE).
#ifndef KGP_FITNESS_DETAIL_OPS_H
#define KGP_FITNESS_DETAIL_OPS_H

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "core/base/det_math.h"
#include "core/fitness/detail/bytecode.h"

namespace kgp::fitness::ops {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Written so the comparison itself compiles without a branch (the NaN test is a branch that
// is always predicted right), which matters when conditions follow unpredictable inputs.
inline bool Unordered(double a, double b) { return a != a || b != b; }
inline double Less(double a, double b) { return Unordered(a, b) ? kNaN : a < b ? 1.0 : 0.0; }
inline double LessEqual(double a, double b) { return Unordered(a, b) ? kNaN : a <= b ? 1.0 : 0.0; }
inline double Equal(double a, double b) { return Unordered(a, b) ? kNaN : a == b ? 1.0 : 0.0; }
inline double NotEqual(double a, double b) { return Unordered(a, b) ? kNaN : a != b ? 1.0 : 0.0; }
inline double Min(double a, double b) { return Unordered(a, b) ? kNaN : a < b ? a : b; }
inline double Max(double a, double b) { return Unordered(a, b) ? kNaN : a > b ? a : b; }
/// fmod: the result has the sign of `a`; NaN for b == 0 or infinite a.
inline double Mod(double a, double b) { return std::fmod(a, b); }

/// The value of unary `op` (kNeg, kAbs, kSqrt, kExp, kLog; kNot/kBool for non-NaN x).
double ApplyUnary(OpCode op, double x);
/// The value of binary `op` (kAdd ... kMax).
double ApplyBinary(OpCode op, double a, double b);

/// Why `op` produced the non-finite `result` from finite operands, e.g. "division by zero
/// (3 / 0)". `right` is a unary operation's operand (kIndex: the index); `array` is the first
/// input slot of kIndex's and the reductions' array.
std::string DescribeNonFinite(OpCode op, std::uint32_t array, double left, double right, double result);
/// "input 's3' is nan".
std::string DescribeInput(int slot, double value);

}  // namespace kgp::fitness::ops

#endif
