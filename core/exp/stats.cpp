#include "core/exp/stats.h"

#include "core/base/number_text.h"

namespace kgp::exp {
namespace {

std::string Num(double v) { return base::FormatNumber(v); }

}  // namespace

std::string StatsCsvHeader() {
  return "generation,best_fitness,avg_fitness,collisions,avg_size,avg_sc,avg_ec,entropy,adf_count,modules,"
         "function_set,epochs,rescues,nonfinite,behaviour\n";
}

std::string StatsCsvRow(const Stats& s) {
  std::string row = std::to_string(s.generation);
  for (double v : {s.bestFitness, s.avgFitness}) row += "," + Num(v);
  row += "," + std::to_string(s.collisions);
  for (double v : {s.avgSize, s.avgSc, s.avgEc, s.entropy, s.method.adfCount, s.method.modulesPerIndividual,
                   s.method.functionSetSize, s.method.epochs})
    row += "," + Num(v);
  row += "," + std::to_string(s.rescues) + "," + std::to_string(s.nonFinite) + "," + std::to_string(s.behaviour) + "\n";
  return row;
}

base::Json StatsToJson(const Stats& s) {
  return {{"generation", s.generation},
          {"best_fitness", s.bestFitness},
          {"avg_fitness", s.avgFitness},
          {"collisions", s.collisions},
          {"avg_size", s.avgSize},
          {"avg_sc", s.avgSc},
          {"avg_ec", s.avgEc},
          {"entropy", s.entropy},
          {"adf_count", s.method.adfCount},
          {"modules", s.method.modulesPerIndividual},
          {"function_set", s.method.functionSetSize},
          {"epochs", s.method.epochs},
          {"rescues", s.rescues},
          {"nonfinite", s.nonFinite},
          {"behaviour", s.behaviour},
          {"best_program", s.bestProgram}};
}

bool StatsFromJson(const base::Json& j, const std::string& path, Stats* out, base::Diagnostics* errors) {
  const std::size_t before = errors->size();
  Stats s;
  {
    base::ObjectReader r(j, path, errors);
    if (!r.Ok()) return false;
    const base::Json keys = StatsToJson(s);  // every key StatsToJson writes is required
    for (auto it = keys.begin(); it != keys.end(); ++it) r.Require(it.key());
    r.Int("generation", &s.generation, 0);
    r.Number("best_fitness", &s.bestFitness, -std::numeric_limits<double>::max());
    r.Number("avg_fitness", &s.avgFitness, -std::numeric_limits<double>::max());
    r.Int64("collisions", &s.collisions, 0);
    r.Number("avg_size", &s.avgSize, 0);
    r.Number("avg_sc", &s.avgSc, 0);
    r.Number("avg_ec", &s.avgEc, 0);
    r.Number("entropy", &s.entropy, 0);
    r.Number("adf_count", &s.method.adfCount, 0);
    r.Number("modules", &s.method.modulesPerIndividual, 0);
    r.Number("function_set", &s.method.functionSetSize, 0);
    r.Number("epochs", &s.method.epochs, 0);
    r.Int64("rescues", &s.rescues, 0);
    r.Int64("nonfinite", &s.nonFinite, 0);
    r.Int("behaviour", &s.behaviour, 0, 3);
    r.String("best_program", &s.bestProgram);
  }
  if (base::HasErrorsSince(*errors, before)) return false;
  *out = std::move(s);
  return true;
}


}  // namespace kgp::exp
