#include <catch2/catch.hpp>

#include <memory>
#include <string>
#include <vector>

#include "core/base/diagnostic.h"
#include "core/exp/behaviour.h"
#include "core/exp/controller_file.h"
#include "core/exp/experiment.h"
#include "core/sim/controller.h"
#include "core/sim/sim_run.h"
#include "core/sim/world.h"
#include "tests/exp/exp_test_util.h"
#include "tests/sim/sim_test_util.h"

using namespace kgp;
using namespace kgp::exp;

namespace {

// Hand-written tree programs (motor divisor 100: 500 -> 5 units).
// Forward at 5 units, straight back when the front sensors see something: forward-backup.
const char kBounce[] =
    "(m1 (IFLTE (Add s2 s3) 600 500 (Sub 0 500)))\n"
    "(m2 (IFLTE (Add s2 s3) 600 500 (Sub 0 500)))\n";
// Keeps a wall on its left: spins right when blocked ahead, bears left when the wall is far,
// right when it is too close.
const char kWallFollower[] =
    "(m1 (IFLTE (Add s2 s3) 300 (IFLTE (Add s0 s1) 200 400 500) 400))\n"
    "(m2 (IFLTE (Add s2 s3) 300 (IFLTE (Add s0 s1) 200 500 (IFLTE (Add s0 s1) 1200 500 200)) (Sub 0 400)))\n";
// Cruises at 4 units and turns away from the brighter side (lower light values).
const char kLightAvoider[] =
    "(m1 (Add 400 (Sub (Add l3 (Add l4 l5)) (Add l0 (Add l1 l2)))))\n"
    "(m2 (Add 400 (Sub (Add l0 (Add l1 l2)) (Add l3 (Add l4 l5)))))\n";

// A controller by spec: "braitenberg", "constant:L,R", or tree program text.
std::unique_ptr<sim::Controller> Make(const std::string& spec) {
  if (spec.find('(') == std::string::npos) {
    std::string error;
    std::unique_ptr<sim::Controller> c = sim::MakeBuiltinController(spec, &error);
    REQUIRE(c);
    return c;
  }
  ControllerDef def;
  def.method = "tree";
  def.motorDivisor = 100;
  def.program = spec;
  base::Diagnostics ds;
  std::unique_ptr<sim::Controller> c = MakeProgramController(def, 10, &ds);
  REQUIRE(c);
  return c;
}

BehaviourReport Measure(const sim::WorldDef& def, const std::string& spec, std::int64_t steps = 2000,
                        std::uint64_t seed = 1) {
  sim::World world(def, seed);
  std::vector<std::unique_ptr<sim::Controller>> controllers;
  controllers.push_back(Make(spec));
  while (controllers.size() < world.RobotCount()) controllers.push_back(sim::MakeBraitenberg());
  std::unique_ptr<sim::Controller> probe = Make(spec);
  return MeasureBehaviour(world, controllers, *probe, steps);
}

// The test world and task kind of an asset experiment (e.g. "wall" -> wall_tree.json).
struct TaskWorld {
  sim::WorldDef world;
  TaskKind kind;
};

TaskWorld AssetTask(const std::string& task) {
  ExperimentDef def = testing::LoadAsset(task + "_tree");
  REQUIRE(def.testWorlds.size() == 1);
  return {def.testWorlds[0], def.task.behaviour};
}

std::string LoadError(const std::string& task) {
  const std::string text = R"({"kgp": "experiment/1", "world": {"kgp": "world/1", "robots": [{"pos": [500, 500]}]},
    "task": )" + task + "}";
  ExperimentDef def;
  base::Diagnostics ds;
  if (LoadExperiment(text, "e.json", testing::ReadFromRepo, {}, &def, &ds)) return "";
  REQUIRE(!ds.empty());
  return base::FormatDiagnostic("e.json", ds[0]);
}

}  // namespace

