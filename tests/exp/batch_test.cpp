#include <catch2/catch.hpp>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "core/base/diagnostic.h"
#include "core/exp/batch.h"
#include "tests/sim/sim_test_util.h"

using namespace kgp;
using namespace kgp::exp;

namespace {

std::string FirstError(const std::string& text) {
  StudyPlan plan;
  base::Diagnostics ds;
  if (ParseStudyPlan(text, "studies/p.json", &plan, &ds)) return "";
  REQUIRE(!ds.empty());
  return base::FormatDiagnostic("studies/p.json", ds[0]);
}

StudyPlan PaperPlan() {
  std::string file = "assets/studies/paper.json";
  StudyPlan plan;
  base::Diagnostics ds;
  REQUIRE(ParseStudyPlan(sim::testing::ReadText(sim::testing::SourcePath(file)), file, &plan, &ds));
  return plan;
}

}  // namespace

TEST_CASE("the paper plan: 3 tasks x 5 methods x 10 seeds over the asset experiments", "[batch]") {
  StudyPlan plan = PaperPlan();
  std::vector<BatchRun> runs = ExpandPlan(plan);
  REQUIRE(runs.size() == 150);
  CHECK(runs[0].key == "obstacle_tree");
  CHECK(runs[0].folder == "obstacle_tree/seed-0");
  CHECK(runs[0].experimentFile == "assets/studies/../experiments/obstacle_tree.json");
  CHECK(runs[0].method.empty());
  CHECK(runs[9].folder == "obstacle_tree/seed-9");
  CHECK(runs[10].folder == "obstacle_linear/seed-0");
  CHECK(runs[149].folder == "light_arl/seed-9");
  std::set<std::string> folders;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    CHECK(runs[i].index == static_cast<int>(i));
    CHECK(runs[i].seed < (std::uint64_t{1} << 53));
    CHECK(runs[i].settings.back() == "seed=" + std::to_string(runs[i].seed));
    folders.insert(runs[i].folder);
  }
  CHECK(folders.size() == runs.size());
}

TEST_CASE("run seeds are stable and shared by the methods of a task", "[batch]") {
  std::vector<BatchRun> runs = ExpandPlan(PaperPlan());
  // Golden values: changing them changes every published batch.
  CHECK(runs[0].seed == 4371517168593668ULL);    // obstacle, seed 0
  CHECK(runs[50].seed == 6193843620698584ULL);   // wall, seed 0
  CHECK(runs[149].seed == 1435207509308173ULL);  // light, seed 9
  CHECK(RunSeed(1, "obstacle", 0) == runs[0].seed);
  for (int m = 1; m < 5; ++m) CHECK(runs[static_cast<std::size_t>(10 * m)].seed == runs[0].seed);
  CHECK(runs[1].seed != runs[0].seed);
  CHECK(runs[50].seed != runs[0].seed);
  CHECK(RunSeed(2, "obstacle", 0) != runs[0].seed);
  // Another seed count or method list does not move the seeds of the runs that remain.
  StudyPlan fewer = PaperPlan();
  fewer.seeds = 3;
  fewer.methods = {"arl"};
  std::vector<BatchRun> some = ExpandPlan(fewer);
  REQUIRE(some.size() == 9);
  CHECK(some[0].folder == "obstacle_arl/seed-0");
  CHECK(some[0].seed == runs[40].seed);
  CHECK(some[8].folder == "light_arl/seed-2");
  CHECK(some[8].seed == runs[142].seed);
}

