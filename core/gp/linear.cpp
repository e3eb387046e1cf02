#include "core/gp/linear.h"

#include <cstring>

#include "core/base/assert.h"

namespace kgp::gp {
namespace {

// ORDER BINARY
constexpr std::string_view kLinearOpNames[] = {"+", "-", "*", "SHL", "SHR", "XOR", "OR", "AND"};
static_assert(sizeof kLinearOpNames / sizeof kLinearOpNames[0] == kLinearOpCount, "ORDER BINARY");

constexpr std::string_view kDestNames[kLinearDestCount] = {"m1", "m2", "a", "b", "c", "d", "e", "f"};
constexpr std::string_view kSourceNames[kLinearSourceCount] = {
    "s0", "s1", "s2", "s3", "s4", "s5", "s6", "s7", "l0", "l1", "l2",
    "l3", "l4", "l5", "l6", "l7", "a",  "b",  "c",  "d",  "e",  "f"};

// The interpreter's register file: the sources 0..21 as numbered above, then m1, m2.
constexpr int kFileSize = kLinearSourceCount + 2;
constexpr int kWorkBase = 2 * kInputsPerKind;  // file index of a
// File index of each destination.
constexpr std::uint8_t kDestSlot[kLinearDestCount] = {kFileSize - 2, kFileSize - 1, kWorkBase,     kWorkBase + 1,
                                                      kWorkBase + 2, kWorkBase + 3, kWorkBase + 4, kWorkBase + 5};

constexpr int kRegisterOperandBits = 5;
constexpr int kConstantOperandBits = 13;
constexpr int kFixedFieldBits = 12;  // dest, op, source, kind

}  // namespace

std::string_view LinearOpName(LinearOp op) {
  KGP_ASSERT(static_cast<int>(op) < kLinearOpCount);
  return kLinearOpNames[static_cast<int>(op)];
}

std::string_view DestName(int dest) {
  KGP_ASSERT(dest >= 0 && dest < kLinearDestCount);
  return kDestNames[dest];
}

std::string_view SourceName(int source) {
  KGP_ASSERT(source >= 0 && source < kLinearSourceCount);
  return kSourceNames[source];
}

std::uint32_t EncodeInstruction(const Instruction& ins) {
  return static_cast<std::uint32_t>(ins.dest) | static_cast<std::uint32_t>(ins.op) << 3 |
         static_cast<std::uint32_t>(ins.source) << 6 | static_cast<std::uint32_t>(ins.immediate) << 11 |
         static_cast<std::uint32_t>(ins.operand) << 12;
}

Instruction DecodeInstruction(std::uint32_t word) {
  Instruction ins;
  ins.dest = static_cast<std::uint8_t>(word & 7u);
  ins.op = static_cast<LinearOp>((word >> 3) & 7u);
  ins.source = static_cast<std::uint8_t>(((word >> 6) & 31u) % kLinearSourceCount);
  ins.immediate = ((word >> 11) & 1u) != 0;
  ins.operand = ins.immediate ? static_cast<std::uint16_t>((word >> 12) & 8191u)
                              : static_cast<std::uint16_t>(((word >> 12) & 31u) % kLinearSourceCount);
  return ins;
}

ProgramOutputs RunLinear(const LinearProgram& program, const ProgramInputs& in, LinearState* state) {
  std::int32_t r[32] = {};  // the register file, padded so a masked operand index stays inside
  std::memcpy(r, in.s, sizeof in.s);
  std::memcpy(r + kInputsPerKind, in.l, sizeof in.l);
  for (int d = 0; d < kLinearDestCount; ++d) r[kDestSlot[d]] = state->reg[d];
  for (const Instruction& ins : program) {
    std::int32_t a = r[ins.source];
    // Branch-free operand: whether it is a constant is unpredictable from one instruction to the next.
    std::uint32_t constMask = 0u - static_cast<std::uint32_t>(ins.immediate);
    auto reg = static_cast<std::uint32_t>(r[ins.operand & 31u]);
    auto b = static_cast<std::int32_t>((ins.operand & constMask) | (reg & ~constMask));
    std::int32_t v = ApplyBinary(ins.op, a, b);
    r[kDestSlot[ins.dest]] = v;
  }
  for (int d = 0; d < kLinearDestCount; ++d) state->reg[d] = r[kDestSlot[d]];
  ProgramOutputs out;
  out.m1 = state->reg[0];
  out.m2 = state->reg[1];
  return out;
}

std::string ValidateLinear(const LinearProgram& program, int maxInstructions) {
  if (program.empty()) return "no instructions";
  if (static_cast<int>(program.size()) > maxInstructions || static_cast<int>(program.size()) > kMaxLinearInstructions)
    return std::to_string(program.size()) + " instructions; the maximum is " + std::to_string(maxInstructions);
  for (std::size_t i = 0; i < program.size(); ++i) {
    const Instruction& ins = program[i];
    std::string at = "instruction " + std::to_string(i + 1) + ": ";
    if (ins.dest >= kLinearDestCount) return at + "destination " + std::to_string(ins.dest);
    if (static_cast<int>(ins.op) >= kLinearOpCount) return at + "operator " + std::to_string(static_cast<int>(ins.op));
    if (ins.source >= kLinearSourceCount) return at + "source register " + std::to_string(ins.source);
    int hi = ins.immediate ? kMaxLinearConstant : kLinearSourceCount - 1;
    if (ins.operand > hi) return at + (ins.immediate ? "constant " : "operand register ") + std::to_string(ins.operand);
  }
  return "";
}

Instruction RandomInstruction(base::Rng& rng) {
  Instruction ins;
  ins.dest = static_cast<std::uint8_t>(base::UniformInt(rng, kLinearDestCount));
  ins.op = static_cast<LinearOp>(base::UniformInt(rng, kLinearOpCount));
  ins.source = static_cast<std::uint8_t>(base::UniformInt(rng, kLinearSourceCount));
  ins.immediate = base::UniformInt(rng, 2) == 1;
  std::uint32_t bound = ins.immediate ? kMaxLinearConstant + 1 : kLinearSourceCount;
  ins.operand = static_cast<std::uint16_t>(base::UniformInt(rng, bound));
  return ins;
}

LinearProgram RandomLinearProgram(base::Rng& rng, int maxInstructions) {
  KGP_ASSERT(maxInstructions >= 1);
  auto length = static_cast<int>(base::UniformInt(rng, static_cast<std::uint32_t>(maxInstructions))) + 1;
  LinearProgram program;
  program.reserve(static_cast<std::size_t>(length));
  for (int i = 0; i < length; ++i) program.push_back(RandomInstruction(rng));
  return program;
}

namespace {

struct Segment {
  int start = 0, length = 0;
};

Segment RandomSegment(base::Rng& rng, const LinearProgram& p) {
  Segment s;
  s.start = static_cast<int>(base::UniformInt(rng, static_cast<std::uint32_t>(p.size())));
  s.length = static_cast<int>(base::UniformInt(rng, static_cast<std::uint32_t>(p.size()) - s.start)) + 1;
  return s;
}

// `host` with segment `h` replaced by `donor`'s segment `d`.
LinearProgram Splice(const LinearProgram& host, Segment h, const LinearProgram& donor, Segment d) {
  LinearProgram out;
  out.reserve(host.size() - h.length + d.length);
  out.insert(out.end(), host.begin(), host.begin() + h.start);
  out.insert(out.end(), donor.begin() + d.start, donor.begin() + d.start + d.length);
  out.insert(out.end(), host.begin() + h.start + h.length, host.end());
  return out;
}

}  // namespace

bool CrossoverLinear(base::Rng& rng, LinearProgram* a, LinearProgram* b, int maxInstructions) {
  KGP_ASSERT(!a->empty() && !b->empty());
  constexpr int kAttempts = 8;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    Segment sa = RandomSegment(rng, *a);
    Segment sb = RandomSegment(rng, *b);
    int lengthA = static_cast<int>(a->size()) - sa.length + sb.length;
    int lengthB = static_cast<int>(b->size()) - sb.length + sa.length;
    if (lengthA > maxInstructions || lengthB > maxInstructions) continue;
    LinearProgram childA = Splice(*a, sa, *b, sb);
    LinearProgram childB = Splice(*b, sb, *a, sa);
    *a = std::move(childA);
    *b = std::move(childB);
    return true;
  }
  return false;
}

void MutateInstruction(base::Rng& rng, Instruction* instruction) {
  // The meaningful bits are the word's low bits, contiguous: the fixed fields, then the operand.
  int bits = kFixedFieldBits + (instruction->immediate ? kConstantOperandBits : kRegisterOperandBits);
  std::uint32_t bit = base::UniformInt(rng, static_cast<std::uint32_t>(bits));
  *instruction = DecodeInstruction(EncodeInstruction(*instruction) ^ (1u << bit));
}

int MutateLinear(base::Rng& rng, LinearProgram* program, double p) {
  int mutated = 0;
  for (Instruction& ins : *program) {
    if (!base::Bernoulli(rng, p)) continue;
    MutateInstruction(rng, &ins);
    ++mutated;
  }
  return mutated;
}

}  // namespace kgp::gp
