// Linear-genome GP ("linear", paper §3.5.2): programs of 1..max instructions, two-point
// crossover on whole instructions, bit-wise mutation, reproduction; optional register memory.
#ifndef KGP_GP_LINEAR_METHOD_H
#define KGP_GP_LINEAR_METHOD_H

#include <memory>
#include <string>
#include <vector>

#include "core/gp/linear.h"
#include "core/gp/method.h"

namespace kgp::gp {

/// Parameters of the linear method; the JSON keys are in brackets (docs/gp-methods.md).
struct LinearParams {
  int maxInstructions = 32;          ///< [max_instructions] 1..4096
  double crossoverProbability = 0.9; ///< [crossover_probability] per breeding
  double mutationProbability = 0.05; ///< [mutation_probability] per instruction of each child
  bool memory = false;               ///< [memory] keep a..f, m1, m2 between steps
};

/// Reads `json` (an object, or null for all defaults) over the values already in *out. On any
/// error (located by JSON path under `path`; unknown keys are errors) returns false and leaves
/// *out unchanged.
bool ReadLinearParams(const base::Json& json, const std::string& path, LinearParams* out, base::Diagnostics* errors);
/// Every parameter, as ReadLinearParams reads them.
base::Json LinearParamsJson(const LinearParams& params);

class LinearMethod final : public Method {
 public:
  explicit LinearMethod(const LinearParams& params = {});

  std::string Name() const override { return "linear"; }
  base::Json Params() const override { return LinearParamsJson(params_); }
  void Initialize(base::Rng& rng, int size) override;
  int PopulationSize() const override { return static_cast<int>(population_.size()); }
  /// Memoryless: registers start at 0. With memory: they continue from the last Run of
  /// `index` (0 after Initialize, ResetState, breeding into the slot or SetProgramText).
  ProgramOutputs Run(int index, const ProgramInputs& in) override;
  void ResetState(int index) override;
  void Breed(base::Rng& rng, int winnerA, int winnerB, int loserA, int loserB, const BreedingContext& context) override;
  Complexity Measure(int index) const override;
  std::string ProgramText(int index) const override;
  bool SetProgramText(int index, const std::string& text, base::Diagnostics* errors) override;
  /// With memory on, the registers are saved too ("registers": one [m1, m2, a..f] per individual).
  base::Json Save() const override;
  bool Load(const base::Json& json, base::Diagnostics* errors) override;

  /// The typed parameters.
  const LinearParams& Config() const { return params_; }
  /// Individual `index`'s genome.
  const LinearProgram& Individual(int index) const;
  /// Individual `index`'s registers (all 0 when memory is off).
  const LinearState& State(int index) const;

 private:
  bool ReadRegisters(base::ObjectReader* reader, std::size_t count, std::vector<LinearState>* out);

  LinearParams params_;
  std::vector<LinearProgram> population_;
  std::vector<LinearState> states_;
};

/// A LinearMethod from JSON parameters (see ReadLinearParams); nullptr on error.
std::unique_ptr<Method> CreateLinearMethod(const base::Json& params, const std::string& path,
                                           base::Diagnostics* errors);

}  // namespace kgp::gp

#endif
