// Experiment files ("experiment/1", docs/file-formats.md): a world, test worlds, a task (fitness
// script + params + standard cases), a method with its parameters, evolution parameters and a
// seed. Everything but the task has a default.
//
// The core reads no files itself: the shell passes a FileReader that resolves the paths an
// experiment names (worlds, fitness scripts), relative to the experiment file's folder. The
// resolved experiment is self-contained — worlds and script inline, every default filled in —
// so it re-runs anywhere; runs write it into their output folder.
#ifndef KGP_EXP_EXPERIMENT_H
#define KGP_EXP_EXPERIMENT_H

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/diagnostic.h"
#include "core/base/json.h"
#include "core/exp/behaviour.h"
#include "core/exp/evolution.h"
#include "core/sim/world_def.h"

namespace kgp::exp {

inline constexpr const char* kExperimentKind = "experiment/1";

/// Most standard cases (every individual is scored on each, every generation) and test worlds
/// (a classification runs the champion on each for kClassifySteps steps).
inline constexpr int kMaxStandardCases = 64;
inline constexpr int kMaxTestWorlds = 16;

/// Reads the file at `path` into `text`; false with `error` set if it cannot.
using FileReader = std::function<bool(const std::string& path, std::string* text, std::string* error)>;

struct TaskDef {
  std::string fitnessFile;                 ///< where the script came from ("" if inline)
  std::string source;                      ///< the script text
  std::map<std::string, double> params;    ///< overrides of the script's params
  std::vector<exp::StandardCase> cases;     ///< standardised-fitness inputs (entropy)
  TaskKind behaviour = TaskKind::kNone;    ///< which behaviour types apply (docs/behaviour.md)
};

/// The most generations an experiment may ask for.
inline constexpr int kMaxGenerations = 10000000;

struct ExperimentDef {
  std::string name;
  sim::WorldDef world;
  std::vector<sim::WorldDef> testWorlds;
  TaskDef task;
  std::string method = "tree";
  base::Json methodParams = base::Json::object();  ///< the method's own keys, as written
  exp::EvolutionParams evolution;
  int generations = 100;
  int snapshotEvery = 10;           ///< population snapshot every K generations (0: none)
  int classifyEvery = 10;           ///< classify the champion's behaviour every K generations (0: never)
  std::string others = "braitenberg";  ///< controller of robots 1..
  std::uint64_t seed = 1;
};

/// The default standard cases: free space, an obstacle on the left, one on the right (IR),
/// in the dark.
std::vector<exp::StandardCase> DefaultStandardCases();

/// Checks the form of one `key.path=value` override: names joined by dots, '=', and UTF-8
/// text throughout (it ends up in experiment.json). False with `problem` set otherwise
/// ("expected key.path=value", "a byte that is not UTF-8 (0xE9) at column 9").
bool CheckSetting(std::string_view assignment, std::string* problem);
/// The JSON path an override writes ("evolution.population=50" -> "/evolution/population");
/// "" if CheckSetting rejects it.
std::string SettingPath(std::string_view assignment);
/// Applies one `key.path=value` override to an experiment's JSON (before validation). The
/// value is read as JSON when it parses (numbers, true/false, arrays), else as a string. An
/// error is at the setting's JSON path when a value on the way is not an object.
bool ApplySetting(base::Json* root, std::string_view assignment, base::Diagnostics* errors);

/// Parses and validates an experiment. `file` is its path (for resolving and messages);
/// `settings` are `key.path=value` overrides applied first. Problems in referenced files are
/// reported with that file's name in Diagnostic::file.
bool LoadExperiment(std::string_view text, const std::string& file, const FileReader& read,
                    const std::vector<std::string>& settings, ExperimentDef* out, base::Diagnostics* errors,
                    base::UnknownKeys unknown = base::UnknownKeys::kError);

/// The self-contained experiment: worlds and script inline, every default filled in.
base::Json ResolvedExperimentJson(const ExperimentDef& def);

/// The evaluation regime of a resolved experiment (ResolvedExperimentJson; a run folder's
/// experiment.json) in words: the settings that must be equal for methods to be compared on a
/// task, e.g. "population 100, 100 generations, 40 steps per evaluation, motor divisor 100,
/// measured motors, no rescue, wheels ≤ 800 mm/s²". A key the document lacks reads as its
/// default (a world without khepera.max_acceleration as 0, the default before 800).
std::string RegimeOf(const base::Json& resolvedExperiment);

/// "a/b/c.json" -> "a/b"; "c.json" -> "".
std::string ParentFolder(const std::string& path);
/// "a/b/c.json" -> "c.json".
std::string FileName(const std::string& path);
/// "a/b/c.json" -> "c" (a name that starts with its only dot, ".c", is kept whole).
std::string FileStem(const std::string& path);
/// Joins a folder and a relative path ("" folder: the path itself; absolute paths stay).
std::string JoinFilePath(const std::string& folder, const std::string& relative);

}  // namespace kgp::exp

#endif
