#include "core/fitness/fitness.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/base/names.h"
#include "core/base/number_text.h"
#include "core/fitness/detail/bytecode.h"
#include "core/fitness/detail/compiler.h"
#include "core/fitness/detail/disassembler.h"
#include "core/fitness/detail/ops.h"
#include "core/fitness/detail/parser.h"
#include "core/fitness/detail/scanner.h"
#include "core/fitness/detail/vm.h"

namespace kgp::fitness {

// The one place that assembles Programs (Program's members are private to everyone else).
struct ProgramBuilder {
  static Program Make(detail::Chunk chunk, std::vector<ParamInfo> params) {
    Program p;
    p.chunk_ = std::make_shared<const detail::Chunk>(std::move(chunk));
    for (const ParamInfo& info : params) p.values_.push_back(info.value);
    p.params_ = std::move(params);
    return p;
  }
  static const std::shared_ptr<const detail::Chunk>& EmptyChunk() {
    static const std::shared_ptr<const detail::Chunk> chunk = [] {
      detail::Chunk c;
      c.constants = {0.0};
      c.code = {{OpCode::kReturn, 0, static_cast<std::uint16_t>(c.FirstConstantRegister()), 0}};
      c.origins.resize(c.code.size());
      c.frameSize = c.FirstTempRegister();
      return std::make_shared<const detail::Chunk>(std::move(c));
    }();
    return chunk;
  }
};

namespace {

std::vector<ParamInfo> ParamInfos(const Script& script, const std::vector<double>& defaults) {
  std::vector<ParamInfo> params;
  for (std::size_t i = 0; i < script.params.size(); ++i) {
    const Binding& b = script.params[i];
    params.push_back({b.name, defaults[i], defaults[i], b.line, b.column});
  }
  return params;
}

void ApplyOverrides(const std::map<std::string, double>& overrides, Reporter* reporter,
                    std::vector<ParamInfo>* params) {
  std::vector<std::string> names;
  for (const ParamInfo& p : *params) names.push_back(p.name);
  for (const auto& [name, value] : overrides) {
    auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
      std::string guess = base::ClosestName(name, names);
      std::string hint = !guess.empty()  ? " (did you mean '" + guess + "'?)"
                         : names.empty() ? " (the script declares no params)"
                                         : "";
      reporter->Error(0, 0, "unknown param '" + name + "' in the overrides" + hint);
    } else if (!std::isfinite(value)) {
      reporter->Error(0, 0, "the override of param '" + name + "' is " + base::FormatNumber(value) + ", not a finite number");
    } else {
      (*params)[static_cast<std::size_t>(it - names.begin())].value = value;
    }
  }
}

// By position; diagnostics without one (overrides, the error limit) last. Stable, so
// diagnostics at one position keep the order they were found in.
void SortByPosition(base::Diagnostics* ds) {
  auto key = [](const base::Diagnostic& d) { return std::make_pair(d.line > 0 ? d.line : INT_MAX, d.column); };
  auto before = [&](const base::Diagnostic& a, const base::Diagnostic& b) { return key(a) < key(b); };
  std::stable_sort(ds->begin(), ds->end(), before);
}

bool CheckLength(std::string_view source, Reporter* reporter) {
  if (source.size() <= kMaxSourceBytes) return true;
  int line, column;
  base::LineColumnAt(source, kMaxSourceBytes, &line, &column);
  reporter->Error(line, column,
                  "the script is " + std::to_string(source.size()) + " bytes long; the limit is " +
                      std::to_string(kMaxSourceBytes) + " bytes (it is passed here)");
  return false;
}

bool CompileChecked(std::string_view source, const std::map<std::string, double>& overrides,
                    const CompileOptions& options, Reporter* reporter, Program* out) {
  if (!CheckLength(source, reporter)) return false;
  std::vector<Token> tokens = Scan(source, reporter);
  Script script;
  if (!Parse(source, tokens, reporter, &script) || reporter->ErrorCount() > 0) return false;
  detail::Chunk chunk;
  std::vector<double> defaults;
  if (!CompileScript(script, options, reporter, &chunk, &defaults)) return false;
  std::vector<ParamInfo> params = ParamInfos(script, defaults);
  ApplyOverrides(overrides, reporter, &params);
  if (reporter->ErrorCount() > 0) return false;
  *out = ProgramBuilder::Make(std::move(chunk), std::move(params));
  return true;
}

}  // namespace

// [SECTION] Program -------------------------------------------------------------------------------

Program::Program() : chunk_(ProgramBuilder::EmptyChunk()) {}

double Program::Evaluate(const FitnessInputs& in) const { return Run(*chunk_, values_.data(), in); }

base::Diagnostic Program::ExplainNonFinite(const FitnessInputs& in) const {
  NonFiniteOrigin origin;
  double result = RunTraced(*chunk_, values_.data(), in, &origin);
  base::Diagnostic d;
  if (std::isfinite(result)) return d;
  auto index = static_cast<std::size_t>(origin.instruction);
  const Instruction& ins = chunk_->code[index];
  const detail::Chunk::Origin& from = chunk_->origins[index];
  bool input = origin.input >= 0;
  const detail::Chunk::Position& at = input ? (origin.inputIsB ? from.b : from.a) : from.op;
  std::uint32_t array = ins.op == OpCode::kIndex ? ins.b : ins.a;
  std::string why = input ? ops::DescribeInput(origin.input, origin.value)
                    : ins.op == OpCode::kReturn
                        ? "a value that is not finite"
                        : ops::DescribeNonFinite(ins.op, array, origin.left, origin.right, origin.value);
  d.severity = base::Severity::kWarning;
  d.line = at.line;
  d.column = at.column;
  d.message = "fitness is " + base::FormatNumber(result) + ": " + why;
  return d;
}

bool Program::SetParam(std::string_view name, double value) {
  if (!std::isfinite(value)) return false;
  for (std::size_t i = 0; i < params_.size(); ++i) {
    if (params_[i].name != name) continue;
    params_[i].value = value;
    values_[i] = value;
    return true;
  }
  return false;
}

std::string Program::Disassemble() const { return DisassembleChunk(*chunk_, params_); }

std::size_t Program::InstructionCount() const { return chunk_->code.size(); }

// [SECTION] Compilation and evaluation ------------------------------------------------------------

bool CompileSource(std::string_view source, const std::map<std::string, double>& overrides,
                   const CompileOptions& options, Program* out, base::Diagnostics* diags) {
  base::Diagnostics found;
  Reporter reporter(&found);
  bool ok = CompileChecked(source, overrides, options, &reporter, out);
  SortByPosition(&found);
  diags->insert(diags->end(), found.begin(), found.end());
  return ok;
}

bool Compile(std::string_view source, const std::map<std::string, double>& overrides, Program* out,
             base::Diagnostics* diags) {
  return CompileSource(source, overrides, CompileOptions{}, out, diags);
}

bool Compile(std::string_view source, Program* out, base::Diagnostics* diags) {
  return Compile(source, {}, out, diags);
}

double EvaluateFitness(const Program& program, const FitnessInputs& in, NonFiniteReport* report) {
  double value = program.Evaluate(in);
  if (std::isfinite(value)) return value;
  if (report && report->count++ == 0) {
    report->first = program.ExplainNonFinite(in);
    report->firstInputs = in;
  }
  return kWorstFitness;
}


}  // namespace kgp::fitness
