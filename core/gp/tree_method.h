// Canonical tree GP ("tree", paper §3.5.1): two result trees per individual, full
// initialisation, subtree crossover and reproduction; subtree mutation as an option.
#ifndef KGP_GP_TREE_METHOD_H
#define KGP_GP_TREE_METHOD_H

#include <memory>
#include <string>
#include <vector>

#include "core/base/json.h"
#include "core/gp/method.h"
#include "core/gp/tree.h"
#include "core/gp/tree_ops.h"

namespace kgp::gp {

/// Parameters of the tree method; the JSON keys are in brackets (docs/gp-methods.md).
struct TreeParams {
  TreeInit init = TreeInit::kFull;                  ///< [init] "full" | "grow" | "ramped"
  int initDepth = 4;                                ///< [init_depth] 0..max_depth
  int maxDepth = 8;                                 ///< [max_depth] 0..64, per result tree
  int maxSize = 256;                                ///< [max_size] nodes per result tree, 1..2048
  double crossoverProbability = 0.9;                ///< [crossover_probability] per breeding
  PointSelection crossoverPoints = PointSelection::kKoza;  ///< [crossover_points] "koza" | "uniform"
  double subtreeMutationProbability = 0;            ///< [subtree_mutation_probability] per child
  int mutationDepth = 3;                            ///< [mutation_depth] new subtrees' depth, 0..max_depth

  TreeLimits Limits() const { return {maxDepth, maxSize}; }
};

/// Reads the tree keys above through `reader` into *out and checks them against each other:
/// the hierarchical methods, whose parameters extend the tree method's, read them this way
/// before their own keys.
void ReadTreeParamKeys(base::ObjectReader* reader, TreeParams* out);
/// Writes the tree keys into the object *json.
void WriteTreeParamKeys(const TreeParams& params, base::Json* json);

/// Reads `json` (an object, or null for all defaults) over the values already in *out. On any
/// error (located by JSON path under `path`; unknown keys are errors) returns false and leaves
/// *out unchanged.
bool ReadTreeParams(const base::Json& json, const std::string& path, TreeParams* out, base::Diagnostics* errors);
/// Every parameter, as ReadTreeParams reads them.
base::Json TreeParamsJson(const TreeParams& params);

class TreeMethod final : public Method {
 public:
  explicit TreeMethod(const TreeParams& params = {});

  std::string Name() const override { return "tree"; }
  base::Json Params() const override { return TreeParamsJson(params_); }
  void Initialize(base::Rng& rng, int size) override;
  int PopulationSize() const override { return static_cast<int>(population_.size()); }
  ProgramOutputs Run(int index, const ProgramInputs& in) override;
  void Breed(base::Rng& rng, int winnerA, int winnerB, int loserA, int loserB, const BreedingContext& context) override;
  Complexity Measure(int index) const override;
  std::string ProgramText(int index) const override;
  bool SetProgramText(int index, const std::string& text, base::Diagnostics* errors) override;
  base::Json Save() const override;
  bool Load(const base::Json& json, base::Diagnostics* errors) override;

  /// The typed parameters.
  const TreeParams& Config() const { return params_; }
  /// Individual `index`'s genome.
  const TreeProgram& Individual(int index) const;

 private:
  TreeParams params_;
  std::vector<TreeProgram> population_;
};

/// A TreeMethod from JSON parameters (see ReadTreeParams); nullptr on error.
std::unique_ptr<Method> CreateTreeMethod(const base::Json& params, const std::string& path, base::Diagnostics* errors);

}  // namespace kgp::gp

#endif
