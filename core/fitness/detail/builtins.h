// The language's built-in names: inputs (one slot per FitnessInputs field), the two sensor
// arrays and the functions. Shared by the parser (resolution), the compiler and the
// disassembler; the public surface is in fitness.h.
#ifndef KGP_FITNESS_DETAIL_BUILTINS_H
#define KGP_FITNESS_DETAIL_BUILTINS_H

#include <string>
#include <string_view>
#include <vector>

#include "core/fitness/detail/bytecode.h"

namespace kgp::fitness {

/// Input slots, in FitnessInputs field order.
inline constexpr int kInputM1 = 0;
inline constexpr int kInputS0 = 2;   ///< s0..s7 are slots 2..9
inline constexpr int kInputL0 = 10;  ///< l0..l7 are slots 10..17
inline constexpr int kArrayLength = 8;
inline constexpr int kInputCount = 23;

/// The slot of the input called `name`, or -1.
int FindInput(std::string_view name);
/// The name of input slot `slot` (0 <= slot < kInputCount).
const std::string& InputName(int slot);

/// The first slot of the array called `name` ("s" or "l"), or -1.
int FindArray(std::string_view name);
/// "s" or "l" for an array's first slot.
const char* ArrayName(int firstSlot);

/// How a function's arguments are shaped and what it compiles to.
enum class FunctionShape {
  kUnary,   ///< f(x) -> `unary`
  kMinMax,  ///< f(a, b, ...) -> a chain of `binary`, or f(array) -> `reduce`
  kClamp,   ///< clamp(x, lo, hi) = min(max(x, lo), hi)
  kReduce,  ///< f(array) -> `reduce`
};

struct FunctionInfo {
  const char* name;
  FunctionShape shape;
  OpCode unary;       ///< kUnary: the operation
  OpCode binary;      ///< kMinMax: the pairwise operation
  OpCode reduce;      ///< kMinMax, kReduce: the operation over an array
  const char* takes;  ///< for messages, e.g. "one number"
  const char* usage;  ///< for messages, e.g. "abs(x)"
};

/// The function called `name`, or nullptr.
const FunctionInfo* FindFunction(std::string_view name);

/// Every built-in name (inputs, arrays, functions), for "did you mean" suggestions.
const std::vector<std::string>& BuiltinNames();
/// The function names only.
const std::vector<std::string>& FunctionNames();

}  // namespace kgp::fitness

#endif
