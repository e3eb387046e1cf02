// The fitness VM's bytecode: three-address instructions over one frame of registers.
//
// Frame layout (register = index into the frame):
//   [0, 23)        the inputs, in FitnessInputs order (m1 m2 s0..s7 l0..l7 collided ...)
//   [23, +P)       the params' current values
//   [.., +K)       the constants
//   [.., +L)       the let bindings that affect the result
//   [.., +T)       temporaries
// A leaf (input, param, constant, let) is just its register, so it costs no instruction. The
// whole frame is bounded by kFrameCapacity; jumps only go forward, so every program ends.
#ifndef KGP_FITNESS_DETAIL_BYTECODE_H
#define KGP_FITNESS_DETAIL_BYTECODE_H

#include <cstdint>
#include <string>
#include <vector>

#include "core/fitness/fitness.h"

namespace kgp::fitness {

// ORDER OP: the enum, kOpInfo in bytecode.cpp and the switch in vm.cpp list the opcodes in
// this order; each checks kOpCount. r[x] is register x.
enum class OpCode : std::uint8_t {
  kMove,          ///< r[d] = r[a]
  // Array reductions over r[a] .. r[a+7] (the s or l inputs): r[d] = f(array).
  kSum,
  kMean,
  kMinOf,
  kMaxOf,
  kIndex,         ///< r[d] = r[b + r[a]]: element r[a] of the array starting at b; NaN unless 0..7
  // Unary: r[d] = f(r[a]).
  kNeg,
  kNot,           ///< 1 if r[a] == 0 else 0 (NaN stays NaN)
  kBool,          ///< 0 if r[a] == 0 else 1 (NaN stays NaN)
  kAbs,
  kSqrt,
  kExp,
  kLog,
  // Binary: r[d] = r[a] op r[b].
  kAdd,
  kSub,
  kMul,
  kDiv,
  kMod,
  kLess,
  kLessEqual,
  kGreater,
  kGreaterEqual,
  kEqual,
  kNotEqual,
  kMin,
  kMax,
  kSelect,  ///< r[d] = r[a] != 0 ? r[d] : r[b], NaN if r[a] is: a branch-free if (r[d] holds the then-value)
  // Control; b is the target instruction. A conditional jump has three ways out: taken, not
  // taken (it then skips the next instruction) and NaN (it falls into the next instruction, a
  // kNanExit that makes the whole if-expression NaN).
  kJump,         ///< go to b
  kJumpIfFalse,  ///< go to b if r[a] == 0
  kAndJump,      ///< if r[a] is 0 or NaN: r[d] = r[a] (as 0 or NaN), go to b
  kOrJump,       ///< if r[a] is nonzero: r[d] = 1 (NaN if r[a] is NaN), go to b
  // A comparison fused with the jump of an `if`; here d is the target: go to d unless
  // r[a] op r[b].
  kUnlessLess,
  kUnlessLessEqual,
  kUnlessGreater,
  kUnlessGreaterEqual,
  kUnlessEqual,
  kUnlessNotEqual,
  kNanExit,  ///< r[d] = NaN, go to b: where a conditional jump sends a NaN condition
  kReturn,        ///< the result is r[a]
  kCount,         ///< not an opcode: the number of opcodes
};
inline constexpr int kOpCount = static_cast<int>(OpCode::kCount);

/// How an instruction uses its fields; drives register relocation, the disassembler and the
/// non-finite tracer.
enum class OpShape : std::uint8_t {
  kMove,     ///< d <- a
  kReduce,   ///< d <- f(array at a)
  kIndex,    ///< d <- array at b, element a
  kUnary,    ///< d <- f(a)
  kTest,     ///< d <- truth of a (kNot, kBool)
  kBinary,   ///< d <- a op b
  kSelect,   ///< tests a; d <- d or b
  kJump,     ///< -> b
  kBranch,   ///< tests a; may set d; -> b
  kCompare,  ///< compares a with b; -> d
  kNanExit,  ///< d <- NaN; -> b
  kReturn,   ///< a
};

struct OpInfo {
  OpCode op;
  const char* name;  ///< disassembler mnemonic
  OpShape shape;
};

/// Name and shape of `op`.
const OpInfo& GetOpInfo(OpCode op);

/// One instruction; which fields are registers depends on the shape.
struct Instruction {
  OpCode op = OpCode::kReturn;
  std::uint16_t d = 0, a = 0, b = 0;
};
static_assert(sizeof(Instruction) == 8, "instructions stay compact");

/// Registers in one frame (8 KiB of doubles on the C stack during evaluation).
inline constexpr int kFrameCapacity = 1024;
/// Register of input slot 0; the params follow the inputs.
inline constexpr int kFirstParamRegister = 23;

namespace detail {

/// A compiled script, immutable once built; shared by copies of a Program.
struct Chunk {
  struct Position {
    int line = 0, column = 0;
  };
  /// Where an instruction comes from: its operation and its a and b operands.
  struct Origin {
    Position op, a, b;
  };
  std::vector<Instruction> code;
  std::vector<Origin> origins;          ///< one per instruction
  std::vector<double> constants;        ///< in register order, after the params
  std::vector<std::string> localNames;  ///< let names, in register order after the constants
  int paramCount = 0;
  int frameSize = 0;                    ///< registers used (<= kFrameCapacity)

  int FirstConstantRegister() const { return kFirstParamRegister + paramCount; }
  int FirstLocalRegister() const { return FirstConstantRegister() + static_cast<int>(constants.size()); }
  int FirstTempRegister() const { return FirstLocalRegister() + static_cast<int>(localNames.size()); }
};

}  // namespace detail

}  // namespace kgp::fitness

#endif
