#include "core/exp/batch.h"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <set>

#include "core/base/rng.h"
#include "core/base/utf8.h"
#include "core/exp/experiment.h"
#include "core/gp/registry.h"

namespace kgp::exp {
namespace {

constexpr std::uint64_t kSeedMask = (std::uint64_t{1} << 53) - 1;
constexpr int kMaxSeeds = 100000;
constexpr std::size_t kMaxPlanRuns = 100000;  // runs a plan expands to (each gets a folder)
constexpr std::size_t kMaxKeyLength = 100;    // a run key is a folder name: well inside NAME_MAX (255)

bool IsMethod(const std::string& name) {
  std::vector<std::string> names = gp::MethodNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

// "tree, linear, adf, ma or arl".
std::string MethodList() {
  std::vector<std::string> names = gp::MethodNames();
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return out;
}

// Keys become folder names and Slurm-friendly command arguments: keep them plain.
bool IsPlainName(const std::string& name) {
  if (name.empty() || name[0] == '.' || name[0] == '-') return false;
  for (char c : name) {
    bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
              c == '.';
    if (!ok) return false;
  }
  return true;
}

// A list of strings at `key`; false (with an error) on anything else.
bool StringList(base::ObjectReader& r, std::string_view key, std::vector<std::string>* out) {
  const base::Json* v = r.Get(key);
  if (!v) return true;
  if (!v->is_array()) {
    r.Error(key, "expected an array of strings, found " + std::string(base::JsonTypeName(*v)));
    return false;
  }
  out->clear();
  for (std::size_t i = 0; i < v->size(); ++i) {
    if (!(*v)[i].is_string()) {
      r.Errors()->push_back(base::PathError(base::JoinPath(r.PathOf(key), i),
                                            "expected a string, found " + std::string(base::JsonTypeName((*v)[i]))));
      return false;
    }
    out->push_back((*v)[i].get<std::string>());
  }
  return true;
}

}  // namespace

std::string SeedGroupOf(const std::string& key) {
  for (const std::string& m : gp::MethodNames()) {
    if (key.size() <= m.size() + 1) continue;
    std::size_t at = key.size() - m.size() - 1;
    if ((key[at] == '_' || key[at] == '-') && key.compare(at + 1, std::string::npos, m) == 0) return key.substr(0, at);
  }
  return key;
}

namespace {

// The key of an experiment file run with `method` ("" = as written).
std::string KeyOf(const std::string& file, const std::string& method) {
  return method.empty() ? FileStem(file) : FileStem(file) + "-" + method;
}

// One (key, file, method) per cell of the plan, in canonical order.
struct Cell {
  std::string key, file, method, group, path;  // path: the plan key it comes from (for messages)
};

std::vector<Cell> Cells(const StudyPlan& plan) {
  std::vector<Cell> cells;
  if (!plan.tasks.empty()) {
    std::string folder = JoinFilePath(ParentFolder(plan.file), plan.experimentFolder);
    for (std::size_t t = 0; t < plan.tasks.size(); ++t)
      for (const std::string& m : plan.methods)
        cells.push_back({plan.tasks[t] + "_" + m, JoinFilePath(folder, plan.tasks[t] + "_" + m + ".json"), "",
                         plan.tasks[t], base::JoinPath("/tasks", t)});
    return cells;
  }
  for (std::size_t e = 0; e < plan.experiments.size(); ++e) {
    std::string file = JoinFilePath(ParentFolder(plan.file), plan.experiments[e]);
    std::string path = base::JoinPath("/experiments", e);
    std::string group = SeedGroupOf(FileStem(file));
    if (plan.methods.empty()) cells.push_back({KeyOf(file, ""), file, "", group, path});
    for (const std::string& m : plan.methods) cells.push_back({KeyOf(file, m), file, m, group, path});
  }
  return cells;
}

}  // namespace

bool ParseStudyPlan(std::string_view text, const std::string& file, StudyPlan* out, base::Diagnostics* errors) {
  base::Json doc;
  if (!base::ParseJson(text, &doc, errors)) return false;
  std::size_t first = errors->size();
  StudyPlan plan;
  plan.file = file;
  {
    base::ObjectReader r(doc, "", errors);
    if (!r.Ok()) return false;
    std::string kind;
    if (r.Require("kgp") && r.String("kgp", &kind) && kind != kStudyKind)
      r.Error("kgp", "expected \"" + std::string(kStudyKind) + "\", found \"" + kind + "\"");
    r.String("name", &plan.name);
    StringList(r, "experiments", &plan.experiments);
    StringList(r, "tasks", &plan.tasks);
    StringList(r, "methods", &plan.methods);
    r.String("experiment_folder", &plan.experimentFolder);
    r.Int("seeds", &plan.seeds, 1, kMaxSeeds);
    r.UInt64("seed", &plan.seed);
    StringList(r, "settings", &plan.settings);
    plan.ownSettings = plan.settings.size();
  }
  if (base::HasErrorsSince(*errors, first)) return false;
  if (!plan.tasks.empty() && !doc.contains("methods")) plan.methods = gp::MethodNames();  // all five by default
  if (!ValidatePlan(plan, errors)) return false;
  *out = std::move(plan);
  return true;
}

bool ValidatePlan(const StudyPlan& plan, base::Diagnostics* errors) {
  std::size_t first = errors->size();
  auto fail = [&](std::string path, std::string message) { errors->push_back(base::PathError(std::move(path), std::move(message))); };
  if (plan.experiments.empty() == plan.tasks.empty())
    fail("/", "expected either \"experiments\" (files) or \"tasks\" (with \"methods\"), not both or neither");
  if (!plan.tasks.empty() && plan.methods.empty()) fail("/methods", "\"tasks\" needs at least one method");
  for (std::size_t i = 0; i < plan.methods.size(); ++i)
    if (!IsMethod(plan.methods[i]))
      fail(base::JoinPath("/methods", i), "unknown method '" + plan.methods[i] + "' (expected " + MethodList() + ")");
  for (std::size_t i = 0; i < plan.tasks.size(); ++i)
    if (!IsPlainName(plan.tasks[i]))
      fail(base::JoinPath("/tasks", i), "task '" + plan.tasks[i] + "' must be letters, digits, '_', '-' or '.'");
  if (plan.seeds < 1 || plan.seeds > kMaxSeeds) fail("/seeds", "expected an integer in [1, 100000]");
  for (std::size_t i = 0; i < plan.settings.size(); ++i) {
    std::string problem;
    if (!CheckSetting(plan.settings[i], &problem))
      fail(base::JoinPath("/settings", i), problem + ", found '" + base::EscapeNonUtf8(plan.settings[i]) + "'");
  }
  if (base::HasErrorsSince(*errors, first)) return false;
  const std::size_t methods = std::max<std::size_t>(plan.methods.size(), 1);
  const std::size_t cellCount = (plan.tasks.empty() ? plan.experiments.size() : plan.tasks.size()) * methods;
  if (cellCount > kMaxPlanRuns / static_cast<std::size_t>(plan.seeds)) {
    fail("/seeds", std::to_string(cellCount) + " experiment and method pairs x " + std::to_string(plan.seeds) +
                       " seeds: a plan holds at most " + std::to_string(kMaxPlanRuns) + " runs");
    return false;
  }
  std::vector<Cell> cells = Cells(plan);
  std::set<std::string> seen;
  for (const Cell& cell : cells) {
    if (!IsPlainName(cell.key)) {
      fail(cell.path, "run key '" + cell.key + "' (from the file name) must be letters, digits, '_', '-' or '.'");
    } else if (cell.key.size() > kMaxKeyLength) {
      fail(cell.path, "run key '" + cell.key.substr(0, 20) + "...' is " + std::to_string(cell.key.size()) +
                          " characters long; a run folder's name holds at most " + std::to_string(kMaxKeyLength));
    } else if (!seen.insert(cell.key).second) {
      fail(cell.path, "run key '" + cell.key + "' is used twice (same file name or method listed twice)");
    }
  }
  return !base::HasErrorsSince(*errors, first);
}

namespace {

// The index of the last of `settings` that wrote the value at JSON path `path` or one of its
// parents; -1 if none did.
int SettingWriting(const std::vector<std::string>& settings, const std::string& path) {
  for (std::size_t i = settings.size(); i-- > 0;) {
    const std::string written = SettingPath(settings[i]);
    if (!written.empty() && (path == written || path.compare(0, written.size() + 1, written + "/") == 0))
      return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

void AddressSettingErrors(const StudyPlan& plan, const BatchRun& run, base::Diagnostics* diagnostics) {
  if (plan.file.empty()) return;
  for (base::Diagnostic& d : *diagnostics) {
    if (!d.file.empty() || d.path.empty()) continue;
    const int i = SettingWriting(run.settings, d.path);
    if (i < 0 || static_cast<std::size_t>(i) >= plan.ownSettings) continue;
    if (d.path != SettingPath(run.settings[static_cast<std::size_t>(i)])) d.message = d.path + ": " + d.message;
    d.path = base::JoinPath("/settings", static_cast<std::size_t>(i));
    d.file = plan.file;
  }
}

std::uint64_t RunSeed(std::uint64_t baseSeed, std::string_view seedGroup, int seedIndex) {
  std::string purpose = "batch/" + std::string(seedGroup) + "/seed-" + std::to_string(seedIndex);
  return base::DeriveSeed(baseSeed, purpose) & kSeedMask;
}

std::vector<BatchRun> ExpandPlan(const StudyPlan& plan) {
  std::vector<BatchRun> runs;
  for (const Cell& cell : Cells(plan)) {
    for (int k = 0; k < plan.seeds; ++k) {
      BatchRun r;
      r.index = static_cast<int>(runs.size());
      r.key = cell.key;
      r.folder = cell.key + "/seed-" + std::to_string(k);
      r.experimentFile = cell.file;
      r.planPath = cell.path;
      r.method = cell.method;
      r.seedGroup = cell.group;
      r.seedIndex = k;
      r.seed = RunSeed(plan.seed, cell.group, k);
      r.settings = plan.settings;
      if (!r.method.empty()) r.settings.push_back("method.name=" + r.method);
      r.settings.push_back("seed=" + std::to_string(r.seed));
      runs.push_back(std::move(r));
    }
  }
  return runs;
}

namespace {

bool ParseCount(std::string_view text, long long* out) {
  if (text.empty() || text.size() > 9) return false;
  long long v = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + (c - '0');
  }
  *out = v;
  return true;
}

}  // namespace

bool ParseShard(std::string_view text, Shard* out, std::string* error) {
  std::size_t slash = text.find('/');
  long long i = 0, n = 0;
  if (slash == std::string_view::npos || !ParseCount(text.substr(0, slash), &i) ||
      !ParseCount(text.substr(slash + 1), &n) || n < 1 || i < 1 || i > n) {
    *error = "expected I/N with 1 <= I <= N (e.g. 2/4), found '" + std::string(text) + "'";
    return false;
  }
  *out = {static_cast<int>(i), static_cast<int>(n)};
  return true;
}

bool ShardFromSlurm(std::string_view taskId, std::string_view taskMin, std::string_view taskCount, Shard* out,
                    std::string* error) {
  long long id = 0, min = 0, count = 0;
  if (!ParseCount(taskId, &id) || !ParseCount(taskCount, &count) || count < 1) {
    *error = "--shard slurm needs SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT (run it as a job array)";
    return false;
  }
  if (!taskMin.empty() && !ParseCount(taskMin, &min)) {
    *error = "SLURM_ARRAY_TASK_MIN is not a number: '" + std::string(taskMin) + "'";
    return false;
  }
  if (id < min || id - min >= count) {
    *error = "array task " + std::to_string(id) + " is outside " + std::to_string(min) + "-" +
             std::to_string(min + count - 1) + " (submit a contiguous array, e.g. --array=0-" +
             std::to_string(count - 1) + ")";
    return false;
  }
  *out = {static_cast<int>(id - min + 1), static_cast<int>(count)};
  return true;
}

std::vector<int> ShardIndices(int total, Shard shard) {
  std::vector<int> out;
  for (int i = shard.index - 1; i < total; i += shard.count) out.push_back(i);
  return out;
}

std::string FormatIndexList(std::vector<int> indices) {
  std::sort(indices.begin(), indices.end());
  indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
  std::string out;
  for (std::size_t i = 0; i < indices.size();) {
    std::size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    if (!out.empty()) out += ',';
    out += std::to_string(indices[i]);
    if (j > i) out += "-" + std::to_string(indices[j]);
    i = j + 1;
  }
  return out;
}

bool ParseIndexList(std::string_view text, int limit, std::vector<int>* out, std::string* error) {
  std::vector<int> result;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t comma = text.find(',', start);
    std::string_view item = text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    std::size_t dash = item.find('-');
    long long lo = 0, hi = 0;
    bool ok = dash == std::string_view::npos ? ParseCount(item, &lo) && ParseCount(item, &hi)
                                              : ParseCount(item.substr(0, dash), &lo) && ParseCount(item.substr(dash + 1), &hi);
    if (!ok || lo > hi || hi >= limit) {
      *error = "expected indices like 3,5-9 in [0, " + std::to_string(limit - 1) + "], found '" + std::string(item) + "'";
      return false;
    }
    for (long long i = lo; i <= hi; ++i) result.push_back(static_cast<int>(i));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  std::sort(result.begin(), result.end());
  result.erase(std::unique(result.begin(), result.end()), result.end());
  *out = std::move(result);
  return true;
}

base::Json BatchJson(const StudyPlan& plan, const std::vector<BatchRun>& runs, const std::vector<int>& generations) {
  base::Json list = base::Json::array();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const BatchRun& r = runs[i];
    list.push_back({{"index", r.index},
                    {"key", r.key},
                    {"folder", r.folder},
                    {"experiment", base::EscapeNonUtf8(r.experimentFile)},  // shown only
                    {"method", r.method},
                    {"seed_index", r.seedIndex},
                    {"seed", r.seed},
                    {"generations", i < generations.size() ? generations[i] : 0}});
  }
  return {{"kgp", kBatchKind},
          {"name", base::EscapeNonUtf8(plan.name)},
          {"seeds", plan.seeds},
          {"settings", plan.settings},
          {"runs", list}};
}

namespace {

// A run folder as batch.json lists it: a relative path inside the batch folder.
bool IsRunFolder(const std::string& folder) {
  if (folder.empty() || folder[0] == '/') return false;
  for (std::size_t start = 0; start <= folder.size();) {
    std::size_t slash = std::min(folder.find('/', start), folder.size());
    std::string_view part(folder.data() + start, slash - start);
    if (part.empty() || part == "." || part == "..") return false;
    start = slash + 1;
  }
  return true;
}

// One entry of batch.json's runs at position `i`: every key's type (all but folder optional).
bool ReadBatchEntry(const base::Json& j, std::size_t i, BatchEntry* out, base::Diagnostics* errors) {
  const std::size_t first = errors->size();
  base::ObjectReader e(j, base::JoinPath("/runs", i), errors, base::UnknownKeys::kWarning);
  if (!e.Ok()) return false;
  std::string text;
  int index = static_cast<int>(i), number = 0;
  std::uint64_t seed = 0;
  if (e.Int("index", &index, 0, std::numeric_limits<int>::max()) && index != static_cast<int>(i))
    e.Error("index", "expected " + std::to_string(i) + " (runs are listed in index order), found " + std::to_string(index));
  e.String("key", &text);
  e.String("experiment", &text);
  e.String("method", &text);
  e.Int("seed_index", &number, 0, kMaxSeeds - 1);
  e.UInt64("seed", &seed);
  if (e.Require("folder") && e.String("folder", &out->folder) && !IsRunFolder(out->folder))
    e.Error("folder", "expected a folder inside the batch folder (a relative path without '.' or '..'), found '" +
                          out->folder + "'");
  e.Int("generations", &out->generations, 1, 100000000);
  out->index = static_cast<int>(i);
  return !base::HasErrorsSince(*errors, first);
}

}  // namespace

bool ParseBatchJson(const base::Json& doc, std::vector<BatchEntry>* out, base::Diagnostics* errors) {
  std::size_t first = errors->size();
  base::ObjectReader r(doc, "", errors, base::UnknownKeys::kWarning);
  std::string kind, name;
  if (!r.Ok()) return false;
  if (!r.String("kgp", &kind) || kind != kBatchKind) {
    r.Error("kgp", "expected \"" + std::string(kBatchKind) + "\" (is this a kgp batch folder?)");
    return false;
  }
  int seeds = 0;
  std::vector<std::string> settings;
  r.String("name", &name);
  r.Int("seeds", &seeds, 1, kMaxSeeds);
  StringList(r, "settings", &settings);
  const base::Json* runs = r.Get("runs");
  if (!runs || !runs->is_array()) {
    r.Error("runs", "expected an array of runs");
    return false;
  }
  std::vector<BatchEntry> entries(runs->size());
  for (std::size_t i = 0; i < runs->size(); ++i) ReadBatchEntry((*runs)[i], i, &entries[i], errors);
  r.Finish();
  if (base::HasErrorsSince(*errors, first)) return false;
  *out = std::move(entries);
  return true;
}

bool BestIsFinal(std::string_view bestJsonText, int generations) {
  base::Json doc;
  base::Diagnostics ignored;
  if (!base::ParseJson(bestJsonText, &doc, &ignored) || !doc.is_object()) return false;
  auto g = doc.find("generation");
  std::int64_t generation = 0;
  return g != doc.end() && base::IntegerIn(*g, generations - 1, generations - 1, &generation);
}

}  // namespace kgp::exp
