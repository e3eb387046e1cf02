// Adaptive Representation through Learning ("arl", paper §3.5.5, after Rosca and Ballard):
// tree GP whose function set grows with building blocks discovered during the run.
//
// Individuals are tree-method individuals (two result trees) that may call the functions of
// one global function set shared by the whole population. When the population entropy falls
// below a threshold a new epoch begins: blocks of a fixed height are taken from the child of
// the last generation with the highest differential fitness, generalised into functions
// (every terminal occurrence becomes a parameter) and added to the set, and the worst part of
// the population is replaced by random individuals built with the extended set. A function
// that no tournament winner calls for `utility` generations is removed and its calls inlined.
// docs/methods/arl.md describes the algorithm and every choice the paper leaves open.
#ifndef KGP_GP_ARL_METHOD_H
#define KGP_GP_ARL_METHOD_H

#include <memory>
#include <string>
#include <vector>

#include "core/base/json.h"
#include "core/gp/method.h"
#include "core/gp/tree.h"
#include "core/gp/tree_method.h"
#include "core/gp/tree_ops.h"

namespace kgp::gp {

/// Parameters of the ARL method: the tree method's keys plus those below (JSON keys in
/// brackets; docs/methods/arl.md).
struct ArlParams {
  TreeParams tree;                 ///< init, depths, sizes, crossover, subtree mutation
  double entropyThreshold = 1.5;   ///< [entropy_threshold] 0..3: an epoch begins below it
  int blockHeight = 3;             ///< [block_height] 2..max_depth+1: node levels of candidate
                                   ///< blocks, as the paper counts ((Add s0 s1) has 2)
  int blocksPerEpoch = 2;          ///< [blocks_per_epoch] 0..64: new functions per epoch at most
  int maxArity = 4;                ///< [max_arity] 1..64: blocks with more terminals are skipped
  int maxFunctions = 16;           ///< [max_functions] 0..256: size limit of the function set
  double replaceFraction = 0.2;    ///< [replace_fraction] 0..1: share replaced by newcomers
  int utility = 5;                 ///< [utility] 1..1000000: generations an unused function lives
  bool replaceBlock = true;        ///< [replace_block] the source block becomes a call
  bool dynamicThreshold = false;   ///< [dynamic_threshold] replace entropy_threshold by the rule:
  double dynamicFraction = 0.8;    ///< [dynamic_fraction] 0..1: an epoch begins below this ×
                                   ///< the highest entropy since the last epoch
};

/// Reads `json` (an object, or null for all defaults) over the values already in *out. On any
/// error (located by JSON path under `path`; unknown keys are errors) returns false and leaves
/// *out unchanged.
bool ReadArlParams(const base::Json& json, const std::string& path, ArlParams* out, base::Diagnostics* errors);
/// Every parameter, as ReadArlParams reads them.
base::Json ArlParamsJson(const ArlParams& params);

/// Book-keeping of one function of the global set (its body is in the FunctionTable).
struct ArlFunction {
  int id = 0;        ///< stable identity: the function prints as F<id>
  int arity = 1;     ///< parameters ARG0..ARG<arity−1>, each used by the body
  int utility = 1;   ///< generations left before removal unless a winner calls it
  bool used = false; ///< a tournament winner called it (directly or not) this generation
};

class ArlMethod final : public Method {
 public:
  explicit ArlMethod(const ArlParams& params = {});

  std::string Name() const override { return "arl"; }
  base::Json Params() const override { return ArlParamsJson(params_); }
  /// Random individuals over the plain function set; forgets the function set and epochs.
  void Initialize(base::Rng& rng, int size) override;
  int PopulationSize() const override { return static_cast<int>(population_.size()); }
  ProgramOutputs Run(int index, const ProgramInputs& in) override;
  /// Tree breeding over the extended alphabet; marks the winners' functions as used and
  /// records each varied child's least fit parent (BreedingContext::winnerStandardized).
  void Breed(base::Rng& rng, int winnerA, int winnerB, int loserA, int loserB, const BreedingContext& context) override;
  /// Utility counters and removals, then (entropy below the threshold) a new epoch.
  void EndGeneration(base::Rng& rng, const std::vector<double>& standardizedFitness, double entropy,
                     std::vector<int>* replaced) override;
  Complexity Measure(int index) const override;
  MethodStats Stats() const override;
  /// Self-contained text: the definitions individual `index` reaches, then m1 and m2.
  std::string ProgramText(int index) const override;
  /// Adds the text's functions to the global set (reusing identical bodies) and sets the
  /// individual; on any error changes nothing.
  bool SetProgramText(int index, const std::string& text, base::Diagnostics* errors) override;
  base::Json Save() const override;
  bool Load(const base::Json& json, base::Diagnostics* errors) override;

  /// The typed parameters.
  const ArlParams& Config() const { return params_; }
  /// Individual `index`'s genome (calls index Functions()).
  const TreeProgram& Individual(int index) const;
  /// The global function set: bodies and their book-keeping, in creation order (a body calls
  /// only functions before it).
  const FunctionTable& Functions() const { return functions_; }
  const std::vector<ArlFunction>& FunctionInfo() const { return info_; }
  /// Epochs begun so far.
  int Epochs() const { return epochs_; }

 private:
  void RefreshSymbols();
  void MarkUsed(const TreeProgram& program);
  void AgeFunctions(std::vector<int>* failed);
  void RemoveFunction(int function, std::vector<int>* failed);
  bool EpochDue(double entropy);
  void StartEpoch(base::Rng& rng, const std::vector<double>& standardizedFitness, const std::vector<int>& fresh,
                  std::vector<int>* replaced);
  int MostPromising(const std::vector<double>& standardizedFitness) const;
  void DiscoverFunctions(base::Rng& rng, int source);
  void ReplaceWorst(base::Rng& rng, const std::vector<double>& standardizedFitness, int keep,
                    const std::vector<int>& fresh, std::vector<int>* replaced);
  TreeProgram Newcomer(base::Rng& rng) const;

  ArlParams params_;
  std::vector<TreeProgram> population_;
  FunctionTable functions_;
  std::vector<ArlFunction> info_;
  TreeSymbols symbols_;     // F<id> names of functions_, for text
  TreeAlphabet alphabet_;   // the tree alphabet plus a call of every function
  int nextId_ = 0;
  int epochs_ = 0;
  double peakEntropy_ = 0;  // dynamic threshold: highest entropy since the last epoch
  // Per slot: the varied child bred into it this generation and its least fit parent's
  // standardised fitness (the differential-fitness record), or none.
  std::vector<double> parentFitness_;
  std::vector<bool> bredChild_;
};

/// An ArlMethod from JSON parameters (see ReadArlParams); nullptr on error.
std::unique_ptr<Method> CreateArlMethod(const base::Json& params, const std::string& path, base::Diagnostics* errors);

}  // namespace kgp::gp

#endif
