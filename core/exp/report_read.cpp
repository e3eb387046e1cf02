// Reading a run's and a batch's files for the report: stats.csv (columns found by header name),
// experiment.json and batch.json. Errors are located by line and column or by JSON path; no
// reader throws on malformed input.
#include <cmath>
#include <cstdlib>
#include <set>

#include "core/exp/detail/report_text.h"
#include "core/exp/experiment.h"
#include "core/exp/report.h"

namespace kgp::exp {

using detail::kNaN;

namespace {

// Bounds the report accepts (experiment/1 and batch/1 check their own, tighter ones).
constexpr int kMaxReportGenerations = 100000000;
constexpr int kMaxSeeds = 100000;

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

// [SECTION] JSON ----------------------------------------------------------------------------------
// Every access checks the type first, so malformed files give located errors, never exceptions.

using Keys = std::initializer_list<const char*>;

// The value at `keys` below `doc` (each level an object), or nullptr.
const base::Json* At(const base::Json& doc, Keys keys) {
  const base::Json* v = &doc;
  for (const char* key : keys) {
    if (!v->is_object()) return nullptr;
    auto it = v->find(key);
    if (it == v->end()) return nullptr;
    v = &*it;
  }
  return v;
}

bool Fail(Keys keys, const std::string& message, base::Diagnostics* errors) {
  std::string path;
  for (const char* key : keys) path = base::JoinPath(path, key);
  errors->push_back(base::PathError(path, message));
  return false;
}

// The string at `keys` (required).
bool ReadString(const base::Json& doc, Keys keys, std::string* out, base::Diagnostics* errors) {
  const base::Json* v = At(doc, keys);
  if (!v || !v->is_string()) return Fail(keys, "expected a string", errors);
  *out = v->get<std::string>();
  return true;
}

// The integer in [min, max] (0 <= min <= max) at `keys`; when absent, *out keeps its value
// unless `required`. (An unsigned value past INT64_MAX reads as negative, below min.)
bool ReadInteger(const base::Json& doc, Keys keys, bool required, int min, int max, int* out,
                 base::Diagnostics* errors) {
  const base::Json* v = At(doc, keys);
  if (!v && !required) return true;
  if (!v || !v->is_number_integer() || v->get<std::int64_t>() < min || v->get<std::int64_t>() > max)
    return Fail(keys, "expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]", errors);
  *out = static_cast<int>(v->get<std::int64_t>());
  return true;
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
  const base::Json* kind = At(doc, {"kgp"});
  if (!kind || *kind != "experiment/1")
    return Fail({"kgp"}, "expected \"experiment/1\" (a run folder's experiment.json)", errors);
  RunInfo info;
  std::string behaviour;
  if (!ReadString(doc, {"name"}, &info.experiment, errors) || !ReadString(doc, {"method", "name"}, &info.method, errors) ||
      !ReadString(doc, {"task", "behaviour"}, &behaviour, errors))
    return false;
  info.task = behaviour == "none" ? info.experiment : behaviour;
  const base::Json* seed = At(doc, {"seed"});
  if (!seed || !seed->is_number_unsigned()) return Fail({"seed"}, "expected a non-negative integer", errors);
  info.seed = seed->get<std::uint64_t>();
  if (!ReadInteger(doc, {"evolution", "generations"}, true, 1, kMaxReportGenerations, &info.generations, errors) ||
      !ReadInteger(doc, {"evolution", "classify_every"}, false, 0, kMaxReportGenerations, &info.classifyEvery, errors))
    return false;
  info.regime = RegimeOf(doc);
  *out = std::move(info);
  return true;
}

bool ParseBatchSource(const base::Json& batchJson, ReportSource* out, base::Diagnostics* errors) {
  if (!batchJson.is_object()) return Fail({}, "expected a batch/1 object", errors);
  ReportSource source = *out;
  if (At(batchJson, {"name"}) && !ReadString(batchJson, {"name"}, &source.planName, errors)) return false;
  if (!ReadInteger(batchJson, {"seeds"}, false, 1, kMaxSeeds, &source.seeds, errors)) return false;
  if (const base::Json* settings = At(batchJson, {"settings"})) {
    if (!settings->is_array()) return Fail({"settings"}, "expected an array of strings", errors);
    for (std::size_t i = 0; i < settings->size(); ++i) {
      const base::Json& s = (*settings)[i];
      if (!s.is_string()) {
        errors->push_back(base::PathError(base::JoinPath("/settings", i), "expected a string"));
        return false;
      }
      source.settings.push_back(s.get<std::string>());
    }
  }
  source.batch = true;
  *out = std::move(source);
  return true;
}

}  // namespace kgp::exp
