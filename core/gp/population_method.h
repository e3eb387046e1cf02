// gp::PopulationMethod: the part of gp::Method that the five methods share.
//
// A method class `Self` derives from PopulationMethod<Self, Genome, Params>, which holds the
// typed parameters and the population of genomes and implements Name, Params, Initialize,
// PopulationSize, Breed and SetProgramText, and Save and Load in the common population format
// (gp/detail/population_io.h). The method states what differs: how a genome is made
// (RandomIndividual), compiled (Compile) and run, varied (Vary), measured, printed
// (ProgramText) and parsed (Parse), and what it keeps and saves beside the population (Restart,
// WriteSavedKeys, ReadSavedKeys).
//
// Compiled code is kept per individual and rebuilt, before the individual next runs, whenever
// it may have changed: Initialize, Breed, SetProgramText and Load say so here; a method that
// changes individuals or what they call in other ways (ARL's epochs) calls MarkChanged or
// MarkAllChanged itself.
//
//   class TreeMethod final : public PopulationMethod<TreeMethod, TreeProgram, TreeParams> { ... };
//   MethodFactory create = CreateMethodOf<TreeMethod>;  // ReadParams(json, path, &TreeParams, ...)
//
// Each method's header declares, for its parameter struct P, the pair that reads and writes it
// through the method's parameter table (gp/param_table.h):
//
//   bool ReadParams(const base::Json& json, const std::string& path, P* out, base::Diagnostics* errors);
//   base::Json ParamsJson(const P& params);
//
// ReadParams reads `json` (an object, or null for all defaults) over the values already in
// *out and checks the rules between fields; on any error (located by JSON path under `path`;
// unknown keys are errors) it returns false and leaves *out unchanged. ParamsJson writes every
// parameter as ReadParams reads them.
#ifndef KGP_GP_POPULATION_METHOD_H
#define KGP_GP_POPULATION_METHOD_H

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/assert.h"
#include "core/base/diagnostic.h"
#include "core/base/json.h"
#include "core/gp/compiled.h"
#include "core/gp/detail/population_io.h"
#include "core/gp/method.h"

namespace kgp::gp {

template <typename Self, typename Genome, typename Parameters>
class PopulationMethod : public Method {
 public:
  using ParamsType = Parameters;

  std::string Name() const final { return std::string(name_); }
  /// ParamsJson of the typed parameters.
  base::Json Params() const final { return ParamsJson(params_); }
  /// Restart(size), then `size` individuals made by RandomIndividual, in order.
  void Initialize(base::Rng& rng, int size) final;
  int PopulationSize() const final { return static_cast<int>(population_.size()); }
  /// Copies the winners, varies the copies (Vary) and puts them in the losers' slots, whose
  /// state is forgotten (ResetState).
  void Breed(base::Rng& rng, int winnerA, int winnerB, int loserA, int loserB, const BreedingContext& context) override;
  /// Parses `text` into individual `index` (unchanged on error), then ResetState(index).
  bool SetProgramText(int index, const std::string& text, base::Diagnostics* errors) override;
  /// {"method": Name(), "population": [SavedText(0), ...]} and WriteSavedKeys' keys.
  base::Json Save() const final;
  /// Reads a saved population into a new method of the same parameters (every text with Parse,
  /// the method's own keys as ReadSavedKeys says) and takes its place only if nothing was
  /// wrong. Unknown keys are errors.
  bool Load(const base::Json& json, base::Diagnostics* errors) final;

  /// The typed parameters.
  const Parameters& Config() const { return params_; }
  /// Individual `index`'s genome.
  const Genome& Individual(int index) const;

 protected:
  /// `name` is Name(): "tree", "linear", ... (a string literal).
  PopulationMethod(std::string_view name, const Parameters& params) : params_(params), name_(name) {}

  /// A new random individual (Initialize).
  virtual Genome RandomIndividual(base::Rng& rng) const = 0;
  /// Individual `index`'s genome compiled (gp/compiled.h), against what it calls.
  virtual CompiledIndividual Compile(int index) = 0;
  /// Individual `index`'s compiled code, compiled now if it changed since it last ran. The VM
  /// stack (vmStack_) then has room for it.
  const CompiledIndividual& CompiledOf(int index);
  /// Runs individual `index`'s compiled program of two results and no parameters.
  ProgramOutputs RunCompiled(int index, const ProgramInputs& in, const CompiledFunctions* shared = nullptr);
  /// Individual `index`, or every individual (sized to the population), changed: compiled again
  /// before it next runs.
  void MarkChanged(int index);
  void MarkAllChanged();
  /// Forgets what the method keeps beside the population, before Initialize makes `size`
  /// individuals (linear GP's registers, MA's rates, ARL's function set).
  virtual void Restart(int size) { (void)size; }
  /// Varies two copies of tournament winners (Breed): crossover with the method's probability,
  /// mutation where the method has it.
  virtual void Vary(base::Rng& rng, Genome* a, Genome* b) const = 0;
  /// Parses one individual's text as Save writes it (SetProgramText, Load); false with one
  /// located error.
  virtual bool Parse(const std::string& text, Genome* out, base::Diagnostics* errors) const = 0;
  /// The text Save writes for individual `index`: ProgramText unless the method overrides it.
  virtual std::string SavedText(int index) const { return ProgramText(index); }
  /// Adds the method's own keys to Save's object.
  virtual void WriteSavedKeys(base::Json* saved) const { (void)saved; }
  /// How Load reads the method's own keys into this (new) method; none by default.
  virtual SavedKeys ReadSavedKeys() { return {}; }

