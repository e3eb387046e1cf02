#include "core/exp/report.h"

// [SECTION] reading: stats.csv, experiment.json, batch.json
// [SECTION] statistics: quantiles, first occurrence, stability scores, ratings
// [SECTION] building the report
// [SECTION] text helpers: numbers, escaping
// [SECTION] SVG charts
// [SECTION] HTML page

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <set>

#include "core/base/assert.h"
#include "core/exp/task.h"

namespace kgp::exp {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// ORDER: Score
constexpr const char* kScoreKeys[] = {"entropy_stability", "size_stability", "behavioural_performance"};
constexpr const char* kScoreLabels[] = {"entropy stability", "size stability", "behavioural performance"};
static_assert(sizeof kScoreKeys / sizeof kScoreKeys[0] == kScoreCount);

using gp::MethodRank;
using gp::MethodTitle;

// ----------------------------------------------------------------------------------------------
// [SECTION] reading: stats.csv, experiment.json, batch.json
// ----------------------------------------------------------------------------------------------

struct Field {
  std::string_view text;
  int column;  // 1-based byte column
};

std::vector<Field> SplitCsvLine(std::string_view line) {
  std::vector<Field> fields;
  std::size_t start = 0;
  while (true) {
    std::size_t comma = line.find(',', start);
    std::size_t end = comma == std::string_view::npos ? line.size() : comma;
    fields.push_back({line.substr(start, end - start), static_cast<int>(start) + 1});
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

bool ParseDouble(std::string_view text, double* out) {
  std::string s(text);
  if (s.empty() || s.find_first_of(" \t") != std::string::npos) return false;
  char* end = nullptr;
  *out = std::strtod(s.c_str(), &end);
  return *end == '\0';
}

bool ParseInt(std::string_view text, int* out) {
  double v = 0;
  if (!ParseDouble(text, &v) || !(v >= 0) || v > 1e9 || v != std::floor(v)) return false;
  *out = static_cast<int>(v);
  return true;
}

// Where each column the report reads is in a stats.csv row (-1: absent).
struct Columns {
  int generation = -1, behaviour = -1;
  std::array<int, kMetricCount> metric;
  std::size_t count = 0;
  std::vector<std::string> others;  // every name but generation's, in file order
};

bool ParseHeader(std::string_view line, Columns* c, base::Diagnostics* errors) {
  std::vector<Field> header = SplitCsvLine(line);
  c->metric.fill(-1);
  c->count = header.size();
  std::set<std::string_view> seen;
  for (std::size_t i = 0; i < header.size(); ++i) {
    std::string_view name = header[i].text;
    if (!seen.insert(name).second) {
      errors->push_back(base::TextError(1, header[i].column, "column '" + std::string(name) + "' appears twice"));
      return false;
    }
    if (name == "generation") c->generation = static_cast<int>(i);
    else c->others.emplace_back(name);
    if (name == "behaviour") c->behaviour = static_cast<int>(i);
    for (int m = 0; m < kMetricCount; ++m)
      if (name == MetricColumn(Metric(m)).name) c->metric[m] = static_cast<int>(i);
  }
  std::string missing = c->generation < 0 ? "generation" : "";
  for (int m = 0; m < kMetricCount; ++m)
    if (c->metric[m] < 0) missing += (missing.empty() ? "" : ", ") + std::string(MetricColumn(Metric(m)).name);
  if (missing.empty()) return true;
  errors->push_back(base::TextError(1, 1, "not a kgp stats.csv header: missing column(s) " + missing));
  return false;
}

// Row `expected` (its generation number) at line `lineNo`; every field but the generation is
// also appended to its column of `all` (NaN when it is not a number).
bool ParseRow(std::string_view line, int lineNo, const Columns& c, int expected, StatsRow* row,
              std::vector<std::vector<double>>* all, base::Diagnostics* errors) {
  std::vector<Field> f = SplitCsvLine(line);
  if (f.size() != c.count) {
    errors->push_back(base::TextError(
        lineNo, 1, "expected " + std::to_string(c.count) + " fields as in the header, found " + std::to_string(f.size())));
    return false;
  }
  const Field& g = f[static_cast<std::size_t>(c.generation)];
  if (!ParseInt(g.text, &row->generation) || row->generation != expected) {
    errors->push_back(base::TextError(lineNo, g.column, "expected generation " + std::to_string(expected) +
                                                            " (rows are consecutive generations from 0), found '" +
                                                            std::string(g.text) + "'"));
    return false;
  }
  for (std::size_t i = 0, k = 0; i < f.size(); ++i) {
    if (static_cast<int>(i) == c.generation) continue;
    double v = kNaN;
    (*all)[k++].push_back(ParseDouble(f[i].text, &v) ? v : kNaN);
  }
  for (int m = 0; m < kMetricCount; ++m) {
    const Field& v = f[static_cast<std::size_t>(c.metric[m])];
    if (!ParseDouble(v.text, &row->values[m])) {
      errors->push_back(base::TextError(lineNo, v.column, std::string(MetricColumn(Metric(m)).name) + ": '" +
                                                              std::string(v.text) + "' is not a number"));
      return false;
    }
  }
  if (c.behaviour < 0) return true;
  const Field& b = f[static_cast<std::size_t>(c.behaviour)];
  if (ParseInt(b.text, &row->behaviour) && row->behaviour <= 3) return true;
  errors->push_back(base::TextError(lineNo, b.column, "behaviour: '" + std::string(b.text) +
                                                          "' is not 0 (not classified), 1, 2 or 3"));
  return false;
}

}  // namespace

bool ParseStatsCsv(std::string_view text, RunStats* out, base::Diagnostics* errors) {
  std::vector<std::string_view> lines;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t nl = text.find('\n', start);
    std::size_t end = nl == std::string_view::npos ? text.size() : nl;
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    start = end + 1;
  }
  while (!lines.empty() && lines.back().empty()) lines.pop_back();
  if (lines.empty()) {
    errors->push_back(base::TextError(1, 1, "empty stats.csv: expected a header line"));
    return false;
  }
  Columns columns;
  if (!ParseHeader(lines[0], &columns, errors)) return false;
  RunStats stats;
  stats.hasBehaviour = columns.behaviour >= 0;
  stats.columnNames = columns.others;
  stats.columns.resize(stats.columnNames.size());
  for (std::size_t li = 1; li < lines.size(); ++li) {
    StatsRow row;
    if (!ParseRow(lines[li], static_cast<int>(li) + 1, columns, static_cast<int>(stats.rows.size()), &row,
                  &stats.columns, errors))
      return false;
    stats.rows.push_back(row);
  }
  if (stats.rows.empty()) {
    errors->push_back(base::TextError(1, 1, "stats.csv has a header but no generation rows"));
    return false;
  }
  *out = std::move(stats);
  return true;
}

bool ParseRunInfo(std::string_view experimentJson, RunInfo* out, base::Diagnostics* errors) {
  base::Json doc;
  if (!base::ParseJson(experimentJson, &doc, errors)) return false;
  if (!doc.is_object() || !doc.contains("kgp") || doc["kgp"] != "experiment/1") {
    errors->push_back(base::PathError("/kgp", "expected \"experiment/1\" (a run folder's experiment.json)"));
    return false;
  }
  auto str = [&](const base::Json& obj, const char* key, const std::string& path, std::string* to) {
    if (obj.is_object() && obj.contains(key) && obj[key].is_string()) {
      *to = obj[key].get<std::string>();
      return true;
    }
    errors->push_back(base::PathError(path, "expected a string"));
    return false;
  };
  RunInfo info;
  std::string behaviour;
  if (!str(doc, "name", "/name", &info.experiment)) return false;
  if (!doc.contains("method") || !str(doc["method"], "name", "/method/name", &info.method)) return false;
  if (!doc.contains("task") || !str(doc["task"], "behaviour", "/task/behaviour", &behaviour)) return false;
  info.task = behaviour == "none" ? info.experiment : behaviour;
  const base::Json* seed = doc.contains("seed") ? &doc["seed"] : nullptr;
  if (!seed || !seed->is_number_unsigned()) {
    errors->push_back(base::PathError("/seed", "expected a non-negative integer"));
    return false;
  }
  info.seed = seed->get<std::uint64_t>();
  const base::Json* evo = doc.contains("evolution") ? &doc["evolution"] : nullptr;
  if (!evo || !evo->is_object() || !evo->contains("generations") || !(*evo)["generations"].is_number_integer() ||
      (*evo)["generations"].get<long long>() < 1 || (*evo)["generations"].get<long long>() > 100000000) {
    errors->push_back(base::PathError("/evolution/generations", "expected a positive integer"));
    return false;
  }
  info.generations = (*evo)["generations"].get<int>();
  if (evo->contains("classify_every")) {
    const base::Json& every = (*evo)["classify_every"];
    if (!every.is_number_integer() || every.get<long long>() < 0 || every.get<long long>() > 100000000) {
      errors->push_back(base::PathError("/evolution/classify_every", "expected a non-negative integer"));
      return false;
    }
    info.classifyEvery = every.get<int>();
  }
  *out = std::move(info);
  return true;
}

bool ParseBatchSource(const base::Json& batchJson, ReportSource* out, base::Diagnostics* errors) {
  if (!batchJson.is_object()) {
    errors->push_back(base::PathError("", "expected a batch/1 object"));
    return false;
  }
  if (batchJson.contains("name") && batchJson["name"].is_string()) out->planName = batchJson["name"].get<std::string>();
  if (batchJson.contains("seeds") && batchJson["seeds"].is_number_integer()) out->seeds = batchJson["seeds"].get<int>();
  if (batchJson.contains("settings") && batchJson["settings"].is_array()) {
    for (std::size_t i = 0; i < batchJson["settings"].size(); ++i) {
      const base::Json& s = batchJson["settings"][i];
      if (!s.is_string()) {
        errors->push_back(base::PathError(base::JoinPath("/settings", i), "expected a string"));
        return false;
      }
      out->settings.push_back(s.get<std::string>());
    }
  }
  out->batch = true;
  return true;
}

// ----------------------------------------------------------------------------------------------
// [SECTION] statistics: quantiles, first occurrence, stability scores, ratings
// ----------------------------------------------------------------------------------------------

const StatsColumn& MetricColumn(Metric m) {
  static const std::array<const StatsColumn*, kMetricCount> kColumns = [] {
    std::array<const StatsColumn*, kMetricCount> columns{};
    for (int i = 0; i < kMetricCount; ++i) {
      columns[static_cast<std::size_t>(i)] = FindStatsColumn(kMetricKeys[i]);
      KGP_ASSERT(columns[static_cast<std::size_t>(i)] != nullptr);  // kMetricKeys names a statistics column
    }
    return columns;
  }();
  return *kColumns[static_cast<std::size_t>(m)];
}
const char* ScoreKey(Score s) { return kScoreKeys[static_cast<int>(s)]; }
const char* ScoreLabel(Score s) { return kScoreLabels[static_cast<int>(s)]; }

Rating PaperRating(const std::string& method, Score s) {
  const gp::MethodInfo* m = gp::FindMethod(method);
  return m ? m->paper[static_cast<int>(s)] : Rating::kUnknown;
}

int CommonClassifyEvery(const std::vector<const GroupSummary*>& groups) {
  if (groups.empty()) return -1;
  for (const GroupSummary* g : groups)
    if (g->classifyEvery != groups.front()->classifyEvery) return -1;
  return groups.front()->classifyEvery;
}

std::string ClassificationInterval(int classifyEvery) {
  if (classifyEvery < 0) return "at differing intervals";
  if (classifyEvery == 0) return "never";
  if (classifyEvery == 1) return "after every generation";
  return "after every " + std::to_string(classifyEvery) + " generations";
}

const char* RatingName(Rating r) {
  switch (r) {
    case Rating::kPoor: return "poor";
    case Rating::kAverage: return "average";
    case Rating::kExcellent: return "excellent";
    default: return "unknown";
  }
}

Rating RateRatio(double ratio) {
  if (std::isnan(ratio)) return Rating::kUnknown;
  if (ratio <= kExcellentRatio) return Rating::kExcellent;
  if (ratio >= kPoorRatio) return Rating::kPoor;
  return Rating::kAverage;
}

double Quantile(std::vector<double> values, double p) {
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  double h = p * static_cast<double>(values.size() - 1);
  auto lo = static_cast<std::size_t>(h);
  if (lo + 1 >= values.size()) return values.back();
  return values[lo] + (h - static_cast<double>(lo)) * (values[lo + 1] - values[lo]);
}

namespace {

struct MeanSd {
  double mean = kNaN, sd = kNaN;
};
// Population standard deviation; non-finite values left out.
MeanSd MeanAndSd(const std::vector<double>& values) {
  double sum = 0;
  int n = 0;
  for (double v : values)
    if (std::isfinite(v)) sum += v, ++n;
  if (n == 0) return {};
  double mean = sum / n, ss = 0;
  for (double v : values)
    if (std::isfinite(v)) ss += (v - mean) * (v - mean);
  return {mean, std::sqrt(ss / n)};
}

// SD of the generation-to-generation changes of a metric, divided by `scale`; NaN with fewer
// than two changes or a non-finite value.
double ChangeSd(const RunStats& s, Metric m, double scale) {
  if (s.rows.size() < 3 || !(scale > 0)) return kNaN;
  std::vector<double> changes;
  for (std::size_t g = 1; g < s.rows.size(); ++g) {
    double d = s.rows[g].values[static_cast<int>(m)] - s.rows[g - 1].values[static_cast<int>(m)];
    if (!std::isfinite(d)) return kNaN;
    changes.push_back(d / scale);
  }
  return MeanAndSd(changes).sd;
}

bool BehaviourKnown(const RunStats& s) {
  if (!s.hasBehaviour) return false;
  for (const StatsRow& r : s.rows)
    if (r.behaviour > 0) return true;
  return false;
}

// First generation whose champion has at least `type`; -1 when none.
int FirstGeneration(const RunStats& s, int type) {
  for (const StatsRow& r : s.rows)
    if (r.behaviour >= type) return r.generation;
  return -1;
}

FirstOccurrence Occurrence(const std::vector<const ReportRun*>& runs, int type) {
  FirstOccurrence o;
  std::vector<double> firsts;
  for (const ReportRun* r : runs) {
    if (!BehaviourKnown(r->stats)) continue;
    int g = FirstGeneration(r->stats, type);
    if (g < 0) ++o.never;
    else firsts.push_back(g);
  }
  o.reached = static_cast<int>(firsts.size());
  o.min = firsts.empty() ? kNaN : *std::min_element(firsts.begin(), firsts.end());
  o.max = firsts.empty() ? kNaN : *std::max_element(firsts.begin(), firsts.end());
  o.mean = MeanAndSd(firsts).mean;
  return o;
}

// Table 3.3's raw scores of one group (lower is better for each).
std::array<double, kScoreCount> RawScores(const std::vector<const ReportRun*>& runs) {
  std::vector<double> entropy, size, behaviour;
  for (const ReportRun* r : runs) {
    entropy.push_back(ChangeSd(r->stats, Metric::kEntropy, 1.0));
    std::vector<double> sizes;
    for (const StatsRow& row : r->stats.rows) sizes.push_back(row.values[static_cast<int>(Metric::kAvgSize)]);
    size.push_back(ChangeSd(r->stats, Metric::kAvgSize, MeanAndSd(sizes).mean));
    if (BehaviourKnown(r->stats)) {
      int g = FirstGeneration(r->stats, 3);
      behaviour.push_back(g < 0 ? static_cast<double>(r->stats.rows.size()) : g);
    }
  }
  return {MeanAndSd(entropy).mean, MeanAndSd(size).mean, MeanAndSd(behaviour).mean};
}

double RatioTo(double value, double tree) {
  if (std::isnan(value) || std::isnan(tree)) return kNaN;
  if (tree == 0) return value == 0 ? 1.0 : kInf;
  return value / tree;
}

Band MakeBand(const std::vector<const ReportRun*>& runs, Metric m, int generations) {
  Band b;
  for (int g = 0; g < generations; ++g) {
    std::vector<double> v;
    for (const ReportRun* r : runs)
      if (g < static_cast<int>(r->stats.rows.size())) {
        double x = r->stats.rows[static_cast<std::size_t>(g)].values[static_cast<int>(m)];
        if (std::isfinite(x)) v.push_back(x);
      }
    b.q1.push_back(Quantile(v, 0.25));
    b.median.push_back(Quantile(v, 0.5));
    b.q3.push_back(Quantile(v, 0.75));
  }
  return b;
}

GroupSummary Summarise(const std::vector<const ReportRun*>& runs) {
  GroupSummary s;
  s.task = runs.front()->info.task;
  s.method = runs.front()->info.method;
  s.runs = static_cast<int>(runs.size());
  s.classifyEvery = runs.front()->info.classifyEvery;
  for (const ReportRun* r : runs) {
    if (r->info.classifyEvery != s.classifyEvery) s.classifyEvery = -1;
    s.generations = std::max(s.generations, static_cast<int>(r->stats.rows.size()));
    s.seeds.push_back(r->info.seed);
    if (BehaviourKnown(r->stats)) ++s.behaviourKnown;
  }
  s.type2 = Occurrence(runs, 2);
  s.type3 = Occurrence(runs, 3);
  for (int m = 0; m < kMetricCount; ++m) {
    s.bands[m] = MakeBand(runs, static_cast<Metric>(m), s.generations);
    std::vector<double> last;
    for (const ReportRun* r : runs) last.push_back(r->stats.rows.back().values[m]);
    MeanSd ms = MeanAndSd(last);
    s.finalMean[m] = ms.mean;
    s.finalSd[m] = ms.sd;
  }
  std::array<double, kScoreCount> raw = RawScores(runs);
  for (int k = 0; k < kScoreCount; ++k) s.scores[k].value = raw[k];
  return s;
}

double Median(std::vector<double> v) { return Quantile(std::move(v), 0.5); }

}  // namespace

// ----------------------------------------------------------------------------------------------
// [SECTION] building the report
// ----------------------------------------------------------------------------------------------

namespace {

bool NameBefore(const std::string& a, int rankA, const std::string& b, int rankB) {
  return rankA != rankB ? rankA < rankB : a < b;
}

void RateAgainstTree(Report* report) {
  for (GroupSummary& g : report->groups) {
    const GroupSummary* tree = nullptr;
    for (const GroupSummary& t : report->groups)
      if (t.task == g.task && t.method == "tree") tree = &t;
    for (int k = 0; k < kScoreCount; ++k) {
      RatedScore& s = g.scores[k];
      s.ratio = tree ? RatioTo(s.value, tree->scores[k].value) : kNaN;
      s.rating = g.method == "tree" && !std::isnan(s.value) ? Rating::kAverage : RateRatio(s.ratio);
    }
  }
  for (const std::string& method : report->methods) {
    OverallRow row;
    row.method = method;
    for (int k = 0; k < kScoreCount; ++k) {
      std::vector<double> ratios;
      for (const GroupSummary& g : report->groups)
        if (g.method == method && !std::isnan(g.scores[k].ratio)) ratios.push_back(g.scores[k].ratio);
      row.ratio[k] = Median(ratios);
      row.rating[k] = RateRatio(row.ratio[k]);
    }
    report->overall.push_back(row);
  }
}

}  // namespace

Report BuildReport(std::vector<ReportRun> runs, std::vector<ReportSource> sources) {
  Report report;
  report.sources = std::move(sources);
  for (const ReportSource& s : report.sources) report.missingRuns += static_cast<int>(s.missing.size());
  // Canonical order: task, method, seed, folder (stable, so equal keys keep input order).
  std::stable_sort(runs.begin(), runs.end(), [](const ReportRun& a, const ReportRun& b) {
    if (a.info.task != b.info.task) return NameBefore(a.info.task, TaskRank(a.info.task), b.info.task, TaskRank(b.info.task));
    if (a.info.method != b.info.method)
      return NameBefore(a.info.method, MethodRank(a.info.method), b.info.method, MethodRank(b.info.method));
    if (a.info.seed != b.info.seed) return a.info.seed < b.info.seed;
    return a.folder < b.folder;
  });
  std::vector<const ReportRun*> kept;
  for (const ReportRun& r : runs) {
    if (!kept.empty() && kept.back()->info.task == r.info.task && kept.back()->info.method == r.info.method &&
        kept.back()->info.seed == r.info.seed) {
      report.notes.push_back(r.folder + " repeats the task, method and seed of " + kept.back()->folder + ": left out");
      continue;
    }
    kept.push_back(&r);
  }
  for (std::size_t i = 0; i < kept.size();) {
    std::size_t j = i;
    std::vector<const ReportRun*> group;
    while (j < kept.size() && kept[j]->info.task == kept[i]->info.task && kept[j]->info.method == kept[i]->info.method)
      group.push_back(kept[j++]);
    report.groups.push_back(Summarise(group));
    i = j;
  }
  for (const ReportRun* r : kept) {
    bool known = BehaviourKnown(r->stats);
    if (!known) ++report.behaviourUnknownRuns;
    report.runs.push_back({r->folder, r->info.task, r->info.method, r->info.seed, static_cast<int>(r->stats.rows.size()), known});
    if (std::find(report.tasks.begin(), report.tasks.end(), r->info.task) == report.tasks.end())
      report.tasks.push_back(r->info.task);
  }
  std::vector<std::string> methods;
  for (const ReportRun* r : kept)
    if (std::find(methods.begin(), methods.end(), r->info.method) == methods.end()) methods.push_back(r->info.method);
  std::stable_sort(methods.begin(), methods.end(), [](const std::string& a, const std::string& b) {
    return NameBefore(a, MethodRank(a), b, MethodRank(b));
  });
  report.methods = methods;
  RateAgainstTree(&report);
  return report;
}

// ----------------------------------------------------------------------------------------------
// [SECTION] text helpers: numbers, escaping
// ----------------------------------------------------------------------------------------------

namespace {

std::string Fixed(double v, int decimals) {
  if (std::isnan(v)) return "—";
  if (std::isinf(v)) return v > 0 ? "∞" : "−∞";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  std::string s = text;
  if (s == "-0" || s.find_first_not_of("-0.") == std::string::npos) s = s[0] == '-' ? s.substr(1) : s;
  return s;
}

// About four significant digits, fixed notation.
std::string Num(double v) {
  double a = std::fabs(v);
  return Fixed(v, a >= 1000 ? 0 : a >= 100 ? 1 : a >= 10 ? 2 : 3);
}

// SVG coordinates: one decimal.
std::string Coord(double v) { return Fixed(v, 1); }

std::string Escape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// A registered method's own colour; unregistered methods take these in order.
std::string MethodColour(const Report& report, const std::string& method) {
  static const char* const kOthers[] = {"#8c6d31", "#17a2b8", "#6c757d", "#c2185b", "#4e342e"};
  if (const gp::MethodInfo* m = gp::FindMethod(method)) return m->colour;
  int other = 0;
  for (const std::string& m : report.methods) {
    if (m == method) break;
    if (!gp::FindMethod(m)) ++other;
  }
  return kOthers[other % std::size(kOthers)];
}

}  // namespace

// ----------------------------------------------------------------------------------------------
// [SECTION] SVG charts
// ----------------------------------------------------------------------------------------------

namespace {

struct Axis {
  double lo = 0, hi = 1, step = 1;
  int decimals = 0;
};

// "Nice" ticks (1, 2 or 5 × 10^k) covering [lo, hi] with about `target` intervals; whole
// numbers only when `integer` (generations).
Axis NiceAxis(double lo, double hi, int target, bool integer = false) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0, hi = 1;
  if (hi <= lo) {
    double pad = lo == 0 ? 1 : std::fabs(lo) * 0.1;
    lo -= pad;
    hi += pad;
  }
  double raw = (hi - lo) / target;
  double magnitude = 1;
  int exponent = 0;
  while (magnitude * 10 <= raw) magnitude *= 10, ++exponent;
  while (magnitude > raw) magnitude /= 10, --exponent;
  double step = magnitude;
  for (double f : {1.0, 2.0, 5.0, 10.0})
    if (magnitude * f >= raw) {
      step = magnitude * f;
      if (f == 10.0) ++exponent;
      break;
    }
  if (integer && step < 1) step = 1, exponent = 0;
  Axis a;
  a.step = step;
  a.lo = std::floor(lo / step) * step;
  a.hi = std::ceil(hi / step) * step;
  a.decimals = exponent < 0 ? -exponent : 0;
  return a;
}

struct Plot {
  double left, top, width, height;
  Axis x, y;
  double X(double v) const { return left + (v - x.lo) / (x.hi - x.lo) * width; }
  double Y(double v) const { return top + height - (v - y.lo) / (y.hi - y.lo) * height; }
};

std::string SvgText(double x, double y, const std::string& text, const char* anchor, const char* cls = "") {
  return "<text x=\"" + Coord(x) + "\" y=\"" + Coord(y) + "\" text-anchor=\"" + anchor + "\"" +
         (cls[0] ? std::string(" class=\"") + cls + "\"" : "") + ">" + Escape(text) + "</text>";
}

std::string XAxis(const Plot& p, const char* label) {
  std::string s;
  double bottom = p.top + p.height;
  for (double v = p.x.lo; v <= p.x.hi + p.x.step * 1e-9; v += p.x.step) {
    s += "<line class=\"tick\" x1=\"" + Coord(p.X(v)) + "\" x2=\"" + Coord(p.X(v)) + "\" y1=\"" + Coord(bottom) + "\" y2=\"" +
         Coord(bottom + 4) + "\"/>";
    s += SvgText(p.X(v), bottom + 16, Fixed(v, p.x.decimals), "middle");
  }
  s += "<line class=\"axis\" x1=\"" + Coord(p.left) + "\" x2=\"" + Coord(p.left + p.width) + "\" y1=\"" + Coord(bottom) +
       "\" y2=\"" + Coord(bottom) + "\"/>";
  s += SvgText(p.left + p.width / 2, bottom + 32, label, "middle", "label");
  return s;
}

std::string YAxis(const Plot& p) {
  std::string s;
  for (double v = p.y.lo; v <= p.y.hi + p.y.step * 1e-9; v += p.y.step) {
    s += "<line class=\"grid\" x1=\"" + Coord(p.left) + "\" x2=\"" + Coord(p.left + p.width) + "\" y1=\"" + Coord(p.Y(v)) +
         "\" y2=\"" + Coord(p.Y(v)) + "\"/>";
    s += SvgText(p.left - 6, p.Y(v) + 4, Fixed(v, p.y.decimals), "end");
  }
  s += "<line class=\"axis\" x1=\"" + Coord(p.left) + "\" x2=\"" + Coord(p.left) + "\" y1=\"" + Coord(p.top) + "\" y2=\"" +
       Coord(p.top + p.height) + "\"/>";
  return s;
}

std::vector<const GroupSummary*> GroupsOf(const Report& report, const std::string& task) {
  std::vector<const GroupSummary*> out;
  for (const GroupSummary& g : report.groups)
    if (g.task == task) out.push_back(&g);
  return out;
}

// Fig. 3.3/3.5/3.7: per method a Type 2 and a Type 3 row, min–max bar and mean diamond.
std::string FirstOccurrenceChart(const Report& report, const std::string& task) {
  std::vector<const GroupSummary*> groups = GroupsOf(report, task);
  int generations = 1;
  for (const GroupSummary* g : groups) generations = std::max(generations, g->generations);
  const double rowH = 22, top = 12;
  Plot p{150, top, 520, rowH * 2 * static_cast<double>(groups.size()), NiceAxis(0, std::max(1, generations - 1), 8, true), {}};
  const double width = 900, height = top + p.height + 44;
  std::string s = "<svg class=\"chart\" viewBox=\"0 0 " + Coord(width) + " " + Coord(height) + "\" width=\"" + Coord(width) +
                  "\" role=\"img\" aria-label=\"first generation of Type 2 and Type 3 behaviour\">";
  for (double v = p.x.lo; v <= p.x.hi + p.x.step * 1e-9; v += p.x.step)
    s += "<line class=\"grid\" x1=\"" + Coord(p.X(v)) + "\" x2=\"" + Coord(p.X(v)) + "\" y1=\"" + Coord(p.top) + "\" y2=\"" +
         Coord(p.top + p.height) + "\"/>";
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const GroupSummary& g = *groups[i];
    std::string colour = MethodColour(report, g.method);
    for (int t = 0; t < 2; ++t) {
      const FirstOccurrence& o = t == 0 ? g.type2 : g.type3;
      double y = p.top + rowH * static_cast<double>(2 * i + t) + rowH / 2;
      if (t == 1 && i + 1 < groups.size())
        s += "<line class=\"sep\" x1=\"0\" x2=\"" + Coord(width) + "\" y1=\"" + Coord(y + rowH / 2) + "\" y2=\"" +
             Coord(y + rowH / 2) + "\"/>";
      s += SvgText(p.left - 8, y + 4, MethodTitle(g.method) + " · Type " + std::to_string(t + 2), "end");
      std::string note;
      if (g.behaviourKnown == 0) {
        note = "behaviour unknown";
      } else {
        note = std::to_string(o.reached) + " of " + std::to_string(g.behaviourKnown) + " seeds";
        if (o.never > 0) note += ", " + std::to_string(o.never) + " never";
      }
      if (o.reached > 0) {
        double x0 = p.X(o.min), x1 = std::max(p.X(o.max), x0 + 3);
        s += "<rect x=\"" + Coord(x0) + "\" y=\"" + Coord(y - 5) + "\" width=\"" + Coord(x1 - x0) +
             "\" height=\"10\" rx=\"2\" fill=\"" + colour + "\" fill-opacity=\"" + (t == 0 ? "0.45" : "1") + "\"/>";
        double xm = p.X(o.mean);
        // Filled with the method's colour, so a bar of zero width (min = max) still shows whose it is.
        s += "<polygon class=\"mean\" fill=\"" + colour + "\" points=\"" + Coord(xm) + "," + Coord(y - 7) + " " + Coord(xm + 6) +
             "," + Coord(y) + " " + Coord(xm) + "," + Coord(y + 7) + " " + Coord(xm - 6) + "," + Coord(y) + "\"/>";
        note = "mean " + Fixed(o.mean, 1) + " · " + note;
      }
      s += SvgText(p.left + p.width + 12, y + 4, note, "start", o.reached > 0 ? "" : "muted");
    }
  }
  s += XAxis(p, "generation of the first champion of that type (bar: min–max over the seeds that reached it; ◆ mean)");
  return s + "</svg>";
}

