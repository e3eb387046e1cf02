#include "core/fitness/detail/bytecode.h"

#include <iterator>

#include "core/base/assert.h"

namespace kgp::fitness {
namespace {

using S = OpShape;

// ORDER OP
const OpInfo kOpInfo[] = {
    {"move", S::kMove},
    {"sum", S::kReduce},
    {"mean", S::kReduce},
    {"min.of", S::kReduce},
    {"max.of", S::kReduce},
    {"index", S::kIndex},
    {"neg", S::kUnary},
    {"not", S::kTest},
    {"bool", S::kTest},
    {"abs", S::kUnary},
    {"sqrt", S::kUnary},
    {"exp", S::kUnary},
    {"log", S::kUnary},
    {"add", S::kBinary},
    {"sub", S::kBinary},
    {"mul", S::kBinary},
    {"div", S::kBinary},
    {"mod", S::kBinary},
    {"lt", S::kBinary},
    {"le", S::kBinary},
    {"gt", S::kBinary},
    {"ge", S::kBinary},
    {"eq", S::kBinary},
    {"ne", S::kBinary},
    {"min", S::kBinary},
    {"max", S::kBinary},
    {"select", S::kSelect},
    {"jump", S::kJump},
    {"jump.false", S::kBranch},
    {"and.jump", S::kBranch},
    {"or.jump", S::kBranch},
    {"unless.lt", S::kCompare},
    {"unless.le", S::kCompare},
    {"unless.gt", S::kCompare},
    {"unless.ge", S::kCompare},
    {"unless.eq", S::kCompare},
    {"unless.ne", S::kCompare},
    {"nan.exit", S::kNanExit},
    {"return", S::kReturn},
};
static_assert(std::size(kOpInfo) == kOpCount, "ORDER OP: kOpInfo must list every opcode");

}  // namespace

const OpInfo& GetOpInfo(OpCode op) {
  auto index = static_cast<std::size_t>(op);
  KGP_ASSERT(index < std::size(kOpInfo));
  return kOpInfo[index];
}

}  // namespace kgp::fitness
