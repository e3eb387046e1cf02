// The fitness language: a task's fitness function as a small script, compiled once and
// evaluated every control step. The language is described in docs/fitness-language.md.
//
//   fitness::Program program;
//   base::Diagnostics diags;
//   if (!fitness::Compile(source, task.params, &program, &diags)) ...  // show diags; nothing changed
//   fitness::FitnessInputs in;  in.m1 = 5; in.s[2] = 300; ...
//   double f = fitness::EvaluateFitness(program, in, &report);         // NaN/inf -> kWorstFitness
//
// Nothing here throws. Compiling allocates; evaluating never does, and no input, however
// malformed, can crash or hang either (see the limits below).
#ifndef KGP_FITNESS_FITNESS_H
#define KGP_FITNESS_FITNESS_H

#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/diagnostic.h"

namespace kgp::fitness {

/// Limits on a script; exceeding one is a diagnostic, never a crash.
inline constexpr std::size_t kMaxSourceBytes = 16 * 1024;  ///< bytes of script text
inline constexpr int kMaxDepth = 64;    ///< nesting of sub-expressions (parentheses, operands, calls)
inline constexpr int kMaxNodes = 4096;  ///< nodes of the syntax tree
inline constexpr int kMaxLets = 256;    ///< let bindings
inline constexpr int kMaxErrors = 20;   ///< errors reported before compilation stops looking

/// The worst possible fitness (higher is better everywhere); stands in for NaN and infinities.
inline constexpr double kWorstFitness = -std::numeric_limits<double>::max();

/// One control step's observables, as the script sees them. Every field is a double, and the
/// field order is the input slot order (InputNames()): a new input goes at the end, with its
/// name added in builtins.cpp (static_asserts there check the layout).
struct FitnessInputs {
  double m1 = 0, m2 = 0;  ///< left and right motor commands of the step (units of 8 mm/s)
  double s[8] = {};       ///< IR proximity s0..s7 read after the step, 0..1023, higher = nearer
  double l[8] = {};       ///< ambient light l0..l7 read after the step, ~50..500, lower = brighter
  double collided = 0;    ///< 1 if the robot's body touched anything during the step, else 0
  double speed = 0;       ///< forward speed over the step, mm/s (mean of the two wheels)
  double x = 0, y = 0;    ///< position after the step, mm, world frame (origin bottom-left, y up)
  double heading = 0;     ///< heading after the step, degrees counter-clockwise from +x, (-180, 180]
};

/// The input names in slot order: m1 m2 s0..s7 l0..l7 collided speed x y heading.
const std::vector<std::string>& InputNames();
/// Sets the input called `name` (e.g. "s3", "collided"); false if no input has that name.
bool SetInput(FitnessInputs* in, std::string_view name, double value);

/// A `param` declared by the script.
struct ParamInfo {
  std::string name;
  double defaultValue = 0;   ///< the value written in the script
  double value = 0;          ///< the value evaluation uses (default, override or SetParam)
  int line = 0, column = 0;  ///< where the script declares it
};

namespace detail {
struct Chunk;
}

/// A compiled script. Copies are cheap (the bytecode is shared and immutable; each copy has
/// its own parameter values) and may be evaluated concurrently.
class Program {
 public:
  /// The empty program: no params, evaluates to 0.
  Program();

  /// The script's value for one step; NaN or infinite results are returned as they are
  /// (EvaluateFitness replaces them). No allocation, no name look-ups.
  double Evaluate(const FitnessInputs& in) const;
  /// Why Evaluate(in) is not finite: a warning located at the operation that produced the
  /// first non-finite value that reached the result (e.g. "fitness is +inf: division by zero
  /// (3 / 0)"). Line 0 and an empty message if Evaluate(in) is finite. Slow; may allocate.
  base::Diagnostic ExplainNonFinite(const FitnessInputs& in) const;

  /// The declared params in declaration order, with their current values.
  const std::vector<ParamInfo>& Params() const { return params_; }
  /// Changes a param's value without recompiling; false (and no change) if there is no such
  /// param or `value` is not finite.
  bool SetParam(std::string_view name, double value);

  /// The bytecode as text, one instruction per line with its source line:column.
  std::string Disassemble() const;
  /// Number of bytecode instructions (a size measure for tests and benchmarks).
  std::size_t InstructionCount() const;

 private:
  friend struct ProgramBuilder;
  std::shared_ptr<const detail::Chunk> chunk_;
  std::vector<ParamInfo> params_;
  std::vector<double> values_;  // params_[i].value, contiguous for the VM
};

/// Compiles `source`. `overrides` replace param defaults (an unknown name or a non-finite
/// value is an error naming the closest declared param). On success fills `*out`, appends
/// any warnings to `diags` and returns true; on failure appends the errors (at most
/// kMaxErrors, sorted by position), leaves `*out` untouched and returns false.
bool Compile(std::string_view source, const std::map<std::string, double>& overrides, Program* out,
             base::Diagnostics* diags);
/// Compile without overrides.
bool Compile(std::string_view source, Program* out, base::Diagnostics* diags);

/// Non-finite results met by EvaluateFitness during a run.
struct NonFiniteReport {
  std::int64_t count = 0;     ///< evaluations whose result was NaN or infinite
  base::Diagnostic first;     ///< where and why, for the first of them (ExplainNonFinite)
  FitnessInputs firstInputs;  ///< the inputs of the first of them
};

/// program.Evaluate(in) when finite. Otherwise kWorstFitness, and `report` (may be null)
/// counts it; the first occurrence is explained there, so a run reports it once.
double EvaluateFitness(const Program& program, const FitnessInputs& in, NonFiniteReport* report);

}  // namespace kgp::fitness

#endif
