#include <catch2/catch.hpp>

#include "core/base/json.h"
#include "core/sim/sim_run.h"
#include "core/sim/world.h"
#include "core/sim/world_file.h"
#include "tests/sim/sim_test_util.h"

using namespace kgp;
using namespace kgp::sim;
using namespace kgp::sim::testing;

namespace {

WorldDef Crowded(double maxAcceleration = 0) {
  WorldDef def;
  base::Diagnostics ds;
  REQUIRE(ParseWorld(ReadText(SourcePath("assets/worlds/default.json")), &def, &ds));
  def.robots = {{{500, 600}, 0}, {{560, 330}, 180}, {{150, 850}, -45}};  // the second pushes the box
  def.khepera.maxAcceleration = maxAcceleration;
  return def;
}

void Run(World& world, int steps) {
  std::vector<std::unique_ptr<Controller>> controllers;
  for (std::size_t i = 0; i < world.RobotCount(); ++i) controllers.push_back(MakeBraitenberg());
  RunSimulation(world, controllers, steps);
}

}  // namespace

TEST_CASE("a restored world continues exactly like the original", "[sim][state]") {
  const double maxAcceleration = GENERATE(0.0, 400.0);  // with it, wheel speeds carry over steps
  World original(Crowded(maxAcceleration), 5);
  Run(original, 700);
  original.ResetPhysics();
  base::Json state = original.SaveState();
  // Through text, as a snapshot file would carry it.
  base::Json reread;
  base::Diagnostics ds;
  REQUIRE(base::ParseJson(state.dump(), &reread, &ds));
  Run(original, 1500);

  World restored(Crowded(maxAcceleration), 999);  // a different seed: the noise streams come from the state
  REQUIRE(restored.RestoreState(reread, "/world", &ds));
  Run(restored, 1500);
  CHECK(restored.StateHash() == original.StateHash());
  CHECK(restored.StepCount() == 2200);
}

TEST_CASE("restoring a state that does not fit the world fails cleanly", "[sim][state]") {
  World world(Crowded(), 1);
  base::Json state = world.SaveState();
  base::Json fewer = state;
  fewer["robots"].erase(0);
  base::Diagnostics ds;
  CHECK_FALSE(world.RestoreState(fewer, "/world", &ds));
  CHECK(ds.back().path == "/world/robots");
  base::Json broken = state;
  broken["robots"][1]["pose"] = "here";
  CHECK_FALSE(world.RestoreState(broken, "/world", &ds));
  CHECK(ds.back().path == "/world/robots/1/pose");
  CHECK(ds.back().message == "expected an array of 3 numbers, found a string");
  // A robot that is fine, then one that is not: neither is restored.
  base::Json late = state;
  late["robots"][0]["distance"] = 123.0;
  late["robots"][2]["ir"][7] = 1024;
  CHECK_FALSE(world.RestoreState(late, "/world", &ds));
  CHECK(ds.back().path == "/world/robots/2/ir/7");
  CHECK(ds.back().message == "value 1024 is out of range [0, 1023]");
  base::Json box = state;
  box["objects"][0]["velocity"] = {0, 0, 0};  // object 0 is not a box
  CHECK_FALSE(world.CheckState(box, "/world", &ds));
  CHECK(ds.back().path == "/world/objects/0/velocity");
  CHECK(ds.back().message == "unknown key 'velocity'");
  CHECK_FALSE(world.RestoreState(base::Json::array(), "/world", &ds));
  // The failed restores left the world as it was.
  CHECK(world.SaveState() == state);
}