TEST_CASE("task kinds: names round-trip, others are rejected", "[exp][behaviour]") {
  for (TaskKind k : {TaskKind::kNone, TaskKind::kObstacle, TaskKind::kWall, TaskKind::kLight}) {
    TaskKind parsed = TaskKind::kNone;
    CHECK(ParseTaskKind(TaskKindName(k), &parsed));
    CHECK(parsed == k);
  }
  TaskKind parsed = TaskKind::kWall;
  CHECK_FALSE(ParseTaskKind("obstacles", &parsed));
  CHECK_FALSE(ParseTaskKind("", &parsed));
  CHECK(parsed == TaskKind::kWall);
}

TEST_CASE("metrics: a blind circler in an empty arena", "[exp][behaviour]") {
  // 10 and 4 units: wheels at 80 and 32 mm/s on a 53 mm base -> 0.906 rad/s = 51.9 deg/s,
  // a circle of 62 mm radius at 56 mm/s.
  const BehaviourMetrics m = Measure(sim::testing::EmptyArena(), "constant:10,4").metrics;
  CHECK(m.steps == 2000);
  CHECK(m.meanSpeed == Approx(56).epsilon(0.02));
  CHECK(m.meanAbsTurnRate == Approx(51.9).epsilon(0.02));
  CHECK(m.turnConsistency > 0.99);
  CHECK(m.netTurns == Approx(-2000 * 0.1 * 51.9 / 360).epsilon(0.02));  // left faster: clockwise
  CHECK(m.forwardFraction == 1);
  CHECK(m.collisionFraction == 0);
  CHECK(m.reversalsPerMinute == 0);
  CHECK(m.coverage < 0.03);
  CHECK(m.meanIrSum == 0);
  CHECK(m.litFraction == 0);
  CHECK(m.meanClearance == Approx(kClearanceHorizonMm));
  CHECK(m.ir.changedFraction == 0);
  CHECK(m.light.changedFraction == 0);
}

TEST_CASE("metrics: straight into a wall, backing, and the Braitenberg avoider's sensing", "[exp][behaviour]") {
  const sim::WorldDef arena = sim::testing::EmptyArena({500, 500}, 0);
  const BehaviourMetrics forward = Measure(arena, "constant:10,10", 500).metrics;
  CHECK(forward.collisionFraction > 0.8);  // ~450 mm to the wall at 80 mm/s: 56 steps
  CHECK(forward.stillFraction > 0.8);
  CHECK(forward.meanIrSum > 1000);
  const BehaviourMetrics back = Measure(arena, "constant:-5,-5", 100).metrics;
  CHECK(back.backwardFraction == 1);
  CHECK(back.forwardFraction == 0);
  const BehaviourMetrics b = Measure(AssetTask("obstacle").world, "braitenberg").metrics;
  CHECK(b.ir.changedFraction == 1);
  CHECK(b.ir.steerAwayFraction == 1);
  CHECK(b.light.changedFraction == 0);
  const BehaviourMetrics l = Measure(AssetTask("light").world, kLightAvoider).metrics;
  CHECK(l.light.changedFraction == 1);
  CHECK(l.light.steerAwayFraction == 1);
  CHECK(l.ir.changedFraction == 0);
}

TEST_CASE("metrics: probing does not change the run, and runs repeat exactly", "[exp][behaviour]") {
  const sim::WorldDef def = AssetTask("obstacle").world;
  sim::World world(def, 7);
  std::vector<std::unique_ptr<sim::Controller>> controllers;
  controllers.push_back(sim::MakeBraitenberg());  // keeps state between steps
  const sim::SimSummary plain = sim::RunSimulation(world, controllers, 1500);
  const BehaviourReport a = Measure(def, "braitenberg", 1500, 7), b = Measure(def, "braitenberg", 1500, 7);
  CHECK(a.summary.stateHash == plain.stateHash);
  CHECK(base::DumpJson(MetricsToJson(a.metrics)) == base::DumpJson(MetricsToJson(b.metrics)));
  CHECK(a.metrics.distance == plain.robots[0].distance);
  CHECK(a.metrics.coverage == plain.robots[0].coverage);
}

