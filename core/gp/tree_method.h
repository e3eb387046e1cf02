// Canonical tree GP ("tree", paper §3.5.1): two result trees per individual, full
// initialisation, subtree crossover and reproduction; subtree mutation as an option.
#ifndef KGP_GP_TREE_METHOD_H
#define KGP_GP_TREE_METHOD_H

#include <string>

#include "core/base/json.h"
#include "core/gp/param_table.h"
#include "core/gp/population_method.h"
#include "core/gp/tree.h"
#include "core/gp/tree_ops.h"

namespace kgp::gp {

/// Parameters of the tree method: one row of kTreeParamTable per member (docs/gp-methods.md).
struct TreeParams {
  TreeInit init = TreeInit::kFull;
  int initDepth = 4;
  int maxDepth = 8;
  int maxSize = 256;
  double crossoverProbability = 0.9;
  PointSelection crossoverPoints = PointSelection::kKoza;
  double subtreeMutationProbability = 0;
  int mutationDepth = 3;

  TreeLimits Limits() const { return {maxDepth, maxSize}; }
};

/// The tree keys, in the order they are read. init_depth and mutation_depth must not exceed
/// max_depth.
inline constexpr ParamField<TreeParams> kTreeParamTable[] = {
    Field<&TreeParams::init>("init", kTreeInitNames, "how initial trees are built"),
    Field<&TreeParams::maxDepth>("max_depth", 0, kMaxTreeDepth, "depth limit of each result tree; deeper offspring are rejected"),
    Field<&TreeParams::initDepth>("init_depth", 0, kMaxTreeDepth, "depth of initial trees, up to max_depth"),
    Field<&TreeParams::maxSize>("max_size", 1, kMaxTreeNodes, "node limit of each result tree"),
    Field<&TreeParams::crossoverProbability>("crossover_probability", 0, 1,
                                                 "chance that the copied winners are crossed over, not just reproduced"),
    Field<&TreeParams::crossoverPoints>("crossover_points", kPointSelectionNames,
                                        "how crossover and mutation points are chosen (koza: 90 % at functions, 10 % at leaves)"),
    Field<&TreeParams::subtreeMutationProbability>("subtree_mutation_probability", 0, 1,
                                                   "chance of a subtree mutation per child (0 in the paper)"),
    Field<&TreeParams::mutationDepth>("mutation_depth", 0, kMaxTreeDepth,
                                      "depth of the subtrees mutation makes, up to max_depth"),
};

/// Reads the tree keys through `reader` into *out and checks them against each other: the
/// hierarchical methods, whose parameters extend the tree method's, read them this way before
/// their own keys.
void ReadTreeParamKeys(base::ObjectReader* reader, TreeParams* out);

/// ReadParams and ParamsJson for TreeParams (gp/population_method.h).
bool ReadParams(const base::Json& json, const std::string& path, TreeParams* out, base::Diagnostics* errors);
base::Json ParamsJson(const TreeParams& params);

/// The tree method's variation of two copied winners: crossover with crossover_probability,
/// then subtree mutation with subtree_mutation_probability per child, new subtrees drawn from
/// `alphabet` (ARL varies its individuals so, over its extended alphabet).
void VaryTreePrograms(base::Rng& rng, TreeProgram* a, TreeProgram* b, const TreeParams& params,
                      const TreeAlphabet& alphabet = {});

class TreeMethod final : public PopulationMethod<TreeMethod, TreeProgram, TreeParams> {
 public:
  explicit TreeMethod(const TreeParams& params = {});

  ProgramOutputs Run(int index, const ProgramInputs& in) override;
  ProgramOutputs RunReference(int index, const ProgramInputs& in) override;
  Complexity Measure(int index) const override;
  std::string ProgramText(int index) const override;

 private:
  TreeProgram RandomIndividual(base::Rng& rng) const override;
  CompiledIndividual Compile(int index) override;
  void Vary(base::Rng& rng, TreeProgram* a, TreeProgram* b) const override;
  bool Parse(const std::string& text, TreeProgram* out, base::Diagnostics* errors) const override;
};

}  // namespace kgp::gp

#endif
