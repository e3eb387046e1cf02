#include "core/exp/experiment.h"

#include <initializer_list>

#include "core/base/number_text.h"
#include "core/base/utf8.h"
#include "core/fitness/fitness.h"
#include "core/sim/world_file.h"

namespace kgp::exp {
namespace {

using base::Diagnostic;
using base::Diagnostics;
using base::Json;
using base::ObjectReader;

exp::StandardCase MakeCase(std::initializer_list<std::pair<int, int>> ir) {
  exp::StandardCase c;
  for (int i = 0; i < 8; ++i) c.sensors.l[i] = 500;
  for (auto [sensor, value] : ir) c.sensors.s[sensor] = value;
  return c;
}

// Reads a world given as a path (relative to the experiment) or inline.
bool ReadWorld(const Json& j, const std::string& path, const std::string& folder, const FileReader& read,
               sim::WorldDef* out, Diagnostics* errors, base::UnknownKeys unknown) {
  if (j.is_object()) return sim::WorldFromJson(j, path, out, errors, unknown);
  if (!j.is_string()) {
    errors->push_back(base::PathError(path, "expected a world file path or an inline world, found " +
                                       std::string(base::JsonTypeName(j))));
    return false;
  }
  std::string file = JoinFilePath(folder, j.get<std::string>());
  std::string text, error;
  if (!read(file, &text, &error)) {
    errors->push_back(base::PathError(path, error));
    return false;
  }
  Diagnostics inner;
  if (!sim::ParseWorld(text, out, &inner, unknown)) {
    for (Diagnostic& d : inner) {
      d.file = file;
      errors->push_back(d);
    }
    return false;
  }
  return true;
}

bool ReadSensorArray(const Json& j, std::int32_t* out, int lo, int hi) {
  if (!j.is_array() || j.size() != 8) return false;
  std::int64_t values[8];
  for (int i = 0; i < 8; ++i)
    if (!base::IntegerIn(j[i], lo, hi, &values[i])) return false;
  for (int i = 0; i < 8; ++i) out[i] = static_cast<std::int32_t>(values[i]);
  return true;
}

void ReadCases(ObjectReader& r, std::vector<exp::StandardCase>* cases) {
  const Json* list = r.Get("cases");
  if (!list) return;
  if (!list->is_array() || list->empty() || list->size() > static_cast<std::size_t>(kMaxStandardCases)) {
    r.Error("cases", "expected an array of 1 to " + std::to_string(kMaxStandardCases) +
                         " {\"s\": [8 values], \"l\": [8 values]}");
    return;
  }
  cases->clear();
  for (std::size_t i = 0; i < list->size(); ++i) {
    const Json& c = (*list)[i];
    exp::StandardCase sc = MakeCase({});
    ObjectReader cr(c, base::JoinPath(r.PathOf("cases"), i), r.Errors(), r.Unknown());
    if (!cr.Ok()) continue;
    const Json* s = cr.Get("s");
    const Json* l = cr.Get("l");
    if (s && !ReadSensorArray(*s, sc.sensors.s, 0, 1023)) cr.Error("s", "expected 8 integers in 0..1023");
    if (l && !ReadSensorArray(*l, sc.sensors.l, 0, 1023)) cr.Error("l", "expected 8 integers in 0..1023");
    cases->push_back(sc);
  }
}

void ReadTask(const Json& j, const std::string& path, const std::string& folder, const FileReader& read,
              ExperimentDef* def, Diagnostics* errors, base::UnknownKeys unknown) {
  TaskDef* task = &def->task;
  ObjectReader r(j, path, errors, unknown);
  if (!r.Ok()) return;
  std::string motors = "commanded";
  r.Choice("motors", &motors, {"commanded", "measured"});
  def->evolution.measuredMotors = motors == "measured";
  bool hasFile = r.Has("fitness"), hasSource = r.Has("source");
  if (hasFile == hasSource) {
    r.Error("", hasFile ? "give either 'fitness' (a .fit file) or 'source' (the script), not both"
                        : "missing 'fitness' (a .fit file) or 'source' (the script)");
  }
  std::string fitness;
  if (hasFile && r.String("fitness", &fitness)) {
    task->fitnessFile = JoinFilePath(folder, fitness);
    std::string error;
    if (!read(task->fitnessFile, &task->source, &error)) r.Error("fitness", error);
  }
  if (hasSource) r.String("source", &task->source);
  if (const Json* params = r.Get("params")) {
    if (!params->is_object()) r.Error("params", "expected an object of name: number");
    for (auto it = params->begin(); params->is_object() && it != params->end(); ++it) {
      if (it->is_number()) task->params[it.key()] = it->get<double>();
      else r.Error("params", "param '" + it.key() + "' must be a number");
    }
  }
  ReadCases(r, &task->cases);
  std::string behaviour = TaskKindName(task->behaviour);
  if (r.String("behaviour", &behaviour) && !ParseTaskKind(behaviour, &task->behaviour))
    r.Error("behaviour", "expected " + std::string(TaskKindChoices()) + ", found \"" + behaviour + "\"");
}

void ReadEvolution(const Json& j, const std::string& path, ExperimentDef* def, Diagnostics* errors,
                   base::UnknownKeys unknown) {
  ObjectReader r(j, path, errors, unknown);
  if (!r.Ok()) return;
  exp::EvolutionParams& e = def->evolution;
  r.Int("population", &e.population, 4, 100000);
  r.Int("tournament", &e.tournament, 4, 100000);
  r.Int("steps_per_eval", &e.stepsPerEval, 1, 100000);
  r.Int("motor_divisor", &e.motorDivisor, 1, 1 << 30);
  r.Int("generations", &def->generations, 1, kMaxGenerations);
  r.Int("snapshot_every", &def->snapshotEvery, 0, 10000000);
  r.Int("classify_every", &def->classifyEvery, 0, 10000000);
  r.Choice("others", &def->others, {"braitenberg", "still"});
  r.Bool("elitism", &e.elitism);
  if (e.tournament > e.population) r.Error("tournament", "cannot exceed the population");
  if (const Json* rescue = r.Get("rescue")) {
    ObjectReader rr(*rescue, r.PathOf("rescue"), errors, unknown);
    rr.Bool("enabled", &e.rescue);
    rr.Int("steps", &e.rescueSteps, 1, 100000000);
    rr.Number("distance", &e.rescueDistanceMm, 0, 100000);
  }
}

// The method's name; its other keys are its parameters, checked when the method is created.
void ReadMethod(const Json& m, ExperimentDef* def, Diagnostics* errors) {
  if (!m.is_object()) {
    errors->push_back(base::PathError("/method", "expected an object, found " + std::string(base::JsonTypeName(m))));
    return;
  }
  auto name = m.find("name");
  if (name != m.end() && !name->is_string()) {
    errors->push_back(base::PathError("/method/name", "expected a string, found " + std::string(base::JsonTypeName(*name))));
    return;
  }
  if (name != m.end()) def->method = name->get<std::string>();
  def->methodParams = m;
  def->methodParams.erase("name");
}

// Sets root[a][b]...[z] = value for a dotted key, creating objects on the way; false with
// *blocker set to the JSON path of a value on the way that is not an object.
bool SetPath(Json* root, std::string_view key, Json value, std::string* blocker) {
  Json* node = root;
  std::string path;
  std::size_t start = 0;
  while (true) {
    std::size_t dot = key.find('.', start);
    std::string part(key.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start));
    if (!node->is_object()) {
      *blocker = path;
      return false;
    }
    if (dot == std::string_view::npos) {
      (*node)[part] = std::move(value);
      return true;
    }
    if (node->find(part) == node->end()) (*node)[part] = Json::object();
    node = &(*node)[part];
    path = base::JoinPath(path, part);
    start = dot + 1;
  }
}

}  // namespace

