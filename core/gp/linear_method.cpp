#include "core/gp/linear_method.h"

#include "core/base/assert.h"
#include "core/gp/detail/method_json.h"
#include "core/gp/linear_text.h"

namespace kgp::gp {
namespace {

// A JSON integer that fits an int32.
bool Int32Of(const base::Json& v, std::int32_t* out) {
  if (!v.is_number_integer()) return false;
  if (v.is_number_unsigned() ? v.get<std::uint64_t>() > INT32_MAX
                             : (v.get<std::int64_t>() < INT32_MIN || v.get<std::int64_t>() > INT32_MAX))
    return false;
  *out = static_cast<std::int32_t>(v.get<std::int64_t>());
  return true;
}

}  // namespace

bool ReadParams(const base::Json& json, const std::string& path, LinearParams* out, base::Diagnostics* errors) {
  auto readKeys = [](base::ObjectReader* r, LinearParams* p) { ReadParamTable(r, kLinearParamTable, p); };
  return ReadParamsOver(json, path, readKeys, out, errors);
}

base::Json ParamsJson(const LinearParams& params) { return ParamTableJson(kLinearParamTable, params); }

LinearMethod::LinearMethod(const LinearParams& params) : PopulationMethod("linear", params) {
  KGP_ASSERT(params.maxInstructions >= 1 && params.maxInstructions <= kMaxLinearInstructions);
}

LinearProgram LinearMethod::RandomIndividual(base::Rng& rng) const {
  return RandomLinearProgram(rng, params_.maxInstructions);
}

void LinearMethod::Restart(int size) { states_.assign(static_cast<std::size_t>(size), LinearState{}); }

CompiledIndividual LinearMethod::Compile(int index) {
  return {{}, CompileLinearProgram(Individual(index), params_.memory)};
}

ProgramOutputs LinearMethod::Run(int index, const ProgramInputs& in) {
  const CompiledIndividual& c = CompiledOf(index);
  if (!params_.memory) return c.program.Run(in, c.functions, &vmStack_);
  LinearState& state = states_[static_cast<std::size_t>(index)];
  c.program.Run(in, state.reg, state.reg, c.functions, &vmStack_);
  return {state.reg[0], state.reg[1]};
}

ProgramOutputs LinearMethod::RunReference(int index, const ProgramInputs& in) {
  const LinearProgram& program = Individual(index);
  if (params_.memory) return RunLinear(program, in, &states_[static_cast<std::size_t>(index)]);
  LinearState fresh;
  return RunLinear(program, in, &fresh);
}

void LinearMethod::ResetState(int index) {
  KGP_ASSERT(index >= 0 && index < PopulationSize());
  states_[static_cast<std::size_t>(index)] = LinearState{};
}

void LinearMethod::Vary(base::Rng& rng, LinearProgram* a, LinearProgram* b) const {
  if (base::Bernoulli(rng, params_.crossoverProbability)) CrossoverLinear(rng, a, b, params_.maxInstructions);
  MutateLinear(rng, a, params_.mutationProbability);
  MutateLinear(rng, b, params_.mutationProbability);
}

Complexity LinearMethod::Measure(int index) const {
  double size = static_cast<double>(Individual(index).size());
  return {size, size, size};
}

std::string LinearMethod::ProgramText(int index) const { return FormatLinearProgram(Individual(index)); }

bool LinearMethod::Parse(const std::string& text, LinearProgram* out, base::Diagnostics* errors) const {
  return ParseLinearProgram(text, params_.maxInstructions, out, errors);
}

void LinearMethod::WriteSavedKeys(base::Json* saved) const {
  if (!params_.memory) return;
  base::Json registers = base::Json::array();
  for (const LinearState& s : states_) registers.push_back(std::vector<std::int32_t>(s.reg, s.reg + kLinearDestCount));
  (*saved)["registers"] = std::move(registers);
}

SavedKeys LinearMethod::ReadSavedKeys() {
  return {{"registers"}, nullptr, [this](base::ObjectReader* r, std::size_t count) { ReadRegisters(r, count); }};
}

void LinearMethod::ReadRegisters(base::ObjectReader* reader, std::size_t count) {
  states_.assign(count, LinearState{});
  const base::Json* registers = reader->Get("registers");
  if (!registers && params_.memory) return reader->Error("", "missing 'registers': a population with memory saves them");
  if (!registers) return;
  if (!params_.memory) return reader->Error("registers", "registers are saved only with the memory option");
  if (!registers->is_array() || registers->size() != count)
    return reader->Error("registers", "expected one register array per individual (" + std::to_string(count) + ")");
  for (std::size_t i = 0; i < count; ++i) {
    const base::Json& row = (*registers)[i];
    bool ok = row.is_array() && row.size() == kLinearDestCount;
    for (std::size_t d = 0; ok && d < kLinearDestCount; ++d) ok = Int32Of(row[d], &states_[i].reg[d]);
    if (!ok)
      return reader->Error("registers",
                           "element " + std::to_string(i) + ": expected [m1, m2, a, b, c, d, e, f] as 32-bit integers");
  }
}

const LinearState& LinearMethod::State(int index) const {
  KGP_ASSERT(index >= 0 && index < PopulationSize());
  return states_[static_cast<std::size_t>(index)];
}

}  // namespace kgp::gp