// Figs 3.9–3.13: per method a median line over a lighter interquartile band.
std::string BandChart(const Report& report, const std::string& task, Metric metric) {
  std::vector<const GroupSummary*> groups = GroupsOf(report, task);
  const int m = static_cast<int>(metric);
  const std::string label = MetricColumn(metric).title;
  int generations = 1;
  double lo = kInf, hi = -kInf;
  for (const GroupSummary* g : groups) {
    generations = std::max(generations, g->generations);
    for (const std::vector<double>* v : {&g->bands[m].q1, &g->bands[m].q3})
      for (double x : *v)
        if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  }
  Plot p{64, 30, 360, 190, NiceAxis(0, std::max(1, generations - 1), 6, true), NiceAxis(lo, hi, 5)};
  std::string s = "<svg class=\"chart\" viewBox=\"0 0 440 264\" role=\"img\" aria-label=\"" + label +
                  " per generation\">";
  s += SvgText(p.left, 18, label + " (median, interquartile band)", "start", "title");
  s += YAxis(p);
  // Very long runs: at most ~500 points per line.
  const int stride = generations > 500 ? (generations + 499) / 500 : 1;
  for (const GroupSummary* g : groups) {
    const Band& b = g->bands[m];
    std::string colour = MethodColour(report, g->method), upper, lower, line;
    for (int i = 0; i < g->generations; ++i) {
      if (i % stride != 0 && i != g->generations - 1) continue;
      auto u = static_cast<std::size_t>(i);
      if (!std::isfinite(b.median[u])) continue;
      line += Coord(p.X(i)) + "," + Coord(p.Y(b.median[u])) + " ";
      upper += Coord(p.X(i)) + "," + Coord(p.Y(b.q3[u])) + " ";
      lower = Coord(p.X(i)) + "," + Coord(p.Y(b.q1[u])) + " " + lower;
    }
    if (line.empty()) continue;
    s += "<polygon points=\"" + upper + lower + "\" fill=\"" + colour + "\" fill-opacity=\"0.16\" stroke=\"none\"/>";
    s += "<polyline points=\"" + line + "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"2\"/>";
  }
  s += XAxis(p, "generation");
  return s + "</svg>";
}

}  // namespace