std::vector<exp::StandardCase> DefaultStandardCases() {
  return {MakeCase({}), MakeCase({{0, 600}, {1, 900}, {2, 500}}), MakeCase({{5, 600}, {4, 900}, {3, 500}})};
}

std::string ParentFolder(const std::string& path) {
  std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "" : path.substr(0, slash);
}

std::string FileName(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }

std::string FileStem(const std::string& path) {
  std::string name = FileName(path);
  std::size_t dot = name.rfind('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

std::string JoinFilePath(const std::string& folder, const std::string& relative) {
  if (folder.empty() || (!relative.empty() && relative[0] == '/')) return relative;
  return folder + "/" + relative;
}

bool CheckSetting(std::string_view assignment, std::string* problem) {
  const std::size_t eq = assignment.find('=');
  const std::string_view key = assignment.substr(0, eq);
  bool named = eq != std::string_view::npos && !key.empty() && key.front() != '.' && key.back() != '.' &&
               key.find("..") == std::string_view::npos;
  if (!named) {
    *problem = "expected key.path=value";
    return false;
  }
  const std::size_t bad = base::FindNonUtf8(assignment);
  if (bad == std::string_view::npos) return true;
  *problem = base::NonUtf8Byte(static_cast<unsigned char>(assignment[bad])) + " at column " + std::to_string(bad + 1);
  return false;
}

std::string SettingPath(std::string_view assignment) {
  std::string problem, path;
  if (!CheckSetting(assignment, &problem)) return "";
  std::string_view key = assignment.substr(0, assignment.find('='));
  for (std::size_t start = 0;;) {
    std::size_t dot = key.find('.', start);
    path = base::JoinPath(path, key.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start));
    if (dot == std::string_view::npos) return path;
    start = dot + 1;
  }
}

bool ApplySetting(Json* root, std::string_view assignment, Diagnostics* errors) {
  std::string problem, blocker;
  if (!CheckSetting(assignment, &problem)) {
    errors->push_back(base::PathError("", "setting '" + base::EscapeNonUtf8(assignment) + "': " + problem));
    return false;
  }
  std::size_t eq = assignment.find('=');
  std::string_view key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  Json value;
  Diagnostics ignored;
  if (!base::ParseJson(text, &value, &ignored)) value = std::string(text);
  if (!SetPath(root, key, std::move(value), &blocker)) {
    errors->push_back(base::PathError(SettingPath(assignment), "cannot be set: " +
                                                                  (blocker.empty() ? std::string("the document") : blocker) +
                                                                  " is not an object"));
    return false;
  }
  return true;
}

bool LoadExperiment(std::string_view text, const std::string& file, const FileReader& read,
                    const std::vector<std::string>& settings, ExperimentDef* out, Diagnostics* errors,
                    base::UnknownKeys unknown) {
  const std::size_t before = errors->size();
  auto failed = [&] { return base::HasErrorsSince(*errors, before); };
  Json root;
  if (!base::ParseJson(text, &root, errors)) return false;
  for (const std::string& s : settings)
    if (!ApplySetting(&root, s, errors)) return false;
  const std::string folder = ParentFolder(file);
  ExperimentDef def;
  def.task.cases = DefaultStandardCases();
  {
    ObjectReader r(root, "", errors, unknown);
    if (!r.Ok()) return false;
    std::string kind;
    if (r.Require("kgp") && r.String("kgp", &kind) && kind != kExperimentKind)
      r.Error("kgp", "expected \"" + std::string(kExperimentKind) + "\", found \"" + kind + "\"");
    r.String("name", &def.name);
    if (const Json* w = r.Get("world")) ReadWorld(*w, "/world", folder, read, &def.world, errors, unknown);
    else r.Error("", "missing required key 'world'");
    if (const Json* tw = r.Get("test_worlds")) {
      if (!tw->is_array() || tw->size() > static_cast<std::size_t>(kMaxTestWorlds))
        r.Error("test_worlds", "expected an array of at most " + std::to_string(kMaxTestWorlds) + " worlds");
      for (std::size_t i = 0; tw->is_array() && i < tw->size(); ++i) {
        sim::WorldDef w;
        if (ReadWorld((*tw)[i], base::JoinPath("/test_worlds", i), folder, read, &w, errors, unknown))
          def.testWorlds.push_back(w);
      }
    }
    if (const Json* t = r.Get("task")) ReadTask(*t, "/task", folder, read, &def, errors, unknown);
    else r.Error("", "missing required key 'task'");
    if (const Json* m = r.Get("method")) ReadMethod(*m, &def, errors);
    if (const Json* e = r.Get("evolution")) ReadEvolution(*e, "/evolution", &def, errors, unknown);
    r.UInt64("seed", &def.seed);
  }
  if (!failed() && def.world.robots.empty())
    errors->push_back(base::PathError("/world", "the world has no robot for evolution to drive"));
  if (failed()) return false;
  *out = std::move(def);
  return true;
}

Json ResolvedExperimentJson(const ExperimentDef& def) {
  Json testWorlds = Json::array();
  for (const sim::WorldDef& w : def.testWorlds) testWorlds.push_back(sim::WorldToJson(w));
  Json params = Json::object();
  for (const auto& [name, value] : def.task.params) params[name] = value;
  Json cases = Json::array();
  for (const exp::StandardCase& c : def.task.cases) {
    Json s = Json::array(), l = Json::array();
    for (int i = 0; i < 8; ++i) {
      s.push_back(c.sensors.s[i]);
      l.push_back(c.sensors.l[i]);
    }
    cases.push_back({{"s", s}, {"l", l}});
  }
  Json method = def.methodParams;
  method["name"] = def.method;
  const exp::EvolutionParams& e = def.evolution;
  return {{"kgp", kExperimentKind},
          {"name", def.name},
          {"world", sim::WorldToJson(def.world)},
          {"test_worlds", testWorlds},
          {"task",
           {{"source", def.task.source},
            {"params", params},
            {"cases", cases},
            {"behaviour", TaskKindName(def.task.behaviour)},
            {"motors", def.evolution.measuredMotors ? "measured" : "commanded"}}},
          {"method", method},
          {"evolution",
           {{"population", e.population},
            {"tournament", e.tournament},
            {"steps_per_eval", e.stepsPerEval},
            {"motor_divisor", e.motorDivisor},
            {"generations", def.generations},
            {"snapshot_every", def.snapshotEvery},
            {"classify_every", def.classifyEvery},
            {"others", def.others},
            {"elitism", e.elitism},
            {"rescue", {{"enabled", e.rescue}, {"steps", e.rescueSteps}, {"distance", e.rescueDistanceMm}}}}},
          {"seed", def.seed}};
}

// [SECTION] Regimes -------------------------------------------------------------------------------

namespace {

// The number at `path` in `doc`, or `fallback` if it is missing or not a number.
double NumberAt(const Json& doc, std::initializer_list<const char*> path, double fallback) {
  const Json* node = &doc;
  for (const char* key : path) {
    if (!node->is_object() || !node->contains(key)) return fallback;
    node = &(*node)[key];
  }
  return node->is_number() ? node->get<double>() : fallback;
}

// The object at `key` of `doc`, or null if `doc` is not an object or has no object there.
const Json* ObjectAt(const Json& doc, const char* key) {
  if (!doc.is_object() || !doc.contains(key) || !doc[key].is_object()) return nullptr;
  return &doc[key];
}

// "1 generation", "100 generations".
std::string Counted(double n, const std::string& noun) {
  return base::FormatNumber(n) + " " + noun + (n == 1 ? "" : "s");
}

}  // namespace

std::string RegimeOf(const Json& resolved) {
  const EvolutionParams defaults;
  const ExperimentDef experimentDefaults;
  const Json* evolution = ObjectAt(resolved, "evolution");
  const Json* rescue = evolution ? ObjectAt(*evolution, "rescue") : nullptr;
  const Json* task = ObjectAt(resolved, "task");
  const bool rescued = rescue && rescue->contains("enabled") && (*rescue)["enabled"] == true;
  const bool measured = task && task->contains("motors") && (*task)["motors"] == "measured";
  const Json none;
  const Json& e = evolution ? *evolution : none;
  return "population " + base::FormatNumber(NumberAt(e, {"population"}, defaults.population)) + ", " +
         Counted(NumberAt(e, {"generations"}, experimentDefaults.generations), "generation") + ", " +
         base::FormatNumber(NumberAt(e, {"steps_per_eval"}, defaults.stepsPerEval)) + " steps per evaluation, " +
         "motor divisor " + base::FormatNumber(NumberAt(e, {"motor_divisor"}, defaults.motorDivisor)) + ", " +
         (measured ? "measured" : "commanded") + " motors, " + (rescued ? "rescue" : "no rescue") + ", wheels ≤ " +
         base::FormatNumber(NumberAt(resolved, {"world", "khepera", "max_acceleration"}, 0)) + " mm/s²";
}

}  // namespace kgp::exp
