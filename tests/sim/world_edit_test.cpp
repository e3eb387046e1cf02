#include <catch2/catch.hpp>

#include "core/sim/world.h"
#include "tests/sim/sim_test_util.h"

using namespace kgp::sim;
using namespace kgp::sim::testing;

TEST_CASE("handles go stale after removal and never dangle", "[sim][edit]") {
  World world(EmptyArena(), 1);
  ObjectId a = world.AddObject(Brick({200, 200}, {20, 50}));
  ObjectId b = world.AddObject(Brick({300, 300}, {20, 50}));
  REQUIRE(world.FindObject(a));
  CHECK(world.RemoveObject(a));
  CHECK(world.FindObject(a) == nullptr);
  CHECK_FALSE(world.RemoveObject(a));
  CHECK_FALSE(world.MoveObject(a, {1, 1}, 0));
  ObjectId c = world.AddObject(Brick({400, 400}, {20, 50}));  // reuses a's slot
  CHECK(c.index == a.index);
  CHECK(c != a);
  CHECK(world.FindObject(a) == nullptr);
  CHECK(world.FindObject(c)->pos.x == 400);
  CHECK(world.Objects() == std::vector<ObjectId>{b, c});

  RobotId first = world.RobotAt(0);
  RobotId second = world.AddRobot({{700, 700}, 0});
  CHECK(world.RobotCount() == 2);
  CHECK(world.RemoveRobot(first));
  CHECK(world.FindRobot(first) == nullptr);
  CHECK_FALSE(world.SetMotors(first, {1, 1}));
  CHECK(world.RobotAt(0) == second);
  world.Step();  // still runs
}

TEST_CASE("objects added, moved and removed during a run change what robots sense", "[sim][edit]") {
  World world(EmptyArena({300, 500}, 0), 1);
  RobotId robot = world.RobotAt(0);
  for (int i = 0; i < 5; ++i) world.Step();
  CHECK(world.Robot(robot).sensors.ir[2] == 0);
  ObjectId brick = world.AddObject(Brick({400, 500}, {20, 200}));
  CHECK(world.Robot(robot).sensors.ir[2] == 0);  // 62.5 mm away: out of reach
  world.MoveObject(brick, {300 + 27.5 + 10 + 20, 500}, 0);  // gap 20 mm
  CHECK(world.Robot(robot).sensors.ir[2] == 885);
  world.SetMotors(robot, {5, 5});
  for (int i = 0; i < 20; ++i) world.Step();  // drives into it
  CHECK(world.Robot(robot).collisions > 0);
  world.RemoveObject(brick);
  CHECK(world.Robot(robot).sensors.ir[2] == 0);
  world.SetRobotPose(robot, {950, 500}, 0);
  CHECK(world.Robot(robot).sensors.ir[2] > 0);  // the right wall is near
}