TEST_CASE("experiment lists: keys from file names, methods as overrides", "[batch]") {
  StudyPlan plan;
  plan.experiments = {"e/obstacle_tree.json", "e/wall_linear.json"};
  plan.methods = {"tree", "ma"};
  plan.seeds = 2;
  plan.settings = {"evolution.generations=3"};
  base::Diagnostics ds;
  REQUIRE(ValidatePlan(plan, &ds));
  std::vector<BatchRun> runs = ExpandPlan(plan);
  REQUIRE(runs.size() == 8);
  CHECK(runs[0].folder == "obstacle_tree-tree/seed-0");
  CHECK(runs[2].folder == "obstacle_tree-ma/seed-0");
  CHECK(runs[2].settings == std::vector<std::string>{"evolution.generations=3", "method.name=ma",
                                                     "seed=" + std::to_string(runs[2].seed)});
  CHECK(runs[4].folder == "wall_linear-tree/seed-0");
  CHECK(runs[0].seedGroup == "obstacle");
  CHECK(runs[2].seed == runs[0].seed);
  CHECK(runs[4].seedGroup == "wall");
  CHECK(runs[0].seed == RunSeed(1, "obstacle", 0));
  plan.methods.clear();
  runs = ExpandPlan(plan);
  REQUIRE(runs.size() == 4);
  CHECK(runs[0].folder == "obstacle_tree/seed-0");
  CHECK(runs[0].settings.size() == 2);
  CHECK(SeedGroupOf("light_arl") == "light");
  CHECK(SeedGroupOf("mine") == "mine");
  CHECK(SeedGroupOf("_tree") == "_tree");
}

TEST_CASE("plan errors name the JSON path", "[batch]") {
  CHECK(FirstError(R"({"kgp": "study/1", "tasks": ["obstacle"], "methods": ["tree", "gep"]})") ==
        "studies/p.json: /methods/1: unknown method 'gep' (expected tree, linear, adf, ma or arl)");
  CHECK(FirstError(R"({"kgp": "study/1", "tasks": ["obstacle"], "seeds": 0})") ==
        "studies/p.json: /seeds: value 0 is out of range [1, 100000]");
  CHECK(FirstError(R"({"kgp": "study/1", "tasks": ["obstacle"], "sedes": 3})") ==
        "studies/p.json: /sedes: unknown key 'sedes'");
  CHECK(FirstError(R"({"kgp": "study/1", "tasks": ["a b"]})").find("/tasks/0: task 'a b' must be") != std::string::npos);
  CHECK(FirstError(R"({"kgp": "study/1", "tasks": [3]})").find("/tasks/0: expected a string") != std::string::npos);
  CHECK(FirstError(R"({"kgp": "study/1"})").find("expected either \"experiments\"") != std::string::npos);
  CHECK(FirstError(R"({"kgp": "experiment/1", "tasks": ["obstacle"]})").find("/kgp: expected \"study/1\"") !=
        std::string::npos);
  CHECK(FirstError(R"({"kgp": "study/1", "experiments": ["a/x.json", "b/x.json"]})")
            .find("/experiments/1: run key 'x' is used twice") != std::string::npos);
  CHECK(FirstError(R"({"kgp": "study/1", "tasks": ["wall"], "settings": ["seed"]})")
            .find("/settings/0: expected key.path=value") != std::string::npos);
  CHECK(FirstError("{\"kgp\": \"study/1\",\n \"tasks\": [}").find("p.json:2:") != std::string::npos);
  CHECK(FirstError(R"({"kgp": "study/1", "tasks": ["wall"], "methods": ["tree"], "seeds": 2})").empty());
}

TEST_CASE("a plan holds at most 100000 runs with folder names of at most 100 characters", "[batch]") {
  CHECK(FirstError(R"({"kgp": "study/1", "tasks": ["a", "b"], "seeds": 10001})") ==
        "studies/p.json: /seeds: 10 experiment and method pairs x 10001 seeds: a plan holds at most 100000 runs");
  CHECK(FirstError(R"({"kgp": "study/1", "tasks": ["a", "b"], "seeds": 100000, "methods": ["tree"]})").find(
            "2 experiment and method pairs x 100000 seeds") != std::string::npos);
  CHECK(FirstError(R"({"kgp": "study/1", "tasks": ["a"], "seeds": 100000, "methods": ["tree"]})").empty());
  const std::string longName(97, 'x');  // + "_ma" is 100: the longest key
  CHECK(FirstError(R"({"kgp": "study/1", "tasks": [")" + longName + R"("], "methods": ["ma"]})").empty());
  CHECK(FirstError(R"({"kgp": "study/1", "tasks": [")" + longName + R"("], "methods": ["tree"]})") ==
        "studies/p.json: /tasks/0: run key 'xxxxxxxxxxxxxxxxxxxx...' is 102 characters long; a run folder's name holds "
        "at most 100");
}