// The validation table of docs/behaviour.md: hand-written controllers whose type is known,
// on the asset experiments' test worlds, for three noise seeds.
TEST_CASE("classifier: hand-written controllers get their known types", "[exp][behaviour]") {
  struct Row {
    const char* task;
    std::string controller;
    int type;
  };
  const std::vector<Row> rows = {
      {"obstacle", "constant:10,10", 1},  {"obstacle", "constant:10,4", 1}, {"obstacle", "constant:-5,-5", 1},
      {"obstacle", kBounce, 2},           {"obstacle", "braitenberg", 3},   {"wall", "constant:10,10", 1},
      {"wall", "constant:10,4", 1},       {"wall", kBounce, 1},             {"wall", "braitenberg", 2},
      {"wall", kWallFollower, 3},         {"light", "constant:10,10", 1},   {"light", "constant:10,4", 1},
      {"light", "braitenberg", 1},        {"light", kLightAvoider, 3},
  };
  for (const Row& row : rows) {
    const TaskWorld tw = AssetTask(row.task);
    for (std::uint64_t seed : {1, 2, 3}) {
      const BehaviourMetrics m = Measure(tw.world, row.controller, 2000, seed).metrics;
      const Behaviour b = ClassifyBehaviour(tw.kind, m);
      INFO(row.task << " seed " << seed << ": " << row.controller << " -> " << b.reason);
      CHECK(b.type == row.type);
      CHECK(!b.reason.empty());
    }
  }
}

TEST_CASE("classifier: each rule on hand-made metrics", "[exp][behaviour]") {
  BehaviourMetrics good;
  good.meanSpeed = 40;
  good.coverage = 0.3;
  good.forwardFraction = 0.95;
  good.ir = {1, 10, 1};
  good.light = {1, 10, 1};
  good.wallBandFraction = 0.8;
  CHECK(ClassifyBehaviour(TaskKind::kObstacle, good).type == 3);
  CHECK(ClassifyBehaviour(TaskKind::kWall, good).type == 3);
  CHECK(ClassifyBehaviour(TaskKind::kLight, good).type == 3);
  CHECK(ClassifyBehaviour(TaskKind::kNone, good).type == 0);

  BehaviourMetrics blind = good;
  blind.ir.changedFraction = 0.01;
  CHECK(ClassifyBehaviour(TaskKind::kObstacle, blind).type == 1);
  CHECK(ClassifyBehaviour(TaskKind::kWall, blind).type == 1);
  CHECK(ClassifyBehaviour(TaskKind::kLight, blind).type == 3);  // light task: IR does not matter

  BehaviourMetrics m = good;
  m.collisionFraction = 0.1;  // bounces
  CHECK(ClassifyBehaviour(TaskKind::kObstacle, m).type == 2);
  CHECK(ClassifyBehaviour(TaskKind::kWall, m).type == 2);
  m.collisionFraction = 0.6;  // pinned
  CHECK(ClassifyBehaviour(TaskKind::kObstacle, m).type == 1);
  CHECK(ClassifyBehaviour(TaskKind::kWall, m).type == 1);
  m = good;
  m.coverage = 0.05;  // in place
  m.turnConsistency = 0.95;
  CHECK(ClassifyBehaviour(TaskKind::kObstacle, m).type == 2);
  CHECK(ClassifyBehaviour(TaskKind::kObstacle, m).reason.find("circles") != std::string::npos);
  CHECK(ClassifyBehaviour(TaskKind::kWall, m).type == 1);
  CHECK(ClassifyBehaviour(TaskKind::kLight, m).type == 2);
  m = good;
  m.wallBandFraction = 0.4;
  CHECK(ClassifyBehaviour(TaskKind::kWall, m).type == 2);
  m.wallBandFraction = 0.1;
  CHECK(ClassifyBehaviour(TaskKind::kWall, m).type == 1);
  m = good;
  m.litFraction = 0.3;
  CHECK(ClassifyBehaviour(TaskKind::kLight, m).type == 2);
  m = good;
  m.forwardFraction = 0.3;
  CHECK(ClassifyBehaviour(TaskKind::kObstacle, m).type == 2);
  CHECK(ClassifyBehaviour(TaskKind::kLight, m).type == 2);
}

