// Module Acquisition ("ma", paper §3.5.4, after Angeline and Pollack; docs/methods/ma.md).
//
// An individual is a tree-method individual (result trees m1, m2 over the standard function
// and terminal sets) plus its own list of frozen modules. Two mutation operators, applied to
// each child after reproduction and crossover, create and remove modules:
//
// - compression picks a subtree and a depth d; the part of the subtree down to depth d becomes
//   the body of a new module, every branch reaching below depth d becomes an argument (ARG0,
//   ARG1, ... left to right), and the subtree is replaced by a call of the module over those
//   branches;
// - expansion replaces a call by its module's body with the arguments substituted.
//
// No operator edits a module body. A body may call older modules (nesting), never itself or a
// newer one, so calls are never recursive. Crossover carries along copies of the modules that
// the moved subtree calls.
//
// Every individual is kept in canonical form (CanonicalizeModules): its modules are exactly
// those its result trees reach, numbered in the order a walk of the trees first meets them,
// with identical modules merged. Canonical form depends only on what the program computes
// through which bodies, never on the history of the modules, so the program text (modules
// named MOD0, MOD1, ...) identifies an individual exactly.
#ifndef KGP_GP_MA_METHOD_H
#define KGP_GP_MA_METHOD_H

#include <string>
#include <string_view>
#include <vector>

#include "core/base/json.h"
#include "core/base/rng.h"
#include "core/gp/param_table.h"
#include "core/gp/population_method.h"
#include "core/gp/tree.h"
#include "core/gp/tree_method.h"

namespace kgp::gp {

// [SECTION] Parameters ----------------------------------------------------------------------------

/// Most modules an individual may own (the ceiling of max_modules).
inline constexpr int kMaxModulesLimit = 256;
/// Most parameters a module may take (the ceiling of max_module_arity: a call node's arity is
/// one byte).
inline constexpr int kMaxModuleArityLimit = kMaxNodeArity;

/// Parameters of Module Acquisition: the tree method's keys (kTreeParamTable) and one row of
/// kMaParamTable per other member (docs/methods/ma.md).
struct MaParams {
  TreeParams tree;
  double compressionProbability = 0.1;
  double expansionProbability = 0.01;
  int compressionMinDepth = 2;
  int compressionMaxDepth = 5;
  int maxModules = 16;
  int maxModuleArity = 8;
  bool adaptiveRates = false;
  double adaptiveEntropyThreshold = 1.5;

  /// The limits every module body satisfies: depth ≤ compression_max_depth, max_size nodes.
  TreeLimits BodyLimits() const { return {compressionMaxDepth, tree.maxSize}; }
};

/// The MA keys after the tree keys, in the order they are read. compression_min_depth must not
/// exceed compression_max_depth.
inline constexpr ParamField<MaParams> kMaParamTable[] = {
    Field<&MaParams::compressionProbability>("compression_probability", 0, 1, "chance of a compression per child"),
    Field<&MaParams::expansionProbability>("expansion_probability", 0, 1, "chance of an expansion per child"),
    Field<&MaParams::compressionMinDepth>("compression_min_depth", 1, kMaxTreeDepth, "smallest compression depth"),
    Field<&MaParams::compressionMaxDepth>("compression_max_depth", 1, kMaxTreeDepth,
                                          "largest compression depth; also the depth limit of a body"),
    Field<&MaParams::maxModules>("max_modules", 0, kMaxModulesLimit, "modules per individual"),
    Field<&MaParams::maxModuleArity>("max_module_arity", 0, kMaxModuleArityLimit, "parameters per module"),
    Field<&MaParams::adaptiveRates>("adaptive_rates", "need-based compression and expansion rates (NeedBasedRates)"),
    Field<&MaParams::adaptiveEntropyThreshold>("adaptive_entropy_threshold", 0.1, 3,
                                               "entropy at and above which NeedBasedRates counts the population "
                                               "as diverse"),
};

/// ReadParams and ParamsJson for MaParams (gp/population_method.h).
bool ReadParams(const base::Json& json, const std::string& path, MaParams* out, base::Diagnostics* errors);
base::Json ParamsJson(const MaParams& params);

// [SECTION] Individuals ---------------------------------------------------------------------------

/// One individual: the result trees and the modules they call. A call node's value indexes
/// `modules`; module i's body reads ARG0..ARG<arities[i]−1> and calls only modules below i.
struct MaProgram {
  TreeProgram trees;          ///< [0] → m1, [1] → m2
  FunctionTable modules;      ///< frozen bodies, the evaluator's function table
  std::vector<int> arities;   ///< one per module

  int ModuleCount() const { return static_cast<int>(modules.size()); }

