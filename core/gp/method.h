// gp::Method: what the evolution loop needs from a GP method (tree, linear, ADF, MA, ARL).
//
// A method owns its population and everything representation-specific (genomes, operators,
// function sets). The loop (gp/evolution.h) sees individuals only by index: it asks a method
// to control the robot with individual i, to breed two tournament winners into two losers'
// slots, and for measurements. Every stochastic call takes the Rng first; methods never draw
// from anywhere else, so runs are reproducible.
#ifndef KGP_GP_METHOD_H
#define KGP_GP_METHOD_H

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/base/diagnostic.h"
#include "core/base/json.h"
#include "core/base/rng.h"

namespace kgp::gp {

/// What a program reads: the robot's 16 sensor values as integers.
struct ProgramInputs {
  std::int32_t s[8] = {};  ///< IR proximity 0..1023
  std::int32_t l[8] = {};  ///< ambient light ~50..500
};

/// A program's two raw 32-bit outputs (m1: left wheel, m2: right wheel), before scaling.
struct ProgramOutputs {
  std::int32_t m1 = 0, m2 = 0;
};

/// Size measures of one individual (docs/gp-methods.md, "Complexity").
struct Complexity {
  double size = 0;        ///< nodes (trees, counting a call as one) or instructions (linear)
  double structural = 0;  ///< size + sizes of the distinct functions reachable from it
  double evaluational = 0;///< size with every call expanded recursively
};

/// Per-method statistics columns (0 where they do not apply), averaged over the population
/// where that makes sense.
struct MethodStats {
  double adfCount = 0;        ///< ADF branches per individual
  double modulesPerIndividual = 0;
  double functionSetSize = 0; ///< ARL: functions in the global set
  double epochs = 0;          ///< ARL: epochs begun so far
};

/// A tournament's outcome, for methods that learn from it (ARL's differential fitness).
struct BreedingContext {
  double winnerFitness[2] = {};       ///< the winners' on-line fitness in this tournament
  double loserFitness[2] = {};
  double winnerStandardized[2] = {};  ///< the winners' standardised fitness (gp/evolution.h)
};

class Method {
 public:
  virtual ~Method() = default;

  /// "tree", "linear", "adf", "ma", "arl".
  virtual std::string Name() const = 0;
  /// The method's parameters, every default filled in: CreateMethod(Name(), Params(), ...)
  /// builds an identically configured method (gp/registry.h).
  virtual base::Json Params() const { return base::Json::object(); }
  /// Replaces the population with `size` random individuals.
  virtual void Initialize(base::Rng& rng, int size) = 0;
  virtual int PopulationSize() const = 0;

  /// Runs individual `index` on one step's inputs, with its compiled code (gp/compiled.h). Must
  /// not allocate (called every step) once the individual has run since it last changed.
  virtual ProgramOutputs Run(int index, const ProgramInputs& in) = 0;
  /// What Run computes, kept state included, with the reference interpreter (gp/tree.h,
  /// gp/linear.h) instead of the compiled code: for tests and benchmarks. Never allocates.
  virtual ProgramOutputs RunReference(int index, const ProgramInputs& in) = 0;
  /// Forgets any state kept between steps (linear GP's "memory" registers).
  virtual void ResetState(int index) { (void)index; }

  /// Copies the winners into the losers' slots (reproduction), then varies the copies
  /// (crossover with the method's probability, mutation where the method has it).
  virtual void Breed(base::Rng& rng, int winnerA, int winnerB, int loserA, int loserB,
                     const BreedingContext& context) = 0;
  /// Called once after each generation with every individual's standardised fitness and the
  /// population entropy; population-level work (ARL epochs, utility counters) happens here.
  /// Individuals replaced by new ones (ARL's random newcomers) are appended to *replaced, so
  /// the loop forgets their fitness records.
  virtual void EndGeneration(base::Rng& rng, const std::vector<double>& standardizedFitness, double entropy,
                             std::vector<int>* replaced) {
    (void)rng, (void)standardizedFitness, (void)entropy, (void)replaced;
  }

  virtual Complexity Measure(int index) const = 0;
  virtual MethodStats Stats() const { return {}; }

  /// Individual `index` as readable, parseable program text.
  virtual std::string ProgramText(int index) const = 0;
  /// Replaces individual `index` by the program `text`; false with diagnostics on error.
  virtual bool SetProgramText(int index, const std::string& text, base::Diagnostics* errors) = 0;

  /// The whole population (and method state such as ARL's function set) as JSON, and back.
  virtual base::Json Save() const = 0;
  virtual bool Load(const base::Json& json, base::Diagnostics* errors) = 0;
};

}  // namespace kgp::gp

#endif
