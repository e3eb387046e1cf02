#include "core/fitness/detail/bytecode.h"

#include <iterator>

#include "core/base/assert.h"
#include "core/base/enum_table.h"

namespace kgp::fitness {
namespace {

using S = OpShape;

// ORDER OP
constexpr OpInfo kOpInfo[] = {
    {OpCode::kMove, "move", S::kMove},
    {OpCode::kSum, "sum", S::kReduce},
    {OpCode::kMean, "mean", S::kReduce},
    {OpCode::kMinOf, "min.of", S::kReduce},
    {OpCode::kMaxOf, "max.of", S::kReduce},
    {OpCode::kIndex, "index", S::kIndex},
    {OpCode::kNeg, "neg", S::kUnary},
    {OpCode::kNot, "not", S::kTest},
    {OpCode::kBool, "bool", S::kTest},
    {OpCode::kAbs, "abs", S::kUnary},
    {OpCode::kSqrt, "sqrt", S::kUnary},
    {OpCode::kExp, "exp", S::kUnary},
    {OpCode::kLog, "log", S::kUnary},
    {OpCode::kAdd, "add", S::kBinary},
    {OpCode::kSub, "sub", S::kBinary},
    {OpCode::kMul, "mul", S::kBinary},
    {OpCode::kDiv, "div", S::kBinary},
    {OpCode::kMod, "mod", S::kBinary},
    {OpCode::kLess, "lt", S::kBinary},
    {OpCode::kLessEqual, "le", S::kBinary},
    {OpCode::kGreater, "gt", S::kBinary},
    {OpCode::kGreaterEqual, "ge", S::kBinary},
    {OpCode::kEqual, "eq", S::kBinary},
    {OpCode::kNotEqual, "ne", S::kBinary},
    {OpCode::kMin, "min", S::kBinary},
    {OpCode::kMax, "max", S::kBinary},
    {OpCode::kSelect, "select", S::kSelect},
    {OpCode::kJump, "jump", S::kJump},
    {OpCode::kJumpIfFalse, "jump.false", S::kBranch},
    {OpCode::kAndJump, "and.jump", S::kBranch},
    {OpCode::kOrJump, "or.jump", S::kBranch},
    {OpCode::kUnlessLess, "unless.lt", S::kCompare},
    {OpCode::kUnlessLessEqual, "unless.le", S::kCompare},
    {OpCode::kUnlessGreater, "unless.gt", S::kCompare},
    {OpCode::kUnlessGreaterEqual, "unless.ge", S::kCompare},
    {OpCode::kUnlessEqual, "unless.eq", S::kCompare},
    {OpCode::kUnlessNotEqual, "unless.ne", S::kCompare},
    {OpCode::kNanExit, "nan.exit", S::kNanExit},
    {OpCode::kReturn, "return", S::kReturn},
};
static_assert(base::IsEnumTable(kOpInfo, &OpInfo::op), "ORDER OP: kOpInfo lists every opcode, in order");

}  // namespace

const OpInfo& GetOpInfo(OpCode op) {
  auto index = static_cast<std::size_t>(op);
  KGP_ASSERT(index < std::size(kOpInfo));
  return kOpInfo[index];
}

}  // namespace kgp::fitness
