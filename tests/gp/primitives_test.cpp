#include <catch2/catch.hpp>

#include <climits>
#include <cstdint>

#include "core/gp/primitives.h"

using namespace kgp::gp;

namespace {

enum class F { kAdd, kSub, kMul, kDiv, kShl, kShr };

std::int32_t Apply(F f, std::int32_t a, std::int32_t b) {
  switch (f) {
    case F::kAdd: return WrapAdd(a, b);
    case F::kSub: return WrapSub(a, b);
    case F::kMul: return WrapMul(a, b);
    case F::kDiv: return ProtectedDiv(a, b);
    case F::kShl: return ShiftLeft(a, b);
    case F::kShr: return ShiftRight(a, b);
  }
  return 0;
}

struct Case {
  F f;
  std::int32_t a, b, expected;
};

// The reference table of docs/gp-methods.md ("Integer semantics").
const Case kCases[] = {
    {F::kAdd, INT_MAX, 1, INT_MIN},
    {F::kAdd, INT_MIN, -1, INT_MAX},
    {F::kAdd, -5, 3, -2},
    {F::kSub, INT_MIN, 1, INT_MAX},
    {F::kSub, 0, INT_MIN, INT_MIN},
    {F::kMul, 65536, 65536, 0},
    {F::kMul, INT_MIN, -1, INT_MIN},
    {F::kMul, 46341, 46341, -2147479015},
    {F::kMul, -7, 6, -42},
    {F::kDiv, 7, 0, 1},
    {F::kDiv, 0, 0, 1},
    {F::kDiv, INT_MIN, 0, 1},
    {F::kDiv, INT_MIN, -1, INT_MIN},
    {F::kDiv, 7, -1, -7},
    {F::kDiv, 7, 2, 3},
    {F::kDiv, -7, 2, -3},
    {F::kDiv, 7, -2, -3},
    {F::kDiv, INT_MIN, 2, -1073741824},
    {F::kShl, 1, 31, INT_MIN},
    {F::kShl, 1, 32, 1},
    {F::kShl, 1, 33, 2},
    {F::kShl, 3, -1, INT_MIN},
    {F::kShl, 1, -32, 1},
    {F::kShl, -1, 4, -16},
    {F::kShl, 0x40000000, 1, INT_MIN},
    {F::kShr, -8, 1, -4},
    {F::kShr, -1, 31, -1},
    {F::kShr, -7, 1, -4},
    {F::kShr, INT_MIN, 31, -1},
    {F::kShr, INT_MAX, 30, 1},
    {F::kShr, 256, 36, 16},
    {F::kShr, 256, -28, 16},
    {F::kShr, 1000, 0, 1000},
};

}  // namespace

TEST_CASE("integer primitives match the reference table", "[gp]") {
  for (const Case& c : kCases) {
    INFO("function " << static_cast<int>(c.f) << " (" << c.a << ", " << c.b << ")");
    CHECK(Apply(c.f, c.a, c.b) == c.expected);
  }
}

TEST_CASE("IFLTE compares signed values", "[gp]") {
  CHECK(IfLte(1, 2, 10, 20) == 10);
  CHECK(IfLte(2, 2, 10, 20) == 10);
  CHECK(IfLte(3, 2, 10, 20) == 20);
  CHECK(IfLte(-1, 0, 10, 20) == 10);
  CHECK(IfLte(INT_MIN, INT_MAX, 10, 20) == 10);
  CHECK(IfLte(INT_MAX, INT_MIN, 10, 20) == 20);
}

TEST_CASE("the opcode tables agree with the enum", "[gp]") {
  CHECK(kFunctionSetSize == 10);
  CHECK(OpName(Op::kAdd) == "Add");
  CHECK(OpName(Op::kIflte) == "IFLTE");
  CHECK(OpArity(Op::kIflte) == 4);
  CHECK(OpArity(Op::kCall) == -1);
  for (int i = static_cast<int>(kFirstFunction); i <= static_cast<int>(kLastFunction); ++i) {
    auto op = static_cast<Op>(i);
    CHECK(FunctionByName(OpName(op)) == op);
    CHECK(OpArity(op) >= 2);
  }
  CHECK(FunctionByName("add") == Op::kCount);
  CHECK(FunctionByName("call") == Op::kCount);
  CHECK(FunctionByName("s") == Op::kCount);
}
