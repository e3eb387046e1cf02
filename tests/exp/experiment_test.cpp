#include <catch2/catch.hpp>

#include <map>
#include <string>

#include "core/base/diagnostic.h"
#include "core/exp/experiment.h"
#include "core/gp/registry.h"
#include "core/sim/world_file.h"
#include "tests/exp/exp_test_util.h"
#include "tests/sim/sim_test_util.h"

using namespace kgp;
using namespace kgp::exp;

namespace {

// Reads files from a map instead of the disk.
FileReader FromMap(std::map<std::string, std::string> files) {
  return [files](const std::string& path, std::string* text, std::string* error) {
    auto it = files.find(path);
    if (it == files.end()) {
      *error = "cannot open '" + path + "'";
      return false;
    }
    *text = it->second;
    return true;
  };
}

const char kWorld[] = R"({"kgp": "world/1", "robots": [{"pos": [500, 500]}]})";
const char kScript[] = "param alpha = 10;\nalpha * (abs(m1) + abs(m2))\n";

std::string FirstError(const std::string& text, std::vector<std::string> settings = {}) {
  ExperimentDef def;
  base::Diagnostics ds;
  FileReader read = FromMap({{"exp/w.json", kWorld}, {"exp/t.fit", kScript}});
  if (LoadExperiment(text, "exp/e.json", read, settings, &def, &ds)) return "";
  REQUIRE(!ds.empty());
  return base::FormatDiagnostic("exp/e.json", ds[0]);
}

}  // namespace

TEST_CASE("every asset experiment loads: each method on each task", "[exp]") {
  for (const std::string& method : gp::MethodNames()) {
    for (const char* task : {"obstacle", "wall", "light"}) {
      std::string file = "assets/experiments/" + std::string(task) + "_" + method + ".json";
      INFO(file);
      ExperimentDef def;
      base::Diagnostics ds;
      REQUIRE(LoadExperiment(sim::testing::ReadText(sim::testing::SourcePath(file)), file, testing::ReadFromRepo, {},
                             &def, &ds));
      CHECK(ds.empty());
      CHECK(def.method == method);
      CHECK(!def.world.robots.empty());
      CHECK(def.testWorlds.size() == 1);
      CHECK(!def.task.source.empty());
      CHECK(def.task.cases.size() == 3);
    }
  }
}

TEST_CASE("defaults fill everything but the world and the task", "[exp]") {
  ExperimentDef def;
  base::Diagnostics ds;
  FileReader read = FromMap({{"exp/w.json", kWorld}, {"exp/t.fit", kScript}});
  REQUIRE(LoadExperiment(R"({"kgp": "experiment/1", "world": "w.json", "task": {"fitness": "t.fit"}})", "exp/e.json",
                         read, {}, &def, &ds));
  CHECK(def.method == "tree");
  CHECK(def.evolution.population == 100);
  CHECK(def.evolution.tournament == 4);
  CHECK(def.evolution.stepsPerEval == 1);
  CHECK(def.generations == 100);
  CHECK(def.seed == 1);
  CHECK(def.task.source == kScript);
  CHECK(def.task.cases.size() == 3);
}

TEST_CASE("command-line overrides reach any value", "[exp]") {
  ExperimentDef def;
  base::Diagnostics ds;
  FileReader read = FromMap({{"exp/w.json", kWorld}, {"exp/t.fit", kScript}});
  REQUIRE(LoadExperiment(R"({"kgp": "experiment/1", "world": "w.json", "task": {"fitness": "t.fit"}})", "exp/e.json",
                         read, {"evolution.population=40", "task.params.alpha=3", "seed=7", "method.name=linear"}, &def,
                         &ds));
  CHECK(def.evolution.population == 40);
  CHECK(def.task.params.at("alpha") == 3);
  CHECK(def.seed == 7);
  CHECK(def.method == "linear");
  CHECK(FirstError(R"({"kgp": "experiment/1"})", {"evolution.population"}) ==
        "exp/e.json: setting 'evolution.population': expected key.path=value");
}