  friend bool operator==(const MaProgram& a, const MaProgram& b) {
    return a.trees == b.trees && a.modules == b.modules && a.arities == b.arities;
  }
  friend bool operator!=(const MaProgram& a, const MaProgram& b) { return !(a == b); }
};

/// Puts *program in canonical form without changing what it computes: modules are renumbered
/// in the order a postfix walk of m1, then m2, first calls them (a module's own callees being
/// numbered, the same way, just before it), modules no tree reaches are dropped, and modules
/// with the same arity and the same body (after renumbering) become one.
void CanonicalizeModules(MaProgram* program);

/// "" if `program` is valid under `params`, else the first problem: every tree valid (result
/// trees within the tree limits, bodies within BodyLimits), every call naming an existing
/// module with its arity, every body calling only earlier modules, module count and arities
/// within max_modules and max_module_arity, and the program canonical.
std::string ValidateMaProgram(const MaProgram& program, const MaParams& params);

/// Size (result-tree nodes, a call counting as one), SC and EC (gp/tree_calls.h).
Complexity MeasureMaProgram(const MaProgram& program);

// [SECTION] Operators -----------------------------------------------------------------------------
// Each random operator that can break a limit draws its choices again, up to kOperatorAttempts
// times; when no draw fits, the individual is left unchanged (as tree crossover does).

/// Compresses the subtree rooted at function node `index` (arity > 0) of result tree `tree`
/// at depth `depth` ≥ 1, the root being at depth 0: the nodes at depths below `depth`, and
/// the terminals at `depth`, form the new body; each function node at `depth` roots a branch
/// that becomes an argument (ARG0, ARG1, ... left to right). A subtree no deeper than `depth`
/// becomes a module of no arguments. The result is canonical. False (program unchanged) if the
/// module would take more than max_module_arity arguments or the individual would own more
/// than max_modules modules.
bool CompressAt(MaProgram* program, int tree, int index, int depth, const MaParams& params);
/// Compression at a function node drawn uniformly from both result trees, at a depth drawn
/// uniformly from compression_min_depth..compression_max_depth. False if nothing changed.
bool Compress(base::Rng& rng, MaProgram* program, const MaParams& params);

/// Expands the call at `index` of result tree `tree` (gp/tree_calls.h ExpandCall) and drops
/// the modules no longer reached. False (program unchanged) if the tree would break `limits`.
bool ExpandAt(MaProgram* program, int tree, int index, const TreeLimits& limits);
/// Expansion of a call drawn uniformly from both result trees. False if nothing changed (also
/// when the program makes no call).
bool Expand(base::Rng& rng, MaProgram* program, const TreeLimits& limits);

/// Subtree crossover as the tree method's (gp/tree_ops.h CrossoverPrograms: one result tree
/// index, points by crossover_points, the same draws), where each child also receives copies
/// of the modules its new subtree calls, directly or through other modules. A draw fits when
/// both children keep the tree limits and at most max_modules modules. True if crossed.
bool CrossoverMa(base::Rng& rng, MaProgram* a, MaProgram* b, const MaParams& params);

/// The compression and expansion probabilities in force for a generation.
struct MaRates {
  double compression = 0;
  double expansion = 0;
};
/// The paper's fixed rates: compression_probability and expansion_probability.
MaRates BaseRates(const MaParams& params);
/// Need-based rates (docs/methods/ma.md) from the last generation's population entropy and the
/// population means of size and EC. With diversity = min(1, entropy / adaptive_entropy_threshold),
/// hidden = 1 − meanSize / meanEc (the share of the executed code that sits in modules) and
/// need = max(1 − diversity, hidden):
///   compression = compression_probability × (1 − need)
///   expansion   = max(expansion_probability, compression_probability × need).
MaRates NeedBasedRates(const MaParams& params, double entropy, double meanSize, double meanEc);

// [SECTION] Text ----------------------------------------------------------------------------------

/// "(defun MOD0 (ARG0 ...) body)" per module, then "(m1 ...)" and "(m2 ...)" (gp/tree_text.h).
std::string FormatMaProgram(const MaProgram& program);
/// Parses program text with definitions (any function names; a body calls only earlier
/// definitions) and checks it against `params`; the result is put in canonical form, so
/// unused definitions are dropped and names are not kept. The text of a canonical program
/// parses back to it exactly. On failure returns false with one located error and leaves *out
/// unchanged.
bool ParseMaProgram(std::string_view text, const MaParams& params, MaProgram* out, base::Diagnostics* errors);

// [SECTION] The method ----------------------------------------------------------------------------

class MaMethod final : public PopulationMethod<MaMethod, MaProgram, MaParams> {
 public:
  explicit MaMethod(const MaParams& params = {});

  ProgramOutputs Run(int index, const ProgramInputs& in) override;
  ProgramOutputs RunReference(int index, const ProgramInputs& in) override;
  /// With adaptive_rates, sets the next generation's rates (NeedBasedRates).
  void EndGeneration(base::Rng& rng, const std::vector<double>& standardizedFitness, double entropy,
                     std::vector<int>* replaced) override;
  Complexity Measure(int index) const override;
  MethodStats Stats() const override;
  std::string ProgramText(int index) const override;

  /// The compression and expansion rates in force.
  const MaRates& Rates() const { return rates_; }

 private:
  /// Random tree individuals (no modules yet).
  MaProgram RandomIndividual(base::Rng& rng) const override;
  /// The individual's modules, then its result trees calling them.
  CompiledIndividual Compile(int index) override;
  /// The rates return to the base rates.
  void Restart(int size) override;
  /// Crossover with crossover_probability, then per child: subtree mutation (if on),
  /// compression and expansion with the rates in force.
  void Vary(base::Rng& rng, MaProgram* a, MaProgram* b) const override;
  bool Parse(const std::string& text, MaProgram* out, base::Diagnostics* errors) const override;
  /// With adaptive_rates, "rates": {"compression", "expansion"} beside the population texts.
  void WriteSavedKeys(base::Json* saved) const override;
  SavedKeys ReadSavedKeys() override;
  void ReadRates(base::ObjectReader* reader);
  void MutateChild(base::Rng& rng, MaProgram* child) const;

  MaRates rates_;
};

}  // namespace kgp::gp

#endif
