#include "core/viewer/stats_columns.h"

#include <cstring>

namespace kgp::viewer {

const std::vector<StatsColumn>& StatsColumns() {
  static const std::vector<StatsColumn> kColumns = {
      {"best_fitness", "best", "The best fitness among this generation's evaluations (higher is better).",
       [](const exp::Stats& s) { return s.bestFitness; }},
      {"avg_fitness", "average", "The mean fitness of this generation's evaluations.",
       [](const exp::Stats& s) { return s.avgFitness; }},
      {"collisions", "collisions", "Control steps of the generation in which the robot touched something.",
       [](const exp::Stats& s) { return static_cast<double>(s.collisions); }},
      {"avg_size", "size", "Mean program size: tree nodes or linear instructions, a call counting as one.",
       [](const exp::Stats& s) { return s.avgSize; }},
      {"avg_sc", "SC", "Structural complexity: size plus the sizes of the distinct functions a program uses.",
       [](const exp::Stats& s) { return s.avgSc; }},
      {"avg_ec", "EC", "Evaluational complexity: size with every call expanded, about the work per step.",
       [](const exp::Stats& s) { return s.avgEc; }},
      {"entropy", "entropy", "Diversity of standardised fitness over 20 bins (0 = all alike, ln 20 = 3 at most).",
       [](const exp::Stats& s) { return s.entropy; }},
      {"adf_count", "ADFs", "ADF branches per individual (ADF method).",
       [](const exp::Stats& s) { return s.method.adfCount; }},
      {"modules", "modules", "Modules per individual (Module Acquisition).",
       [](const exp::Stats& s) { return s.method.modulesPerIndividual; }},
      {"function_set", "functions", "Functions in ARL's global function set.",
       [](const exp::Stats& s) { return s.method.functionSetSize; }},
      {"epochs", "epochs", "ARL epochs begun so far (an epoch starts when entropy drops).",
       [](const exp::Stats& s) { return s.method.epochs; }},
      {"rescues", "rescues", "Times a stuck robot was relocated this generation.",
       [](const exp::Stats& s) { return static_cast<double>(s.rescues); }},
      {"nonfinite", "non-finite", "Fitness values that were NaN or infinite this generation.",
       [](const exp::Stats& s) { return static_cast<double>(s.nonFinite); }},
      {"behaviour", "behaviour", "The champion's behaviour type on the test worlds (1 blind, 2 crude, 3 the task done well), every few generations.",
       [](const exp::Stats& s) { return static_cast<double>(s.behaviour); }},
  };
  return kColumns;
}

int StatsColumnIndex(const char* name) {
  const std::vector<StatsColumn>& c = StatsColumns();
  for (std::size_t i = 0; i < c.size(); ++i)
    if (std::strcmp(c[i].name, name) == 0) return static_cast<int>(i);
  return -1;
}

void StatsSeries::Sync(const std::vector<exp::Stats>& history) {
  const std::vector<StatsColumn>& c = StatsColumns();
  if (columns_.size() != c.size() || history.size() < rows_) {
    columns_.assign(c.size(), {});
    rows_ = 0;
  }
  for (; rows_ < history.size(); ++rows_)
    for (std::size_t i = 0; i < c.size(); ++i) columns_[i].push_back(c[i].get(history[rows_]));
}

void StatsSeries::Assign(const std::vector<std::string>& names, const std::vector<std::vector<double>>& values,
                         std::size_t rows) {
  const std::vector<StatsColumn>& c = StatsColumns();
  columns_.assign(c.size(), std::vector<double>(rows, 0.0));
  rows_ = rows;
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) {
    const int index = StatsColumnIndex(names[i].c_str());
    if (index >= 0 && values[i].size() == rows) columns_[static_cast<std::size_t>(index)] = values[i];
  }
}

bool StatsSeries::Used(int index) const {
  for (double v : Column(index))
    if (v != 0) return true;
  return false;
}

}  // namespace kgp::viewer
