#include "core/gp/linear_method.h"

#include "core/base/assert.h"
#include "core/gp/linear_text.h"
#include "core/gp/detail/method_json.h"
#include "core/gp/detail/population_io.h"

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

void ReadLinearParamKeys(base::ObjectReader* r, LinearParams* p) {
  r->Int("max_instructions", &p->maxInstructions, 1, kMaxLinearInstructions);
  r->Number("crossover_probability", &p->crossoverProbability, 0, 1);
  r->Number("mutation_probability", &p->mutationProbability, 0, 1);
  r->Bool("memory", &p->memory);
}

}  // namespace

bool ReadLinearParams(const base::Json& json, const std::string& path, LinearParams* out, base::Diagnostics* errors) {
  return ReadParamsOver(json, path, ReadLinearParamKeys, out, errors);
}

base::Json LinearParamsJson(const LinearParams& p) {
  base::Json j = base::Json::object();
  j["max_instructions"] = p.maxInstructions;
  j["crossover_probability"] = p.crossoverProbability;
  j["mutation_probability"] = p.mutationProbability;
  j["memory"] = p.memory;
  return j;
}

LinearMethod::LinearMethod(const LinearParams& params) : params_(params) {
  KGP_ASSERT(params.maxInstructions >= 1 && params.maxInstructions <= kMaxLinearInstructions);
}

void LinearMethod::Initialize(base::Rng& rng, int size) {
  KGP_ASSERT(size >= 0);
  population_.clear();
  population_.reserve(static_cast<std::size_t>(size));
  for (int i = 0; i < size; ++i) population_.push_back(RandomLinearProgram(rng, params_.maxInstructions));
  states_.assign(population_.size(), LinearState{});
}

ProgramOutputs LinearMethod::Run(int index, const ProgramInputs& in) {
  const LinearProgram& program = Individual(index);
  if (params_.memory) return RunLinear(program, in, &states_[static_cast<std::size_t>(index)]);
  LinearState fresh;
  return RunLinear(program, in, &fresh);
}

void LinearMethod::ResetState(int index) {
  KGP_ASSERT(index >= 0 && index < PopulationSize());
  states_[static_cast<std::size_t>(index)] = LinearState{};
}

void LinearMethod::Breed(base::Rng& rng, int winnerA, int winnerB, int loserA, int loserB, const BreedingContext&) {
  LinearProgram a = Individual(winnerA);
  LinearProgram b = Individual(winnerB);
  if (base::Bernoulli(rng, params_.crossoverProbability)) CrossoverLinear(rng, &a, &b, params_.maxInstructions);
  MutateLinear(rng, &a, params_.mutationProbability);
  MutateLinear(rng, &b, params_.mutationProbability);
  population_[static_cast<std::size_t>(loserA)] = std::move(a);
  population_[static_cast<std::size_t>(loserB)] = std::move(b);
  ResetState(loserA);
  ResetState(loserB);
}

Complexity LinearMethod::Measure(int index) const {
  double size = static_cast<double>(Individual(index).size());
  return {size, size, size};
}

std::string LinearMethod::ProgramText(int index) const { return FormatLinearProgram(Individual(index)); }

bool LinearMethod::SetProgramText(int index, const std::string& text, base::Diagnostics* errors) {
  KGP_ASSERT(index >= 0 && index < PopulationSize());
  if (!ParseLinearProgram(text, params_.maxInstructions, &population_[static_cast<std::size_t>(index)], errors))
    return false;
  ResetState(index);
  return true;
}

base::Json LinearMethod::Save() const {
  std::vector<std::string> texts;
  for (const LinearProgram& p : population_) texts.push_back(FormatLinearProgram(p));
  base::Json j = PopulationJson(Name(), texts);
  if (!params_.memory) return j;
  base::Json registers = base::Json::array();
  for (const LinearState& s : states_) registers.push_back(std::vector<std::int32_t>(s.reg, s.reg + kLinearDestCount));
  j["registers"] = std::move(registers);
  return j;
}

bool LinearMethod::ReadRegisters(base::ObjectReader* reader, std::size_t count, std::vector<LinearState>* out) {
  out->assign(count, LinearState{});
  const base::Json* registers = reader->Get("registers");
  if (!registers) return true;
  if (!params_.memory) {
    reader->Error("registers", "registers are saved only with the memory option");
    return false;
  }
  if (!registers->is_array() || registers->size() != count) {
    reader->Error("registers", "expected one register array per individual (" + std::to_string(count) + ")");
    return false;
  }
  for (std::size_t i = 0; i < count; ++i) {
    const base::Json& row = (*registers)[i];
    bool ok = row.is_array() && row.size() == kLinearDestCount;
    for (std::size_t d = 0; ok && d < kLinearDestCount; ++d) ok = Int32Of(row[d], &(*out)[i].reg[d]);
    if (!ok) {
      reader->Error("registers",
                    "element " + std::to_string(i) + ": expected [m1, m2, a, b, c, d, e, f] as 32-bit integers");
      return false;
    }
  }
  return true;
}

bool LinearMethod::Load(const base::Json& json, base::Diagnostics* errors) {
  auto parse = [&](const std::string& text, LinearProgram* out, base::Diagnostics* textErrors) {
    return ParseLinearProgram(text, params_.maxInstructions, out, textErrors);
  };
  std::vector<LinearState> states;
  SavedKey registers{"registers", [&](base::ObjectReader* r, std::size_t count) { ReadRegisters(r, count, &states); }};
  if (!LoadPopulation(json, Name(), parse, &population_, errors, registers)) return false;
  states_ = std::move(states);
  return true;
}

const LinearProgram& LinearMethod::Individual(int index) const {
  KGP_ASSERT(index >= 0 && index < PopulationSize());
  return population_[static_cast<std::size_t>(index)];
}

const LinearState& LinearMethod::State(int index) const {
  KGP_ASSERT(index >= 0 && index < PopulationSize());
  return states_[static_cast<std::size_t>(index)];
}

std::unique_ptr<Method> CreateLinearMethod(const base::Json& params, const std::string& path,
                                           base::Diagnostics* errors) {
  LinearParams p;
  if (!ReadLinearParams(params, path, &p, errors)) return nullptr;
  return std::make_unique<LinearMethod>(p);
}

}  // namespace kgp::gp
