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

#include <cstddef>
#include <iterator>
#include <string>
#include <string_view>

#include "core/base/json.h"
#include "core/gp/param_table.h"
#include "core/gp/population_method.h"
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
/// The names of BranchSelection's values, in its order (ORDER: BranchSelection).
inline constexpr std::string_view kBranchSelectionNames[] = {"nodes", "uniform"};
static_assert(std::size(kBranchSelectionNames) == static_cast<std::size_t>(BranchSelection::kUniform) + 1,
              "ORDER: BranchSelection");
/// "nodes", "uniform".
std::string_view BranchSelectionName(BranchSelection selection);

/// Parameters of the ADF method: the tree method's keys (kTreeParamTable, for the result
/// branches) and one row of kAdfParamTable per other member (docs/methods/adf.md).
struct AdfParams {
  TreeParams tree;
  int adfCount = 2;
  int adfArgs = 2;
  int adfInitDepth = 4;
  int adfMaxDepth = 8;
  int adfMaxSize = 256;
  BranchSelection branchSelection = BranchSelection::kNodes;

  TreeLimits ResultLimits() const { return tree.Limits(); }
  TreeLimits AdfLimits() const { return {adfMaxDepth, adfMaxSize}; }
};

/// The ADF keys after the tree keys, in the order they are read. When absent, adf_max_depth
/// and adf_max_size follow max_depth and max_size, and adf_init_depth follows init_depth
/// (lowered to adf_max_depth if that is smaller); adf_init_depth must not exceed adf_max_depth.
inline constexpr ParamField<AdfParams> kAdfParamTable[] = {
    Field<&AdfParams::adfCount>("adf_count", 1, kMaxAdfCount, "function-defining branches per individual"),
    Field<&AdfParams::adfArgs>("adf_args", 1, kMaxAdfArgs, "arguments of every ADF"),
    Field<&AdfParams::adfMaxDepth>("adf_max_depth", 0, kMaxTreeDepth, "depth limit of each ADF body"),
    Field<&AdfParams::adfMaxSize>("adf_max_size", 1, kMaxTreeNodes, "node limit of each ADF body"),
    Field<&AdfParams::adfInitDepth>("adf_init_depth", 0, kMaxTreeDepth,
                                    "depth of initial ADF bodies, up to adf_max_depth"),
    Field<&AdfParams::branchSelection>("branch_selection", kBranchSelectionNames,
                                       "how crossover and mutation choose a branch"),
};

/// ReadParams and ParamsJson for AdfParams (gp/population_method.h). ReadParams starts from the
/// defaults, not from *out, since the absent ADF keys follow the tree keys.
bool ReadParams(const base::Json& json, const std::string& path, AdfParams* out, base::Diagnostics* errors);
base::Json ParamsJson(const AdfParams& params);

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

class AdfMethod final : public PopulationMethod<AdfMethod, AdfProgram, AdfParams> {
 public:
  explicit AdfMethod(const AdfParams& params = {});

  /// The result branches, calling the individual's own ADF bodies. Never allocates.
  ProgramOutputs Run(int index, const ProgramInputs& in) override;
  ProgramOutputs RunReference(int index, const ProgramInputs& in) override;
  /// size = nodes of m1 and m2 (a call counts one); SC adds each ADF they call once; EC is the
  /// work of one evaluation (MeasureWithCalls, gp/tree_calls.h).
  Complexity Measure(int index) const override;
  /// adfCount = adf_count (every individual has that many branches).
  MethodStats Stats() const override;
  /// "(defun ADF0 (ARG0 ARG1) body)" lines, then "(m1 ...)" and "(m2 ...)".
  std::string ProgramText(int index) const override;

 private:
  // Branches are numbered ADF0..ADF<n−1>, then m1 (n) and m2 (n + 1).
  int BranchCount() const { return params_.adfCount + 2; }
  bool IsAdfBranch(int branch) const { return branch < params_.adfCount; }
  int PickBranch(base::Rng& rng, const AdfProgram& program) const;
  TreeLimits LimitsOf(int branch) const;
  const TreeAlphabet& AlphabetOf(int branch) const;

  /// ADF0.. bodies, then m1 and m2, each by the `init` method.
  AdfProgram RandomIndividual(base::Rng& rng) const override;
  /// The ADF bodies, then the result branches calling them.
  CompiledIndividual Compile(int index) override;
  /// Branch-typed crossover, then (optionally) subtree mutation per child.
  void Vary(base::Rng& rng, AdfProgram* a, AdfProgram* b) const override;
  void Crossover(base::Rng& rng, AdfProgram* a, AdfProgram* b) const;
  void Mutate(base::Rng& rng, AdfProgram* program) const;
  /// Accepts exactly adf_count definitions named ADF0.. in order, each with adf_args
  /// parameters, whose bodies read no inputs and make no calls; every branch within its
  /// limits. False with one located error otherwise (SetProgramText and Load).
  bool Parse(const std::string& text, AdfProgram* out, base::Diagnostics* errors) const override;

  TreeAlphabet adfAlphabet_;     // ARG0.., constants, the function set
  TreeAlphabet resultAlphabet_;  // inputs, constants, the function set, calls of ADF0..
};

}  // namespace kgp::gp

#endif
