#include "core/fitness/detail/ops.h"

#include "core/base/assert.h"
#include "core/base/number_text.h"
#include "core/fitness/detail/builtins.h"

namespace kgp::fitness::ops {
namespace {

std::string Call(const char* function, double x) { return ": " + std::string(function) + "(" + base::FormatNumber(x) + ")"; }

std::string Infix(double a, const char* op, double b) {
  return ": " + base::FormatNumber(a) + " " + op + " " + base::FormatNumber(b);
}

std::string ReductionName(OpCode op) {
  return op == OpCode::kSum ? "sum" : op == OpCode::kMean ? "mean" : op == OpCode::kMinOf ? "min" : "max";
}

// An out-of-range index, or an element that is not finite.
std::string DescribeIndex(std::uint32_t firstSlot, double index, double result) {
  if (index >= 0 && index < kArrayLength && index == std::floor(index))
    return DescribeInput(static_cast<int>(firstSlot) + static_cast<int>(index), result);
  return "no element " + base::FormatNumber(index) + " in '" + ArrayName(static_cast<int>(firstSlot)) +
         "' (its indices are the integers 0 to 7)";
}

}  // namespace

std::string DescribeInput(int slot, double value) {
  return "input '" + InputName(slot) + "' is " + base::FormatNumber(value);
}

double ApplyUnary(OpCode op, double x) {
  switch (op) {
    case OpCode::kNeg: return -x;
    case OpCode::kNot: return x == 0 ? 1.0 : 0.0;
    case OpCode::kBool: return x == 0 ? 0.0 : 1.0;
    case OpCode::kAbs: return std::fabs(x);
    case OpCode::kSqrt: return std::sqrt(x);
    case OpCode::kExp: return base::Exp(x);
    case OpCode::kLog: return base::Log(x);
    default: KGP_ASSERT(false && "not a unary operation"); return kNaN;
  }
}

double ApplyBinary(OpCode op, double a, double b) {
  switch (op) {
    case OpCode::kAdd: return a + b;
    case OpCode::kSub: return a - b;
    case OpCode::kMul: return a * b;
    case OpCode::kDiv: return a / b;
    case OpCode::kMod: return Mod(a, b);
    case OpCode::kLess: return Less(a, b);
    case OpCode::kLessEqual: return LessEqual(a, b);
    case OpCode::kGreater: return Less(b, a);
    case OpCode::kGreaterEqual: return LessEqual(b, a);
    case OpCode::kEqual: return Equal(a, b);
    case OpCode::kNotEqual: return NotEqual(a, b);
    case OpCode::kMin: return Min(a, b);
    case OpCode::kMax: return Max(a, b);
    default: KGP_ASSERT(false && "not a binary operation"); return kNaN;
  }
}

std::string DescribeNonFinite(OpCode op, std::uint32_t array, double left, double right, double result) {
  switch (op) {
    case OpCode::kDiv:
      return right == 0 ? "division by zero" + Infix(left, "/", right) : "overflow" + Infix(left, "/", right);
    case OpCode::kMod: return "remainder of a division by zero" + Infix(left, "%", right);
    case OpCode::kAdd: return "overflow" + Infix(left, "+", right);
    case OpCode::kSub: return "overflow" + Infix(left, "-", right);
    case OpCode::kMul: return "overflow" + Infix(left, "*", right);
    case OpCode::kSqrt: return "square root of a negative number" + Call("sqrt", right);
    case OpCode::kLog:
      return right == 0 ? "logarithm of zero" + Call("log", right)
                        : "logarithm of a negative number" + Call("log", right);
    case OpCode::kExp: return "overflow" + Call("exp", right);
    case OpCode::kIndex: return DescribeIndex(array, right, result);
    case OpCode::kSum:
    case OpCode::kMean:
    case OpCode::kMinOf:
    case OpCode::kMaxOf:
      return ReductionName(op) + "(" + ArrayName(static_cast<int>(array)) + ") is " + base::FormatNumber(result) +
             " (an element is not finite, or the sum overflows)";
    default: return std::string(GetOpInfo(op).name) + " produced " + base::FormatNumber(result);
  }
}

}  // namespace kgp::fitness::ops
