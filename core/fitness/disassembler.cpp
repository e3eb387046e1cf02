#include "core/base/number_text.h"
#include "core/fitness/detail/disassembler.h"

#include <cstdio>

#include "core/fitness/detail/builtins.h"

namespace kgp::fitness {
namespace {

std::string Plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// A register by what it holds: an input or param name, a constant's value, a let's name, or
// t0, t1, ... for temporaries.
std::string RegisterName(const detail::Chunk& chunk, const std::vector<ParamInfo>& params, int r) {
  if (r < kFirstParamRegister) return InputName(r);
  if (r < chunk.FirstConstantRegister()) return params[static_cast<std::size_t>(r - kFirstParamRegister)].name;
  if (r < chunk.FirstLocalRegister())
    return base::FormatNumber(chunk.constants[static_cast<std::size_t>(r - chunk.FirstConstantRegister())]);
  if (r < chunk.FirstTempRegister()) return chunk.localNames[static_cast<std::size_t>(r - chunk.FirstLocalRegister())];
  return "t" + std::to_string(r - chunk.FirstTempRegister());
}

std::string Operands(const detail::Chunk& chunk, const std::vector<ParamInfo>& params, const Instruction& ins) {
  auto reg = [&](int r) { return RegisterName(chunk, params, r); };
  std::string target = "-> " + std::to_string(ins.b);
  switch (GetOpInfo(ins.op).shape) {
    case OpShape::kReduce: return reg(ins.d) + ", " + ArrayName(ins.a);
    case OpShape::kIndex: return reg(ins.d) + ", " + ArrayName(ins.b) + "[" + reg(ins.a) + "]";
    case OpShape::kBinary: return reg(ins.d) + ", " + reg(ins.a) + ", " + reg(ins.b);
    case OpShape::kJump: return target;
    case OpShape::kNanExit: return reg(ins.d) + " " + target;
    case OpShape::kBranch: return (ins.op == OpCode::kJumpIfFalse ? "" : reg(ins.d) + ", ") + reg(ins.a) + " " + target;
    case OpShape::kCompare: return reg(ins.a) + ", " + reg(ins.b) + " -> " + std::to_string(ins.d);
    case OpShape::kSelect: return reg(ins.d) + ", " + reg(ins.a) + " ? " + reg(ins.d) + " : " + reg(ins.b);
    case OpShape::kReturn: return reg(ins.a);
    default: return reg(ins.d) + ", " + reg(ins.a);
  }
}

}  // namespace

std::string DisassembleChunk(const detail::Chunk& chunk, const std::vector<ParamInfo>& params) {
  auto temps = static_cast<std::size_t>(chunk.frameSize - chunk.FirstTempRegister());
  std::string out =
      "; " + Plural(chunk.code.size(), "instruction", "instructions") +
      "; registers: " + std::to_string(kFirstParamRegister) + " inputs, " + Plural(params.size(), "param", "params") +
      ", " + Plural(chunk.constants.size(), "constant", "constants") + ", " +
      Plural(chunk.localNames.size(), "let", "lets") + ", " + Plural(temps, "temporary", "temporaries") + "\n";
  for (const ParamInfo& p : params)
    out += "; param " + p.name + " = " + base::FormatNumber(p.value) + " (default " + base::FormatNumber(p.defaultValue) + ")\n";
  for (std::size_t i = 0; i < chunk.code.size(); ++i) {
    const Instruction& ins = chunk.code[i];
    const detail::Chunk::Position& at = chunk.origins[i].op;
    std::string where = std::to_string(at.line) + ":" + std::to_string(at.column);
    char prefix[64];
    std::snprintf(prefix, sizeof prefix, "%5zu  %-7s %-11s ", i, where.c_str(), GetOpInfo(ins.op).name);
    out += prefix + Operands(chunk, params, ins) + "\n";
  }
  return out;
}

}  // namespace kgp::fitness
