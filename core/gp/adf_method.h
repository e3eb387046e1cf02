// Koza's Automatically Defined Functions ("adf", paper §3.5.3; docs/methods/adf.md).
//
// An individual is `adf_count` function-defining branches ADF0.. of `adf_args` arguments each,
// plus the two result branches m1 and m2 of the tree method. ADF bodies are built from the
// tree function set over the terminals ARG0.. and random constants (no sensors, no calls);
// result branches from the tree function and terminal sets plus calls of the individual's own
// ADFs. Crossover is branch-typed: both points lie in branches of the same type (ADFk with
// ADFk, m1 with m1, m2 with m2), so material never moves between branch types.
#ifndef KGP_GP_ADF_METHOD_H
#define KGP_GP_ADF_METHOD_H

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/json.h"
#include "core/gp/method.h"
#include "core/gp/tree.h"
#include "core/gp/tree_method.h"
#include "core/gp/tree_ops.h"

namespace kgp::gp {

/// Most function-defining branches an individual may have (the paper ran 1, 2 and 3).
inline constexpr int kMaxAdfCount = 3;
/// Most arguments an ADF may take (the widest primitive, IFLTE, takes 4).
inline constexpr int kMaxAdfArgs = 4;

/// How crossover and mutation choose the branch they work on.
enum class BranchSelection {
  kNodes,    ///< with probability proportional to the branch's nodes (Koza's whole-program draw)
  kUniform,  ///< every branch (each ADF, m1, m2) with equal odds
};
/// "nodes", "uniform".
std::string_view BranchSelectionName(BranchSelection selection);

/// Parameters of the ADF method; the JSON keys are in brackets (docs/methods/adf.md).
struct AdfParams {
  /// The tree keys: init, init_depth, max_depth, max_size (of each result branch),
  /// crossover_probability, crossover_points, subtree_mutation_probability, mutation_depth.
  TreeParams tree;
  int adfCount = 2;       ///< [adf_count] function-defining branches, 1..kMaxAdfCount
  int adfArgs = 2;        ///< [adf_args] arguments of every ADF, 1..kMaxAdfArgs
  int adfInitDepth = 4;   ///< [adf_init_depth] depth of initial ADF bodies, 0..adf_max_depth
  int adfMaxDepth = 8;    ///< [adf_max_depth] depth limit of ADF bodies, 0..64
  int adfMaxSize = 256;   ///< [adf_max_size] node limit of ADF bodies, 1..2048
  BranchSelection branchSelection = BranchSelection::kNodes;  ///< [branch_selection]

  TreeLimits ResultLimits() const { return tree.Limits(); }
  TreeLimits AdfLimits() const { return {adfMaxDepth, adfMaxSize}; }
};

/// Reads `json` (an object, or null for all defaults) into *out, starting from the defaults.
/// An absent adf_max_depth or adf_max_size takes the value of max_depth or max_size, an absent
/// adf_init_depth that of init_depth (lowered to adf_max_depth if that is smaller). On any
/// error (located by JSON path under `path`; unknown keys are errors) returns false and leaves
/// *out unchanged.
bool ReadAdfParams(const base::Json& json, const std::string& path, AdfParams* out, base::Diagnostics* errors);
/// Every parameter, as ReadAdfParams reads them.
base::Json AdfParamsJson(const AdfParams& params);

/// One individual's genome.
struct AdfProgram {
  FunctionTable adfs;   ///< bodies of ADF0..ADF<adf_count−1>; a call node's value indexes them
  TreeProgram program;  ///< the result branches m1 and m2

  friend bool operator==(const AdfProgram& a, const AdfProgram& b) {
    return a.adfs == b.adfs && a.program == b.program;
  }
  friend bool operator!=(const AdfProgram& a, const AdfProgram& b) { return !(a == b); }
};

/// "ADF0", "ADF1", ...: the name of function-defining branch `index` in program text.
std::string AdfName(int index);

class AdfMethod final : public Method {
 public:
  explicit AdfMethod(const AdfParams& params = {});

  std::string Name() const override { return "adf"; }
  base::Json Params() const override { return AdfParamsJson(params_); }
  /// Each individual: ADF0.. bodies, then m1 and m2, each by the `init` method.
  void Initialize(base::Rng& rng, int size) override;
  int PopulationSize() const override { return static_cast<int>(population_.size()); }
  /// The result branches, calling the individual's own ADF bodies. Never allocates.
  ProgramOutputs Run(int index, const ProgramInputs& in) override;
  /// Reproduction, then branch-typed crossover, then (optionally) subtree mutation per child.
  void Breed(base::Rng& rng, int winnerA, int winnerB, int loserA, int loserB, const BreedingContext& context) override;
  /// size = nodes of m1 and m2 (a call counts one); SC adds each ADF they call once; EC is the
  /// work of one evaluation (MeasureWithCalls, gp/tree_calls.h).
  Complexity Measure(int index) const override;
  /// adfCount = adf_count (every individual has that many branches).
  MethodStats Stats() const override;
  /// "(defun ADF0 (ARG0 ARG1) body)" lines, then "(m1 ...)" and "(m2 ...)".
  std::string ProgramText(int index) const override;
  /// Accepts exactly adf_count definitions named ADF0.. in order, each with adf_args
  /// parameters, whose bodies read no inputs and make no calls; every branch within its
  /// limits. False with one located error otherwise (the individual is then unchanged).
  bool SetProgramText(int index, const std::string& text, base::Diagnostics* errors) override;
  base::Json Save() const override;
  /// Checks every program before replacing the population.
  bool Load(const base::Json& json, base::Diagnostics* errors) override;

  /// The typed parameters.
  const AdfParams& Config() const { return params_; }
  /// Individual `index`'s genome.
  const AdfProgram& Individual(int index) const;

 private:
  // Branches are numbered ADF0..ADF<n−1>, then m1 (n) and m2 (n + 1).
  int BranchCount() const { return params_.adfCount + 2; }
  bool IsAdfBranch(int branch) const { return branch < params_.adfCount; }
  int PickBranch(base::Rng& rng, const AdfProgram& program) const;
  TreeLimits LimitsOf(int branch) const;
  const TreeAlphabet& AlphabetOf(int branch) const;

  AdfProgram RandomIndividual(base::Rng& rng) const;
  void Crossover(base::Rng& rng, AdfProgram* a, AdfProgram* b) const;
  void Mutate(base::Rng& rng, AdfProgram* program) const;
  bool Parse(const std::string& text, AdfProgram* out, base::Diagnostics* errors) const;

  AdfParams params_;
  TreeAlphabet adfAlphabet_;     // ARG0.., constants, the function set
  TreeAlphabet resultAlphabet_;  // inputs, constants, the function set, calls of ADF0..
  std::vector<AdfProgram> population_;
};

/// An AdfMethod from JSON parameters (see ReadAdfParams); nullptr on error.
std::unique_ptr<Method> CreateAdfMethod(const base::Json& params, const std::string& path, base::Diagnostics* errors);

}  // namespace kgp::gp

#endif