  /// The parameters (never changed after construction) and the individuals.
  Parameters params_;
  std::vector<Genome> population_;
  /// Scratch frames of the compiled programs.
  VmStack vmStack_;

 private:
  std::string_view name_;
  std::vector<CompiledIndividual> compiled_;
  std::vector<bool> stale_;  // compiled_[i] is out of date
};

/// Method factory (gp/registry.h) for `MethodType`: its parameters read from `json` with
/// ReadParams; nullptr on error.
template <typename MethodType>
std::unique_ptr<Method> CreateMethodOf(const base::Json& json, const std::string& path, base::Diagnostics* errors);

/// Every parameter of `Params` at its default, as Method::Params() writes them.
template <typename Params>
base::Json DefaultParamsJson() {
  return ParamsJson(Params{});
}

// [SECTION] Implementation ------------------------------------------------------------------------

template <typename Self, typename Genome, typename Parameters>
void PopulationMethod<Self, Genome, Parameters>::Initialize(base::Rng& rng, int size) {
  KGP_ASSERT(size >= 0);
  Restart(size);
  population_.clear();
  population_.reserve(static_cast<std::size_t>(size));
  for (int i = 0; i < size; ++i) population_.push_back(RandomIndividual(rng));
  MarkAllChanged();
}

template <typename Self, typename Genome, typename Parameters>
void PopulationMethod<Self, Genome, Parameters>::Breed(base::Rng& rng, int winnerA, int winnerB, int loserA,
                                                       int loserB, const BreedingContext&) {
  Genome a = Individual(winnerA);
  Genome b = Individual(winnerB);
  Vary(rng, &a, &b);
  population_[static_cast<std::size_t>(loserA)] = std::move(a);
  population_[static_cast<std::size_t>(loserB)] = std::move(b);
  MarkChanged(loserA);
  MarkChanged(loserB);
  ResetState(loserA);
  ResetState(loserB);
}

template <typename Self, typename Genome, typename Parameters>
bool PopulationMethod<Self, Genome, Parameters>::SetProgramText(int index, const std::string& text,
                                                                base::Diagnostics* errors) {
  KGP_ASSERT(index >= 0 && index < PopulationSize());
  if (!Parse(text, &population_[static_cast<std::size_t>(index)], errors)) return false;
  MarkChanged(index);
  ResetState(index);
  return true;
}

template <typename Self, typename Genome, typename Parameters>
base::Json PopulationMethod<Self, Genome, Parameters>::Save() const {
  std::vector<std::string> texts;
  for (int i = 0; i < PopulationSize(); ++i) texts.push_back(SavedText(i));
  base::Json saved = PopulationJson(name_, texts);
  WriteSavedKeys(&saved);
  return saved;
}

template <typename Self, typename Genome, typename Parameters>
bool PopulationMethod<Self, Genome, Parameters>::Load(const base::Json& json, base::Diagnostics* errors) {
  Self loaded(params_);
  PopulationMethod& fresh = loaded;
  auto parse = [&fresh](const std::string& text, Genome* out, base::Diagnostics* textErrors) {
    return fresh.Parse(text, out, textErrors);
  };
  if (!LoadPopulation(json, name_, parse, &fresh.population_, errors, fresh.ReadSavedKeys())) return false;
  static_cast<Self&>(*this) = std::move(loaded);
  MarkAllChanged();
  return true;
}

template <typename Self, typename Genome, typename Parameters>
const CompiledIndividual& PopulationMethod<Self, Genome, Parameters>::CompiledOf(int index) {
  KGP_ASSERT(index >= 0 && static_cast<std::size_t>(index) < stale_.size());
  const auto i = static_cast<std::size_t>(index);
  if (stale_[i]) {
    compiled_[i] = Compile(index);
    vmStack_.Reserve(compiled_[i].program.StackSize());
    stale_[i] = false;
  }
  return compiled_[i];
}

template <typename Self, typename Genome, typename Parameters>
ProgramOutputs PopulationMethod<Self, Genome, Parameters>::RunCompiled(int index, const ProgramInputs& in,
                                                                       const CompiledFunctions* shared) {
  const CompiledIndividual& c = CompiledOf(index);
  return c.program.Run(in, shared ? *shared : c.functions, &vmStack_);
}

template <typename Self, typename Genome, typename Parameters>
void PopulationMethod<Self, Genome, Parameters>::MarkChanged(int index) {
  KGP_ASSERT(index >= 0 && static_cast<std::size_t>(index) < stale_.size());
  stale_[static_cast<std::size_t>(index)] = true;
}

template <typename Self, typename Genome, typename Parameters>
void PopulationMethod<Self, Genome, Parameters>::MarkAllChanged() {
  compiled_.resize(population_.size());
  stale_.assign(population_.size(), true);
}

template <typename Self, typename Genome, typename Parameters>
const Genome& PopulationMethod<Self, Genome, Parameters>::Individual(int index) const {
  KGP_ASSERT(index >= 0 && index < PopulationSize());
  return population_[static_cast<std::size_t>(index)];
}

template <typename MethodType>
std::unique_ptr<Method> CreateMethodOf(const base::Json& json, const std::string& path, base::Diagnostics* errors) {
  typename MethodType::ParamsType params;
  if (!ReadParams(json, path, &params, errors)) return nullptr;
  return std::make_unique<MethodType>(params);
}

}  // namespace kgp::gp

#endif