TEST_CASE("the resolved experiment is self-contained and reloads to the same", "[exp]") {
  ExperimentDef def;
  base::Diagnostics ds;
  FileReader read = FromMap({{"exp/w.json", kWorld}, {"exp/t.fit", kScript}});
  REQUIRE(LoadExperiment(R"({"kgp": "experiment/1", "world": "w.json", "test_worlds": ["w.json"],
                             "task": {"fitness": "t.fit", "params": {"alpha": 2}}})",
                         "exp/e.json", read, {}, &def, &ds));
  std::string resolved = base::DumpJson(ResolvedExperimentJson(def));
  ExperimentDef again;
  FileReader none = FromMap({});
  REQUIRE(LoadExperiment(resolved, "elsewhere/experiment.json", none, {}, &again, &ds));
  CHECK(base::DumpJson(ResolvedExperimentJson(again)) == resolved);
  CHECK(again.task.source == kScript);
  CHECK(again.task.params.at("alpha") == 2);
}

TEST_CASE("bad experiment files give located errors", "[exp]") {
  CHECK(FirstError(R"({"kgp": "experiment/1", "task": {"fitness": "t.fit"}})") ==
        "exp/e.json: /: missing required key 'world'");
  CHECK(FirstError(R"({"kgp": "experiment/1", "world": "nope.json", "task": {"fitness": "t.fit"}})") ==
        "exp/e.json: /world: cannot open 'exp/nope.json'");
  CHECK(FirstError(R"({"kgp": "experiment/1", "world": {"size": [1, 1], "robots": []}, "task": {"fitness": "t.fit"}})") ==
        "exp/e.json: /world/size: expected [width, height] with both in [100, 100000] mm");
  CHECK(FirstError(R"({"kgp": "experiment/1", "world": "w.json", "task": {}})") ==
        "exp/e.json: /task: missing 'fitness' (a .fit file) or 'source' (the script)");
  CHECK(FirstError(R"({"kgp": "experiment/1", "world": "w.json", "task": {"fitness": "t.fit"}, "evolution": {"population": 2}})") ==
        "exp/e.json: /evolution/population: value 2 is out of range [4, 100000]");
  CHECK(FirstError(R"({"kgp": "experiment/1", "world": "w.json", "task": {"fitness": "t.fit"}, "evolution": {"popsize": 2}})") ==
        "exp/e.json: /evolution/popsize: unknown key 'popsize'");
  CHECK(FirstError(R"({"kgp": "experiment/1", "world": "w.json", "task": {"fitness": "t.fit", "cases": [{"s": [1]}]}})") ==
        "exp/e.json: /task/cases/0/s: expected 8 integers in 0..1023");
  CHECK(FirstError(R"({"kgp": "experiment/1", "world": {"kgp": "world/1"}, "task": {"fitness": "t.fit"}})") ==
        "exp/e.json: /world: the world has no robot for evolution to drive");
  // 2^32 + 5 would read as 5 through get<int>().
  CHECK(FirstError(R"({"kgp": "experiment/1", "world": "w.json", "task": {"fitness": "t.fit", "cases": [{"s": [4294967301, 0, 0, 0, 0, 0, 0, 0]}]}})") ==
        "exp/e.json: /task/cases/0/s: expected 8 integers in 0..1023");
  // Counts that drive work are bounded: standard cases and test worlds.
  std::string cases, worlds;
  for (int i = 0; i <= kMaxStandardCases; ++i) cases += std::string(i ? "," : "") + R"({"s": [0,0,0,0,0,0,0,0]})";
  for (int i = 0; i <= kMaxTestWorlds; ++i) worlds += std::string(i ? "," : "") + R"("w.json")";
  CHECK(FirstError(R"({"kgp": "experiment/1", "world": "w.json", "task": {"fitness": "t.fit", "cases": [)" + cases + "]}}") ==
        "exp/e.json: /task/cases: expected an array of 1 to 64 {\"s\": [8 values], \"l\": [8 values]}");
  CHECK(FirstError(R"({"kgp": "experiment/1", "world": "w.json", "test_worlds": [)" + worlds +
                   R"(], "task": {"fitness": "t.fit"}})") ==
        "exp/e.json: /test_worlds: expected an array of at most 16 worlds");
  CHECK(FirstError(R"({"kgp": "experiment/1", "world": "w.json", "task": {"fitness": "t.fit", "params": {"alpha": 1e400}}})") ==
        "exp/e.json:1:93: invalid JSON: number 1e400 is too large (the largest magnitude is about 1.8e308)");
  // An error inside a referenced world file names that file.
  ExperimentDef def;
  base::Diagnostics ds;
  FileReader read = FromMap({{"exp/w.json", R"({"kgp": "world/1", "robots": [{"pos": [1, 1]}]})"}, {"exp/t.fit", kScript}});
  CHECK_FALSE(LoadExperiment(R"({"kgp": "experiment/1", "world": "w.json", "task": {"fitness": "t.fit"}})",
                             "exp/e.json", read, {}, &def, &ds));
  CHECK(base::FormatDiagnostic("exp/e.json", ds[0]) ==
        "exp/w.json: /robots/0/pos: the robot does not fit inside the arena there");
}

