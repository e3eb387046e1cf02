// Linear-genome programs (paper §3.5.2, after Nordin and Banzhaf): a sequence of
// `dest = source op (register | constant)` instructions, their interpreter, encoding, validator
// and variation operators.
//
// Registers: the 16 sensor inputs (read-only), six work registers a..f and the two motor
// registers m1, m2 (write-only). The work and motor registers start at 0 on every step unless
// the caller keeps a LinearState between steps (the "memory" option).
//
// Encoding (one 32-bit word per instruction, the unit of bit-wise mutation):
//   bits  0-2   dest     0 m1, 1 m2, 2..7 a..f
//   bits  3-5   op       LinearOp
//   bits  6-10  source   0..7 s0..s7, 8..15 l0..l7, 16..21 a..f
//   bit   11    kind     0 register operand, 1 constant operand
//   bits 12-24  operand  constant 0..8191, or register 0..21 in bits 12-16 (17-24 zero)
// Every word decodes to a valid instruction: register fields are reduced modulo 22 and the
// bits no field uses are ignored.
#ifndef KGP_GP_LINEAR_H
#define KGP_GP_LINEAR_H

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/rng.h"
#include "core/gp/method.h"
#include "core/gp/primitives.h"

namespace kgp::gp {

/// The operators: exactly the shared BinaryOps (ORDER BINARY; names in linear.cpp).
using LinearOp = BinaryOp;
inline constexpr int kLinearOpCount = kBinaryOpCount;

/// Destinations: m1, m2, a..f.
inline constexpr int kLinearDestCount = 8;
/// Readable registers: s0..s7, l0..l7, a..f.
inline constexpr int kLinearSourceCount = 2 * kInputsPerKind + 6;
/// Linear constants are 0..kMaxLinearConstant (13 bits, paper Table 3.2).
inline constexpr std::int32_t kMaxLinearConstant = 8191;
/// Hard ceiling on a program's length.
inline constexpr int kMaxLinearInstructions = 4096;

struct Instruction {
  std::uint8_t dest = 0;     ///< 0 m1, 1 m2, 2..7 a..f
  LinearOp op = LinearOp::kAdd;
  std::uint8_t source = 0;   ///< 0..21 (s0..s7, l0..l7, a..f)
  bool immediate = false;    ///< the operand is a constant, not a register
  std::uint16_t operand = 0; ///< constant 0..8191 or register 0..21

  friend bool operator==(const Instruction& a, const Instruction& b) {
    return a.dest == b.dest && a.op == b.op && a.source == b.source && a.immediate == b.immediate &&
           a.operand == b.operand;
  }
  friend bool operator!=(const Instruction& a, const Instruction& b) { return !(a == b); }
};

using LinearProgram = std::vector<Instruction>;

/// The writable registers kept between steps under the memory option, indexed like dest.
struct LinearState {
  std::int32_t reg[kLinearDestCount] = {};
};

/// "+", "-", "*", "SHL", "SHR", "XOR", "OR", "AND".
std::string_view LinearOpName(LinearOp op);
/// "m1", "m2", "a".."f".
std::string_view DestName(int dest);
/// "s0".."s7", "l0".."l7", "a".."f".
std::string_view SourceName(int source);

/// The instruction's 32-bit word (layout in the header comment).
std::uint32_t EncodeInstruction(const Instruction& instruction);
/// The instruction a word stands for (every word is one; see the header comment).
Instruction DecodeInstruction(std::uint32_t word);

/// Runs the program on `in`, starting from and updating *state; returns {m1, m2}. For a
/// memoryless step pass a zeroed state. Never allocates.
ProgramOutputs RunLinear(const LinearProgram& program, const ProgramInputs& in, LinearState* state);

/// "" if the program has 1..maxInstructions valid instructions, else the first problem.
std::string ValidateLinear(const LinearProgram& program, int maxInstructions);

/// A random instruction: each field uniform; the operand a register or a constant with equal odds.
Instruction RandomInstruction(base::Rng& rng);
/// A random program of uniform length 1..maxInstructions.
LinearProgram RandomLinearProgram(base::Rng& rng, int maxInstructions);

/// Variable-length two-point crossover on whole instructions: a non-empty segment of each
/// parent (uniform start, then uniform length to the end) is swapped with the other's. If a
/// child would exceed maxInstructions, new segments are drawn, up to 8 times; if none fits,
/// both stay unchanged. Returns true if the programs were crossed.
bool CrossoverLinear(base::Rng& rng, LinearProgram* a, LinearProgram* b, int maxInstructions);
/// Bit-wise mutation of one instruction: one of its meaningful bits (3 dest + 3 op + 5 source +
/// 1 kind + 13 constant or 5 register bits), chosen uniformly, is flipped and the word decoded.
void MutateInstruction(base::Rng& rng, Instruction* instruction);
/// MutateInstruction on each instruction with probability p; returns how many were mutated.
int MutateLinear(base::Rng& rng, LinearProgram* program, double p);

}  // namespace kgp::gp

#endif