TEST_CASE("experiments: task.behaviour is read, checked and resolved", "[exp][behaviour]") {
  for (const char* task : {"obstacle", "wall", "light"}) {
    for (const char* method : {"tree", "linear", "adf", "ma", "arl"}) {
      ExperimentDef def = testing::LoadAsset(std::string(task) + "_" + method);
      CHECK(std::string(TaskKindName(def.task.behaviour)) == task);
    }
  }
  const char kSource[] = R"({"source": "m1", "behaviour": )";
  CHECK(LoadError(std::string(kSource) + R"("wall"})").empty());
  CHECK(LoadError(R"({"source": "m1"})").empty());
  CHECK(LoadError(std::string(kSource) + R"("walls"})") ==
        "e.json: /task/behaviour: expected obstacle, wall, light or none, found \"walls\"");
  CHECK(LoadError(std::string(kSource) + "3}") == "e.json: /task/behaviour: expected a string, found a number");

  ExperimentDef def = testing::LoadAsset("light_arl");
  base::Json resolved = ResolvedExperimentJson(def);
  CHECK(resolved["task"]["behaviour"] == "light");
  ExperimentDef again;
  base::Diagnostics ds;
  REQUIRE(LoadExperiment(base::DumpJson(resolved), "x.json", testing::ReadFromRepo, {}, &again, &ds));
  CHECK(again.task.behaviour == TaskKind::kLight);
}

TEST_CASE("ClassifyChampion: a program on the experiment's test worlds", "[exp][behaviour]") {
  ChampionBehaviour result;
  base::Diagnostics ds;
  ExperimentDef wall = testing::LoadAsset("wall_tree");
  REQUIRE(ClassifyChampion(wall, kWallFollower, 2000, 1, &result, &ds));
  CHECK(result.type == 3);
  REQUIRE(result.worlds.size() == 1);
  CHECK(result.worlds[0].world == wall.testWorlds[0].name);
  CHECK(result.worlds[0].behaviour.type == 3);

  ExperimentDef obstacle = testing::LoadAsset("obstacle_tree");
  REQUIRE(ClassifyChampion(obstacle, kBounce, 2000, 1, &result, &ds));
  CHECK(result.type == 2);

  // The worst over the worlds; the training world when there are no test worlds.
  obstacle.testWorlds.push_back(sim::testing::EmptyArena());
  REQUIRE(ClassifyChampion(obstacle, kBounce, 2000, 1, &result, &ds));
  CHECK(result.worlds.size() == 2);
  CHECK(result.type == std::min(result.worlds[0].behaviour.type, result.worlds[1].behaviour.type));
  obstacle.testWorlds.clear();
  REQUIRE(ClassifyChampion(obstacle, kBounce, 500, 1, &result, &ds));
  CHECK(result.worlds.size() == 1);
  CHECK(result.worlds[0].world == obstacle.world.name);

  obstacle.task.behaviour = TaskKind::kNone;
  REQUIRE(ClassifyChampion(obstacle, kBounce, 200, 1, &result, &ds));
  CHECK(result.type == 0);

  CHECK(ds.empty());
  CHECK_FALSE(ClassifyChampion(wall, "(m1 (Add s0))\n(m2 s1)\n", 100, 1, &result, &ds));
  REQUIRE(!ds.empty());
  CHECK(ds[0].path == "/program");
}
