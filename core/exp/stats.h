// Per-generation statistics: one Stats row type that every method fills the same way, its CSV
// and JSON forms, and population entropy (DESIGN.md §6).
#ifndef KGP_EXP_STATS_H
#define KGP_EXP_STATS_H

#include <cstdint>
#include <string>
#include <vector>

#include "core/base/json.h"
#include "core/gp/method.h"

namespace kgp::exp {

struct Stats {
  int generation = 0;            ///< 0 = the tournaments on the initial random population
  double bestFitness = 0;        ///< best fitness of the evaluations made this generation
  double avgFitness = 0;         ///< mean fitness of those evaluations
  std::int64_t collisions = 0;   ///< control steps of the generation in which the robot touched anything
  double avgSize = 0;            ///< population means at the end of the generation
  double avgSc = 0;
  double avgEc = 0;
  double entropy = 0;            ///< of the standardised fitness, 20 equal-width bins, natural log
  gp::MethodStats method;            ///< per-method columns (0 where they do not apply)
  std::int64_t rescues = 0;      ///< relocations of a stuck robot this generation
  std::int64_t nonFinite = 0;    ///< fitness values that were NaN or infinite this generation
  int behaviour = 0;             ///< the champion's behaviour type 1..3 when classified after this
                                 ///< generation (exp::Run, docs/behaviour.md), else 0
  std::string bestProgram;       ///< program text of the individual with bestFitness
};

/// The CSV header line (with newline): generation,best_fitness,avg_fitness,collisions,avg_size,
/// avg_sc,avg_ec,entropy,adf_count,modules,function_set,epochs,rescues,nonfinite,behaviour
std::string StatsCsvHeader();
/// One CSV line (with newline); numbers in shortest round-trip form.
std::string StatsCsvRow(const Stats& s);
/// One row as a JSON object (with the best program).
base::Json StatsToJson(const Stats& s);
/// Reads StatsToJson back (the object at JSON path `path`; every key required); false with
/// located errors, and *out unchanged, if it is malformed.
bool StatsFromJson(const base::Json& j, const std::string& path, Stats* out, base::Diagnostics* errors);


}  // namespace kgp::exp

#endif
