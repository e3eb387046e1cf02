#include "core/gp/primitives.h"

#include "core/base/assert.h"
#include "core/base/enum_table.h"

namespace kgp::gp {
namespace {

struct OpInfo {
  Op op;
  std::string_view name;
  int arity;
};

// ORDER OP
constexpr OpInfo kOpInfo[] = {
    {Op::kConst, "const", 0}, {Op::kSensor, "s", 0}, {Op::kLight, "l", 0},     {Op::kArg, "ARG", 0},
    {Op::kAdd, "Add", 2},     {Op::kSub, "Sub", 2},  {Op::kMul, "Mul", 2},     {Op::kShl, "SHL", 2},
    {Op::kShr, "SHR", 2},     {Op::kXor, "XOR", 2},  {Op::kOr, "OR", 2},       {Op::kAnd, "AND", 2},
    {Op::kDiv, "Div", 2},     {Op::kIflte, "IFLTE", 4}, {Op::kCall, "call", -1},
};
static_assert(base::IsEnumTable(kOpInfo, &OpInfo::op), "ORDER OP: one kOpInfo row per opcode, in order");

const OpInfo& Info(Op op) {
  KGP_ASSERT(static_cast<int>(op) < kOpCount);
  return kOpInfo[static_cast<int>(op)];
}

}  // namespace

std::string_view OpName(Op op) { return Info(op).name; }

int OpArity(Op op) { return Info(op).arity; }

Op FunctionByName(std::string_view name) {
  for (int i = static_cast<int>(kFirstFunction); i <= static_cast<int>(kLastFunction); ++i)
    if (kOpInfo[i].name == name) return kOpInfo[i].op;
  return Op::kCount;
}

}  // namespace kgp::gp
