// Linear-genome GP ("linear", paper §3.5.2): programs of 1..max instructions, two-point
// crossover on whole instructions, bit-wise mutation, reproduction; optional register memory.
#ifndef KGP_GP_LINEAR_METHOD_H
#define KGP_GP_LINEAR_METHOD_H

#include <string>
#include <vector>

#include "core/gp/linear.h"
#include "core/gp/param_table.h"
#include "core/gp/population_method.h"

namespace kgp::gp {

/// Parameters of the linear method: one row of kLinearParamTable per member
/// (docs/gp-methods.md).
struct LinearParams {
  int maxInstructions = 32;
  double crossoverProbability = 0.9;
  double mutationProbability = 0.05;
  bool memory = false;
};

/// The linear keys, in the order they are read.
inline constexpr ParamField<LinearParams> kLinearParamTable[] = {
    Field<&LinearParams::maxInstructions>("max_instructions", 1, kMaxLinearInstructions, "program length limit"),
    Field<&LinearParams::crossoverProbability>("crossover_probability", 0, 1, "chance of crossover per breeding"),
    Field<&LinearParams::mutationProbability>("mutation_probability", 0, 1,
                                              "chance of a bit-wise mutation per instruction of each child"),
    Field<&LinearParams::memory>("memory", "keep a..f, m1, m2 between steps"),
};

/// ReadParams and ParamsJson for LinearParams (gp/population_method.h).
bool ReadParams(const base::Json& json, const std::string& path, LinearParams* out, base::Diagnostics* errors);
base::Json ParamsJson(const LinearParams& params);

class LinearMethod final : public PopulationMethod<LinearMethod, LinearProgram, LinearParams> {
 public:
  explicit LinearMethod(const LinearParams& params = {});

  /// Memoryless: registers start at 0. With memory: they continue from the last Run of
  /// `index` (0 after Initialize, ResetState, breeding into the slot or SetProgramText).
  ProgramOutputs Run(int index, const ProgramInputs& in) override;
  ProgramOutputs RunReference(int index, const ProgramInputs& in) override;
  void ResetState(int index) override;
  Complexity Measure(int index) const override;
  std::string ProgramText(int index) const override;

  /// Individual `index`'s registers (all 0 when memory is off).
  const LinearState& State(int index) const;

 private:
  LinearProgram RandomIndividual(base::Rng& rng) const override;
  /// With memory, the registers are the compiled program's parameters and results.
  CompiledIndividual Compile(int index) override;
  void Restart(int size) override;
  void Vary(base::Rng& rng, LinearProgram* a, LinearProgram* b) const override;
  bool Parse(const std::string& text, LinearProgram* out, base::Diagnostics* errors) const override;
  /// With memory on, the registers are saved too ("registers": one [m1, m2, a..f] per individual).
  void WriteSavedKeys(base::Json* saved) const override;
  SavedKeys ReadSavedKeys() override;
  void ReadRegisters(base::ObjectReader* reader, std::size_t count);

  std::vector<LinearState> states_;
};

}  // namespace kgp::gp

#endif
