#include "core/fitness/detail/builtins.h"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <iterator>
#include <type_traits>

#include "core/base/assert.h"

namespace kgp::fitness {
namespace {

// The VM reads inputs by slot from the object representation of FitnessInputs, so the struct
// must be exactly kInputCount doubles in slot order.
static_assert(std::is_standard_layout_v<FitnessInputs>);
static_assert(sizeof(FitnessInputs) == kInputCount * sizeof(double));
static_assert(offsetof(FitnessInputs, m1) == kInputM1 * sizeof(double));
static_assert(offsetof(FitnessInputs, s) == kInputS0 * sizeof(double));
static_assert(offsetof(FitnessInputs, l) == kInputL0 * sizeof(double));
static_assert(offsetof(FitnessInputs, collided) == 18 * sizeof(double));
static_assert(offsetof(FitnessInputs, heading) == 22 * sizeof(double));
static_assert(kFirstParamRegister == kInputCount, "the frame starts with the inputs");

std::vector<std::string> MakeInputNames() {
  std::vector<std::string> names = {"m1", "m2"};
  for (int i = 0; i < kArrayLength; ++i) names.push_back("s" + std::to_string(i));
  for (int i = 0; i < kArrayLength; ++i) names.push_back("l" + std::to_string(i));
  for (const char* n : {"collided", "speed", "x", "y", "heading"}) names.push_back(n);
  KGP_ASSERT(names.size() == static_cast<std::size_t>(kInputCount));
  return names;
}

using Shape = FunctionShape;
constexpr OpCode kNone = OpCode::kReturn;  // an unused operation field

const FunctionInfo kFunctions[] = {
    {"abs", Shape::kUnary, OpCode::kAbs, kNone, kNone, "one number", "abs(x)"},
    {"sqrt", Shape::kUnary, OpCode::kSqrt, kNone, kNone, "one number", "sqrt(x)"},
    {"exp", Shape::kUnary, OpCode::kExp, kNone, kNone, "one number", "exp(x)"},
    {"log", Shape::kUnary, OpCode::kLog, kNone, kNone, "one number", "log(x)"},
    {"min", Shape::kMinMax, kNone, OpCode::kMin, OpCode::kMinOf, "two or more numbers, or one array",
     "min(a, b, ...) or min(s)"},
    {"max", Shape::kMinMax, kNone, OpCode::kMax, OpCode::kMaxOf, "two or more numbers, or one array",
     "max(a, b, ...) or max(s)"},
    {"clamp", Shape::kClamp, kNone, kNone, kNone, "three numbers", "clamp(x, lo, hi)"},
    {"sum", Shape::kReduce, kNone, kNone, OpCode::kSum, "one array", "sum(s) or sum(l)"},
    {"mean", Shape::kReduce, kNone, kNone, OpCode::kMean, "one array", "mean(s) or mean(l)"},
};

}  // namespace

const std::vector<std::string>& InputNames() {
  static const std::vector<std::string> names = MakeInputNames();
  return names;
}

int FindInput(std::string_view name) {
  const std::vector<std::string>& names = InputNames();
  auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

const std::string& InputName(int slot) {
  KGP_ASSERT(slot >= 0 && slot < kInputCount);
  return InputNames()[static_cast<std::size_t>(slot)];
}

bool SetInput(FitnessInputs* in, std::string_view name, double value) {
  int slot = FindInput(name);
  if (slot < 0) return false;
  unsigned char* bytes = reinterpret_cast<unsigned char*>(in);
  std::memcpy(bytes + static_cast<std::size_t>(slot) * sizeof(double), &value, sizeof value);
  return true;
}

int FindArray(std::string_view name) {
  if (name == "s") return kInputS0;
  if (name == "l") return kInputL0;
  return -1;
}

const char* ArrayName(int firstSlot) { return firstSlot == kInputL0 ? "l" : "s"; }

const FunctionInfo* FindFunction(std::string_view name) {
  for (const FunctionInfo& f : kFunctions)
    if (name == f.name) return &f;
  return nullptr;
}

const std::vector<std::string>& FunctionNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const FunctionInfo& f : kFunctions) v.push_back(f.name);
    return v;
  }();
  return names;
}

const std::vector<std::string>& BuiltinNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v = InputNames();
    v.push_back("s");
    v.push_back("l");
    v.insert(v.end(), FunctionNames().begin(), FunctionNames().end());
    return v;
  }();
  return names;
}

}  // namespace kgp::fitness