TEST_CASE("settings are checked for their form and for UTF-8 before they are applied", "[exp]") {
  std::string problem;
  CHECK(CheckSetting("evolution.population=50", &problem));
  CHECK(CheckSetting("name=caf\xC3\xA9", &problem));
  CHECK_FALSE(CheckSetting("name=caf\xE9", &problem));
  CHECK(problem == "a byte that is not UTF-8 (0xE9) at column 9");
  for (const char* bad : {"seed", "=3", ".a=1", "a.=1", "a..b=1"}) {
    CHECK_FALSE(CheckSetting(bad, &problem));
    CHECK(problem == "expected key.path=value");
  }
  CHECK(SettingPath("evolution.population=50") == "/evolution/population");
  CHECK(SettingPath("task.params.a/b=1") == "/task/params/a~1b");
  CHECK(SettingPath("seed").empty());
  CHECK(FirstError(R"({"kgp": "experiment/1"})", {"name=caf\xE9"}) ==
        "exp/e.json: setting 'name=caf\\xE9': a byte that is not UTF-8 (0xE9) at column 9");
  CHECK(FirstError(R"({"kgp": "experiment/1", "seed": 5})", {"seed.x=1"}) ==
        "exp/e.json: /seed/x: cannot be set: /seed is not an object");
}

TEST_CASE("a key repeated in an experiment file is refused", "[exp]") {
  CHECK(FirstError("{\"kgp\": \"experiment/1\", \"world\": \"w.json\",\n \"task\": {\"fitness\": \"t.fit\"}, \"world\": \"w.json\"}") ==
        "exp/e.json:2:32: key 'world' appears twice in this object (first at line 1, column 25)");
}

TEST_CASE("file paths split into folder, name and stem", "[exp]") {
  CHECK(exp::ParentFolder("a/b/c.json") == "a/b");
  CHECK(exp::ParentFolder("c.json").empty());
  CHECK(exp::FileName("a/b/c.json") == "c.json");
  CHECK(exp::FileName("c.json") == "c.json");
  CHECK(exp::FileStem("studies/paper.v2.json") == "paper.v2");
  CHECK(exp::FileStem("a/notes") == "notes");
  CHECK(exp::FileStem("a/.hidden") == ".hidden");
  CHECK(exp::JoinFilePath("a", "/abs/w.json") == "/abs/w.json");
  CHECK(exp::JoinFilePath("", "w.json") == "w.json");
}
