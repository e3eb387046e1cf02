#include "core/exp/stats.h"

#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include "core/base/number_text.h"

namespace kgp::exp {
namespace {

// The member reached from a Stats row through `Path`: one member pointer, or two for the
// method's own statistics (&Stats::method, &gp::MethodStats::adfCount).
template <auto... Path>
struct Member {
  using Type = std::remove_reference_t<decltype((std::declval<Stats&>() .* ... .* Path))>;
  static double Get(const Stats& s) { return static_cast<double>((s .* ... .* Path)); }
  static void Set(Stats& s, double v) { (s .* ... .* Path) = static_cast<Type>(v); }
};
template <auto... Path>
constexpr StatsField kField = {
    std::is_integral_v<typename Member<Path...>::Type> ? ColumnKind::kInteger : ColumnKind::kReal,
    Member<Path...>::Get, Member<Path...>::Set};
template <auto M>
constexpr StatsField kMethodField = kField<&Stats::method, M>;

constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kWhole = 9007199254740992.0;  // 2^53: larger counts are not exact in a double

std::string Text(const StatsColumn& c, const Stats& s) {
  const double v = c.field.get(s);
  return c.field.kind == ColumnKind::kInteger ? std::to_string(static_cast<std::int64_t>(v)) : base::FormatNumber(v);
}

base::Json JsonValue(const StatsColumn& c, const Stats& s) {
  const double v = c.field.get(s);
  return c.field.kind == ColumnKind::kInteger ? base::Json(static_cast<std::int64_t>(v)) : base::Json(v);
}

// Reads column `c` into *s if present and valid; errors go through the reader.
void ReadColumn(base::ObjectReader& r, const StatsColumn& c, Stats* s) {
  if (c.field.kind == ColumnKind::kInteger) {
    auto v = static_cast<std::int64_t>(c.field.get(*s));
    if (r.Int64(c.name, &v, static_cast<std::int64_t>(c.min), static_cast<std::int64_t>(c.max)))
      c.field.set(*s, static_cast<double>(v));
  } else {
    double v = c.field.get(*s);
    if (r.Number(c.name, &v, c.min, c.max)) c.field.set(*s, v);
  }
}

}  // namespace

const std::vector<StatsColumn>& StatsColumns() {
  // ORDER: the stats.csv columns after generation (the file format, docs/evolution.md).
  static const std::vector<StatsColumn> kColumns = {
      {"best_fitness", kField<&Stats::bestFitness>, -kMax, kMax, "best", "best fitness",
       "The best fitness among this generation's evaluations (higher is better)."},
      {"avg_fitness", kField<&Stats::avgFitness>, -kMax, kMax, "average", "average fitness",
       "The mean fitness of this generation's evaluations."},
      {"collisions", kField<&Stats::collisions>, 0, kWhole, "collisions", "collisions",
       "Control steps of the generation in which the robot touched something."},
      {"avg_size", kField<&Stats::avgSize>, 0, kMax, "size", "average size",
       "Mean program size: tree nodes or linear instructions, a call counting as one."},
      {"avg_sc", kField<&Stats::avgSc>, 0, kMax, "SC", "average SC",
       "Structural complexity: size plus the sizes of the distinct functions a program uses."},
      {"avg_ec", kField<&Stats::avgEc>, 0, kMax, "EC", "average EC",
       "Evaluational complexity: size with every call expanded, about the work per step."},
      {"entropy", kField<&Stats::entropy>, 0, kMax, "entropy", "entropy",
       "Diversity of standardised fitness over 20 bins (0 = all alike, ln 20 = 3 at most)."},
      {"adf_count", kMethodField<&gp::MethodStats::adfCount>, 0, kMax, "ADFs", "ADF branches",
       "ADF branches per individual (ADF method)."},
      {"modules", kMethodField<&gp::MethodStats::modulesPerIndividual>, 0, kMax, "modules", "modules",
       "Modules per individual (Module Acquisition)."},
      {"function_set", kMethodField<&gp::MethodStats::functionSetSize>, 0, kMax, "functions", "function set size",
       "Functions in ARL's global function set."},
      {"epochs", kMethodField<&gp::MethodStats::epochs>, 0, kMax, "epochs", "ARL epochs",
       "ARL epochs begun so far (an epoch starts when entropy drops)."},
      {"rescues", kField<&Stats::rescues>, 0, kWhole, "rescues", "rescues",
       "Times a stuck robot was relocated this generation."},
      {"nonfinite", kField<&Stats::nonFinite>, 0, kWhole, "non-finite", "non-finite fitness values",
       "Fitness values that were NaN or infinite this generation."},
      {"behaviour", kField<&Stats::behaviour>, 0, 3, "behaviour", "behaviour type",
       "The champion's behaviour type on the test worlds (1 blind, 2 crude, 3 the task done well), every few "
       "generations."},
  };
  return kColumns;
}

const StatsColumn* FindStatsColumn(std::string_view name) {
  const int i = StatsColumnIndex(name);
  return i < 0 ? nullptr : &StatsColumns()[static_cast<std::size_t>(i)];
}

int StatsColumnIndex(std::string_view name) {
  const std::vector<StatsColumn>& columns = StatsColumns();
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (name == columns[i].name) return static_cast<int>(i);
  return -1;
}

std::string StatsCsvHeader() {
  std::string header = "generation";
  for (const StatsColumn& c : StatsColumns()) header += std::string(",") + c.name;
  return header + "\n";
}

std::string StatsCsvRow(const Stats& s) {
  std::string row = std::to_string(s.generation);
  for (const StatsColumn& c : StatsColumns()) row += "," + Text(c, s);
  return row + "\n";
}

base::Json StatsToJson(const Stats& s) {
  base::Json j = base::Json::object();
  j["generation"] = s.generation;
  for (const StatsColumn& c : StatsColumns()) j[c.name] = JsonValue(c, s);
  j["best_program"] = s.bestProgram;
  return j;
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
    for (const StatsColumn& c : StatsColumns()) ReadColumn(r, c, &s);
    r.String("best_program", &s.bestProgram);
  }
  if (base::HasErrorsSince(*errors, before)) return false;
  *out = std::move(s);
  return true;
}

}  // namespace kgp::exp