// ----------------------------------------------------------------------------------------------
// [SECTION] HTML page
// ----------------------------------------------------------------------------------------------

namespace {

const char kCss[] = R"(body{font:14px/1.45 system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;color:#222;margin:0;background:#fafafa}
main{max-width:1240px;margin:0 auto;padding:16px 28px 48px;background:#fff}
h1{font-size:24px;margin:8px 0 4px}h2{font-size:20px;margin:32px 0 8px;border-bottom:2px solid #ddd;padding-bottom:4px}
h3{font-size:16px;margin:20px 0 6px}p.lead{color:#555;margin-top:0}
table{border-collapse:collapse;margin:8px 0 12px;font-size:13px}th,td{border:1px solid #ddd;padding:4px 8px;text-align:right}
th{background:#f2f2f2}td.l,th.l{text-align:left}
td.excellent{background:#d9f2dc}td.poor{background:#f9d9d9}td.average{background:#f1f1f1}td.unknown{color:#999}
.note{background:#fff8e1;border-left:4px solid #f0b429;padding:6px 10px;margin:10px 0}
.legend span{display:inline-block;margin-right:16px}.legend i{display:inline-block;width:22px;height:4px;vertical-align:middle;margin-right:6px}
.charts{display:grid;grid-template-columns:repeat(auto-fill,minmax(380px,1fr));gap:8px 16px}
svg.chart{max-width:100%;height:auto;font-size:11px;font-family:inherit}
svg .grid{stroke:#e6e6e6}svg .axis,svg .tick{stroke:#555}svg .sep{stroke:#eee}
svg .label{fill:#444}svg .title{font-size:13px;font-weight:600}svg .muted{fill:#999}
svg .mean{stroke:#222;stroke-width:1.5}
dl.defs dt{font-weight:600;margin-top:8px}dl.defs dd{margin-left:18px}
small,.sd{color:#777}code{background:#f3f3f3;padding:0 3px}
)";

std::string Legend(const Report& report, const std::vector<const GroupSummary*>& groups) {
  std::string s = "<p class=\"legend\">";
  for (const GroupSummary* g : groups)
    s += "<span><i style=\"background:" + MethodColour(report, g->method) + "\"></i>" + Escape(MethodTitle(g->method)) + "</span>";
  return s + "</p>";
}

std::string RatingCell(Rating r, double ratio, bool showRatio) {
  std::string s = std::string("<td class=\"l ") + RatingName(r) + "\">" + RatingName(r);
  if (showRatio && !std::isnan(ratio)) s += " <small>×" + Fixed(ratio, 2) + "</small>";
  return s + "</td>";
}

std::string OverallTable(const Report& report) {
  std::string s = "<table><tr><th class=\"l\">method</th>";
  for (int k = 0; k < kScoreCount; ++k) s += std::string("<th class=\"l\">") + kScoreLabels[k] + "</th>";
  for (int k = 0; k < kScoreCount; ++k) s += std::string("<th class=\"l\">paper: ") + kScoreLabels[k] + "</th>";
  s += "</tr>";
  for (const OverallRow& row : report.overall) {
    s += "<tr><td class=\"l\">" + Escape(MethodTitle(row.method)) + "</td>";
    for (int k = 0; k < kScoreCount; ++k) s += RatingCell(row.rating[k], row.ratio[k], true);
    const bool known = gp::FindMethod(row.method) != nullptr;
    for (int k = 0; k < kScoreCount; ++k)
      s += known ? RatingCell(PaperRating(row.method, Score(k)), kNaN, false) : "<td class=\"l unknown\">—</td>";
    s += "</tr>";
  }
  return s + "</table>";
}

std::string PerTaskScoreTable(const Report& report) {
  std::string s = "<table><tr><th class=\"l\">task</th><th class=\"l\">method</th><th>runs</th>";
  for (int k = 0; k < kScoreCount; ++k) s += std::string("<th>") + kScoreLabels[k] + "</th><th class=\"l\">rating</th>";
  s += "</tr>";
  for (const GroupSummary& g : report.groups) {
    s += "<tr><td class=\"l\">" + Escape(TaskTitle(g.task)) + "</td><td class=\"l\">" + Escape(MethodTitle(g.method)) +
         "</td><td>" + std::to_string(g.runs) + "</td>";
    for (int k = 0; k < kScoreCount; ++k)
      s += "<td>" + (k == 2 ? Fixed(g.scores[k].value, 1) : Num(g.scores[k].value)) + "</td>" +
           RatingCell(g.scores[k].rating, g.scores[k].ratio, g.method != "tree");
    s += "</tr>";
  }
  return s + "</table>";
}

std::string OccurrenceTable(const std::vector<const GroupSummary*>& groups) {
  std::string s = "<table><tr><th class=\"l\">method</th><th>runs</th><th>behaviour known</th>";
  for (int t = 2; t <= 3; ++t)
    for (const char* c : {"reached", "never", "min", "mean", "max"})
      s += "<th>Type " + std::to_string(t) + " " + c + "</th>";
  s += "</tr>";
  for (const GroupSummary* g : groups) {
    s += "<tr><td class=\"l\">" + Escape(MethodTitle(g->method)) + "</td><td>" + std::to_string(g->runs) + "</td><td>" +
         std::to_string(g->behaviourKnown) + "</td>";
    for (const FirstOccurrence* o : {&g->type2, &g->type3}) {
      bool known = g->behaviourKnown > 0;
      s += "<td>" + (known ? std::to_string(o->reached) : "—") + "</td><td>" + (known ? std::to_string(o->never) : "—") +
           "</td><td>" + Fixed(o->min, 0) + "</td><td>" + Fixed(o->mean, 1) + "</td><td>" + Fixed(o->max, 0) + "</td>";
    }
    s += "</tr>";
  }
  return s + "</table>";
}

std::string FinalTable(const std::vector<const GroupSummary*>& groups) {
  std::string s = "<table><tr><th class=\"l\">method</th><th>runs</th><th>generations</th>";
  for (int m = 0; m < kMetricCount; ++m) s += std::string("<th>") + MetricColumn(Metric(m)).title + "</th>";
  s += "</tr>";
  for (const GroupSummary* g : groups) {
    s += "<tr><td class=\"l\">" + Escape(MethodTitle(g->method)) + "</td><td>" + std::to_string(g->runs) + "</td><td>" +
         std::to_string(g->generations) + "</td>";
    for (int m = 0; m < kMetricCount; ++m)
      s += "<td>" + Num(g->finalMean[m]) + " <span class=\"sd\">± " + Num(g->finalSd[m]) + "</span></td>";
    s += "</tr>";
  }
  return s + "</table>";
}

// How often the task's champions were classified, which bounds how exactly a first generation is known.
std::string ClassificationNote(const std::vector<const GroupSummary*>& groups) {
  const int every = CommonClassifyEvery(groups);
  bool perMethod = false;  // the methods' runs were classified at different intervals
  for (const GroupSummary* g : groups) perMethod = perMethod || g->classifyEvery != every;
  std::string when;
  if (!perMethod) {
    when = ClassificationInterval(every);
  } else {
    for (const GroupSummary* g : groups)
      when += (when.empty() ? "" : "; ") + MethodTitle(g->method) + " " + ClassificationInterval(g->classifyEvery);
  }
  return "Champions were classified " + Escape(when) +
         " (<code>evolution.classify_every</code>), so a first generation is known to within that interval.";
}

std::string TaskSection(const Report& report, const std::string& task) {
  std::vector<const GroupSummary*> groups = GroupsOf(report, task);
  std::string s = "<section id=\"task-" + Escape(task) + "\"><h2>" + Escape(TaskTitle(task)) + "</h2>";
  s += Legend(report, groups);
  s += "<h3>First Type 2 and Type 3 behaviour (as the paper's Figs 3.3, 3.5, 3.7)</h3>";
  s += "<p>" + ClassificationNote(groups) + "</p>";
  s += FirstOccurrenceChart(report, task);
  s += OccurrenceTable(groups);
  s += "<h3>Entropy, size and complexity per generation (as Figs 3.9–3.13), over seeds</h3><div class=\"charts\">";
  for (Metric m : {Metric::kEntropy, Metric::kAvgSize, Metric::kAvgSc, Metric::kAvgEc, Metric::kBestFitness})
    s += "<div>" + BandChart(report, task, m) + "</div>";
  s += "</div><h3>Final generation: mean ± standard deviation over runs</h3>";
  s += FinalTable(groups);
  return s + "</section>";
}

std::string Definitions() {
  return "<dl class=\"defs\">"
         "<dt>Type 2 / Type 3, first occurrence</dt><dd>Each run's stats.csv <code>behaviour</code> column holds the type "
         "(1, 2, 3) of the generation's champion on the experiment's test worlds, or 0 where it was not classified. A "
         "run's first Type 2 is the first generation with type ≥ 2, its first Type 3 the first with type 3. A run's "
         "behaviour is <em>known</em> when the column exists and some row is classified; min, mean and max are over the "
         "seeds that reached the type, and the seeds that never did are counted.</dd>"
         "<dt>Bands</dt><dd>Per generation, over the group's seeds: the median (line) and the first and third quartiles "
         "(band), each by linear interpolation between order statistics (quantile p at position p·(n−1) of the sorted "
         "values).</dd>"
         "<dt>Entropy stability</dt><dd>For each run the standard deviation (dividing by the count) of the "
         "generation-to-generation changes of population entropy, E<sub>g</sub> − E<sub>g−1</sub>; the score is its mean "
         "over seeds. Gradual change gives a low score, abrupt drops and jumps a high one. Lower is better.</dd>"
         "<dt>Size stability</dt><dd>The same for average size, each change divided by the run's mean average size (sizes "
         "count nodes or instructions, so the score is scale-free). Lower is better.</dd>"
         "<dt>Behavioural performance</dt><dd>The mean over seeds with known behaviour of the first Type 3 generation, "
         "a run that never reached Type 3 counting as its number of generations G (one past its last generation). Lower "
         "is better.</dd>"
         "<dt>Ratings</dt><dd>Per task, each score is divided by tree GP's on that task (tree GP is <em>average</em> by "
         "definition, as in the paper): a ratio ≤ 0.8 is <em>excellent</em>, ≥ 1.25 is <em>poor</em>, in between "
         "<em>average</em> (within a factor 1.25 of tree GP either way). When tree GP's score is 0 the ratio is 1 for a "
         "score of 0 and ∞ otherwise. The table over all tasks rates the median over tasks of a method's ratios. "
         "Without tree GP runs on a task there is no rating there (unknown).</dd></dl>";
}

std::string RunsSection(const Report& report, std::string_view version) {
  std::string s = "<section id=\"runs\"><h2>Runs and settings</h2><table>";
  if (!version.empty()) s += "<tr><th class=\"l\">KheperaGP</th><td class=\"l\">" + Escape(version) + "</td></tr>";
  for (const ReportSource& src : report.sources) {
    s += "<tr><th class=\"l\">" + std::string(src.batch ? "batch folder" : "run folder") + "</th><td class=\"l\"><code>" +
         Escape(src.path) + "</code>";
    if (src.batch) {
      s += ": plan <b>" + Escape(src.planName) + "</b>, " + std::to_string(src.seeds) + " seeds, " +
           std::to_string(src.listedRuns) + " runs listed, " + std::to_string(src.missing.size()) + " missing";
      s += "<br>settings: ";
      if (src.settings.empty()) s += "none";
      for (std::size_t i = 0; i < src.settings.size(); ++i) s += (i ? ", " : "") + ("<code>" + Escape(src.settings[i]) + "</code>");
    }
    s += "</td></tr>";
  }
  s += "</table>";
  std::vector<std::string> missing;
  for (const ReportSource& src : report.sources)
    for (const std::string& m : src.missing) missing.push_back(src.path + "/" + m);
  if (!missing.empty()) {
    s += "<div class=\"note\"><b>" + std::to_string(missing.size()) + " missing or unfinished runs</b> (left out):<br>";
    for (const std::string& m : missing) s += Escape(m) + "<br>";
    s += "</div>";
  }
  for (const std::string& n : report.notes) s += "<div class=\"note\">" + Escape(n) + "</div>";
  s += "<details><summary>" + std::to_string(report.runs.size()) +
       " runs in this report</summary><table><tr><th class=\"l\">folder</th><th class=\"l\">task</th><th class=\"l\">method"
       "</th><th>seed</th><th>generations</th><th class=\"l\">behaviour</th></tr>";
  for (const RunLine& r : report.runs)
    s += "<tr><td class=\"l\">" + Escape(r.folder) + "</td><td class=\"l\">" + Escape(r.task) + "</td><td class=\"l\">" +
         Escape(r.method) + "</td><td>" + std::to_string(r.seed) + "</td><td>" + std::to_string(r.generations) +
         "</td><td class=\"l\">" + (r.behaviourKnown ? "known" : "unknown") + "</td></tr>";
  return s + "</table></details></section>";
}

std::string Title(const Report& report) {
  std::string names;
  for (const ReportSource& src : report.sources) {
    std::string n = src.batch && !src.planName.empty() ? src.planName : src.path;
    if (names.find(n) == std::string::npos) names += (names.empty() ? "" : ", ") + n;
  }
  return "KheperaGP study report: " + names;
}

}  // namespace

std::string ReportHtml(const Report& report, std::string_view version) {
  std::string title = Title(report);
  std::string s = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + Escape(title) +
                  "</title>\n<style>\n" + kCss + "</style></head>\n<body><main>\n<h1>" + Escape(title) + "</h1>\n";
  std::string methods;
  for (const std::string& m : report.methods) methods += (methods.empty() ? "" : ", ") + MethodTitle(m);
  s += "<p class=\"lead\">" + std::to_string(report.runs.size()) + " runs (" + std::to_string(report.missingRuns) +
       " missing) · " + std::to_string(report.tasks.size()) + " task(s) · methods: " + Escape(methods) + "</p>\n";
  if (report.behaviourUnknownRuns > 0)
    s += "<div class=\"note\"><b>Behaviour unknown for " + std::to_string(report.behaviourUnknownRuns) + " of " +
         std::to_string(report.runs.size()) + " runs</b>: their stats.csv has no <code>behaviour</code> column (or no "
         "classified generation). They are left out of the first-occurrence charts and of behavioural performance.</div>\n";
  s += "<nav>Tasks: ";
  for (const std::string& t : report.tasks) s += "<a href=\"#task-" + Escape(t) + "\">" + Escape(TaskTitle(t)) + "</a> · ";
  s += "<a href=\"#table33\">Table 3.3</a> · <a href=\"#runs\">runs</a></nav>\n";
  s += "<section id=\"table33\"><h2>Table 3.3, recomputed</h2><p>Each method against tree GP (ratio of scores in "
       "small print; lower scores are better), next to the paper's ratings. Definitions below.</p>\n";
  s += OverallTable(report) + "\n<h3>Per task</h3>\n" + PerTaskScoreTable(report) + "\n" + Definitions() + "</section>\n";
  for (const std::string& t : report.tasks) s += TaskSection(report, t) + "\n";
  s += RunsSection(report, version) + "\n</main></body></html>\n";
  return s;
}

}  // namespace kgp::exp