TEST_CASE("tasks default to all five methods", "[batch]") {
  StudyPlan plan;
  base::Diagnostics ds;
  REQUIRE(ParseStudyPlan(R"({"kgp": "study/1", "tasks": ["wall"], "seeds": 1})", "p.json", &plan, &ds));
  CHECK(plan.methods == std::vector<std::string>{"tree", "linear", "adf", "ma", "arl"});
  CHECK(ExpandPlan(plan)[4].experimentFile == "../experiments/wall_arl.json");
}

TEST_CASE("shards partition the runs whatever their count", "[batch]") {
  for (int total : {0, 1, 7, 150})
    for (int count : {1, 2, 3, 16}) {
      std::vector<int> seen;
      for (int i = 1; i <= count; ++i)
        for (int r : ShardIndices(total, {i, count})) seen.push_back(r);
      std::sort(seen.begin(), seen.end());
      REQUIRE(seen.size() == static_cast<std::size_t>(total));
      for (int r = 0; r < total; ++r) CHECK(seen[static_cast<std::size_t>(r)] == r);
    }
  CHECK(ShardIndices(7, {2, 3}) == std::vector<int>{1, 4});
  Shard s;
  std::string error;
  CHECK(ParseShard("2/4", &s, &error));
  CHECK((s.index == 2 && s.count == 4));
  CHECK(!ParseShard("0/4", &s, &error));
  CHECK(!ParseShard("5/4", &s, &error));
  CHECK(!ParseShard("2", &s, &error));
  CHECK(error.find("I/N") != std::string::npos);
  CHECK(ShardFromSlurm("0", "0", "2", &s, &error));
  CHECK((s.index == 1 && s.count == 2));
  CHECK(ShardFromSlurm("4", "3", "2", &s, &error));
  CHECK((s.index == 2 && s.count == 2));
  CHECK(ShardFromSlurm("1", "", "2", &s, &error));
  CHECK(s.index == 2);
  CHECK(!ShardFromSlurm("", "", "", &s, &error));
  CHECK(error.find("SLURM_ARRAY_TASK_ID") != std::string::npos);
  CHECK(!ShardFromSlurm("5", "0", "2", &s, &error));
}

TEST_CASE("index lists in Slurm array syntax", "[batch]") {
  CHECK(FormatIndexList({}) == "");
  CHECK(FormatIndexList({3}) == "3");
  CHECK(FormatIndexList({9, 3, 5, 6, 7, 8, 5}) == "3,5-9");
  CHECK(FormatIndexList({0, 1, 3, 4, 10}) == "0-1,3-4,10");
  std::vector<int> v;
  std::string error;
  REQUIRE(ParseIndexList("3,5-9", 10, &v, &error));
  CHECK(v == std::vector<int>{3, 5, 6, 7, 8, 9});
  CHECK(FormatIndexList(v) == "3,5-9");
  CHECK(!ParseIndexList("3,5-10", 10, &v, &error));
  CHECK(!ParseIndexList("7-5", 10, &v, &error));
  CHECK(!ParseIndexList("", 10, &v, &error));
  CHECK(!ParseIndexList("a", 10, &v, &error));
}

TEST_CASE("batch.json lists every run for --status", "[batch]") {
  StudyPlan plan = PaperPlan();
  plan.seeds = 2;
  std::vector<BatchRun> runs = ExpandPlan(plan);
  std::vector<int> generations(runs.size(), 100);
  base::Json doc = base::Json::parse(base::DumpJson(BatchJson(plan, runs, generations)));
  std::vector<BatchEntry> entries;
  base::Diagnostics ds;
  REQUIRE(ParseBatchJson(doc, &entries, &ds));
  REQUIRE(entries.size() == 30);
  CHECK(entries[29].folder == "light_arl/seed-1");
  CHECK(entries[29].generations == 100);
  CHECK(!ParseBatchJson(base::Json::parse(R"({"kgp": "world/1"})"), &entries, &ds));
  CHECK(BestIsFinal(R"({"kgp": "controller/1", "generation": 99})", 100));
  CHECK(!BestIsFinal(R"({"kgp": "controller/1", "generation": 9})", 100));
  CHECK(!BestIsFinal("{\"generation\": 99", 100));
  CHECK(!BestIsFinal(R"({"kgp": "controller/1", "generation": 18446744073709551615})", 0));  // not -1
  CHECK(!BestIsFinal(R"({"kgp": "controller/1", "generation": 99.0})", 100));
}

