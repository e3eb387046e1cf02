// Per-generation statistics: one Stats row type that every method fills the same way, the one
// table of its columns (names, number kinds, accessors, texts, accepted ranges), and the row's
// CSV and JSON forms written and read through that table (docs/evolution.md).
//
// Adding a column is one member in Stats and one row in stats.cpp's table: stats.csv, stats.json,
// snapshots, the viewer's plots and its column help follow. `generation` (the row's key, the
// first CSV column) and `bestProgram` (stats.json only) are not statistics and not in the table.
#ifndef KGP_EXP_STATS_H
#define KGP_EXP_STATS_H

#include <cstdint>
#include <string>
#include <string_view>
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
  gp::MethodStats method;        ///< per-method columns (0 where they do not apply)
  std::int64_t rescues = 0;      ///< relocations of a stuck robot this generation
  std::int64_t nonFinite = 0;    ///< fitness values that were NaN or infinite this generation
  int behaviour = 0;             ///< the champion's behaviour type 1..3 when classified after this
                                 ///< generation (exp::Run, docs/behaviour.md), else 0
  std::string bestProgram;       ///< program text of the individual with bestFitness
};

/// How a column's values are written: integers as std::to_string does, reals in the shortest
/// form that reads back exactly (base::FormatNumber).
enum class ColumnKind { kInteger, kReal };

/// The Stats member a column shows, read and written as a double (integers up to 2^53 are exact).
struct StatsField {
  ColumnKind kind;                   ///< from the member's type
  double (*get)(const Stats& row);
  void (*set)(Stats& row, double value);
};

/// One statistics column.
struct StatsColumn {
  const char* name;     ///< stats.csv header and stats.json key: "avg_sc"
  StatsField field;
  double min, max;      ///< the values StatsFromJson accepts (integer columns: whole numbers only)
  const char* label;    ///< short, for plot legends: "SC"
  const char* title;    ///< long, for report pages: "average SC"
  const char* tooltip;  ///< the concept in one sentence
};

/// Every statistics column, in stats.csv order (after `generation`).
const std::vector<StatsColumn>& StatsColumns();
/// The column called `name`, or nullptr.
const StatsColumn* FindStatsColumn(std::string_view name);
/// Index of the column called `name` in StatsColumns(), or -1.
int StatsColumnIndex(std::string_view name);

/// The CSV header line (with newline): generation,best_fitness,avg_fitness,collisions,avg_size,
/// avg_sc,avg_ec,entropy,adf_count,modules,function_set,epochs,rescues,nonfinite,behaviour
std::string StatsCsvHeader();
/// One CSV line (with newline).
std::string StatsCsvRow(const Stats& s);
/// One row as a JSON object: generation, every column, best_program.
base::Json StatsToJson(const Stats& s);
/// Reads StatsToJson back (the object at JSON path `path`; every key required); false with
/// located errors, and *out unchanged, if it is malformed.
bool StatsFromJson(const base::Json& j, const std::string& path, Stats* out, base::Diagnostics* errors);

}  // namespace kgp::exp

#endif