TEST_CASE("errors a plan's own settings cause are the plan's, at /settings/N", "[batch]") {
  StudyPlan plan;
  base::Diagnostics ds;
  REQUIRE(ParseStudyPlan(R"({"kgp": "study/1", "tasks": ["obstacle", "wall"], "methods": ["tree"], "seeds": 1,
                             "settings": ["evolution.generations=2", "a=1", "world={\"size\": [1, 1]}"]})",
                         "studies/p.json", &plan, &ds));
  CHECK(plan.ownSettings == 3);
  plan.settings.push_back("b=2");  // as kgp batch --set adds it: not the plan's
  std::vector<BatchRun> runs = ExpandPlan(plan);
  CHECK(runs[1].planPath == "/tasks/1");
  base::Diagnostics load = {base::PathError("/a", "unknown key 'a'"), base::PathError("/world/size", "bad size"),
                            base::PathError("/b", "unknown key 'b'"), base::PathError("/evolution/population", "small"),
                            base::TextError(1, 1, "invalid JSON")};
  AddressSettingErrors(plan, runs[0], &load);
  CHECK(base::FormatDiagnostic("obstacle_tree.json", load[0]) == "studies/p.json: /settings/1: unknown key 'a'");
  CHECK(base::FormatDiagnostic("obstacle_tree.json", load[1]) == "studies/p.json: /settings/2: /world/size: bad size");
  CHECK(base::FormatDiagnostic("obstacle_tree.json", load[2]) == "obstacle_tree.json: /b: unknown key 'b'");
  CHECK(base::FormatDiagnostic("obstacle_tree.json", load[3]) == "obstacle_tree.json: /evolution/population: small");
  CHECK(base::FormatDiagnostic("obstacle_tree.json", load[4]) == "obstacle_tree.json:1:1: invalid JSON");
  CHECK(FirstError(R"({"kgp": "study/1", "tasks": ["wall"], "settings": ["name=x", "a..b=1"]})") ==
        "studies/p.json: /settings/1: expected key.path=value, found 'a..b=1'");
}

TEST_CASE("batch.json is read with every field's type checked", "[batch]") {
  StudyPlan plan = PaperPlan();
  plan.seeds = 1;
  std::vector<BatchRun> runs = ExpandPlan(plan);
  const base::Json good = BatchJson(plan, runs, std::vector<int>(runs.size(), 100));
  auto error = [&](const std::string& pointer, const base::Json& value) {
    base::Json doc = good;
    doc[base::Json::json_pointer(pointer)] = value;
    std::vector<BatchEntry> entries;
    base::Diagnostics ds;
    if (ParseBatchJson(doc, &entries, &ds)) return std::string();
    REQUIRE(!ds.empty());
    return base::FormatDiagnostic("batch.json", ds[0]);
  };
  CHECK(error("/name", "paper").empty());
  CHECK(error("/runs/1/index", "1") == "batch.json: /runs/1/index: expected an integer, found a string");
  CHECK(error("/runs/1/index", 7) == "batch.json: /runs/1/index: expected 1 (runs are listed in index order), found 7");
  CHECK(error("/runs/0/seed", -1) == "batch.json: /runs/0/seed: value -1 is out of range [0, 18446744073709551615]");
  CHECK(error("/runs/0/generations", 1e10) == "batch.json: /runs/0/generations: value 10000000000 is out of range [1, 100000000]");
  CHECK(error("/runs/0/seed_index", 4294967296) == "batch.json: /runs/0/seed_index: value 4294967296 is out of range [0, 99999]");
  CHECK(error("/runs/0/method", 3) == "batch.json: /runs/0/method: expected a string, found a number");
  CHECK(error("/runs/0/folder", "../elsewhere") ==
        "batch.json: /runs/0/folder: expected a folder inside the batch folder (a relative path without '.' or '..'), "
        "found '../elsewhere'");
  CHECK(error("/seeds", "ten") == "batch.json: /seeds: expected an integer, found a string");
  CHECK(error("/settings", base::Json::array({1})) == "batch.json: /settings/0: expected a string, found a number");
  // Names from file names are only shown: bytes that are not UTF-8 are escaped, never thrown on.
  plan.name = "caf\xE9";
  CHECK(BatchJson(plan, runs, {})["name"] == "caf\\xE9");
}
