#include <catch2/catch.hpp>

#include <cmath>

#include "core/base/det_math.h"
#include "core/sim/world.h"
#include "tests/sim/sim_test_util.h"

using namespace kgp::sim;
using namespace kgp::sim::testing;

namespace {

// The real robot's curve (docs/simulator.md): gap in mm from the body to a flat wall head-on.
struct CurveSample {
  double gap;
  int value;
};
const CurveSample kCurve[] = {{10, 1023}, {15, 1023}, {17, 1000}, {19, 940}, {21, 830}, {23, 710},
                              {25, 520},  {27, 340},  {29, 300},  {31, 210}, {33, 140}, {35, 100},
                              {37, 60},   {39, 48},   {41, 30},   {43, 24},  {50, 0},   {70, 0}};

// Places the robot so that sensor `i` faces the right-hand wall (x = 1000) squarely, with the
// body `gap` mm from it, and returns the reading of sensor i.
int ReadingFacingWall(World& world, int i, double gap) {
  double facing = SensorMountAt(i).facingDeg;
  world.SetRobotPose(world.RobotAt(0), {1000 - 27.5 - gap, 500}, -facing);
  return world.Robot(world.RobotAt(0)).sensors.ir[i];
}

}  // namespace

TEST_CASE("IR readings follow the real robot's curve for a wall head-on", "[sim][sensors]") {
  World world(EmptyArena(), 1);
  for (const CurveSample& c : kCurve) {
    double sum = 0;
    for (int i = 0; i < kSensorCount; ++i) {
      int v = ReadingFacingWall(world, i, c.gap);
      INFO("sensor " << i << " gap " << c.gap);
      CHECK(std::abs(v - c.value) <= 1);  // exact up to rounding to an integer reading
      sum += v;
    }
    CHECK(std::fabs(sum / kSensorCount - c.value) <= 1.0);
  }
}

TEST_CASE("IR readings stay within the noise band with noise on", "[sim][sensors]") {
  WorldDef def = EmptyArena();
  def.noise = NoiseDef{};
  World world(def, 7);
  for (const CurveSample& c : kCurve) {
    for (int trial = 0; trial < 50; ++trial) {
      int v = ReadingFacingWall(world, 2, c.gap);
      INFO("gap " << c.gap << " value " << v);
      if (c.value < 7) {
        CHECK(v >= 0);
        CHECK(v <= 6);
      } else if (c.value >= 1023) {
        CHECK(v == 1023);
      } else {
        CHECK(v >= std::floor(c.value * 0.9) - 1);
        CHECK(v <= std::ceil(c.value * 1.1) + 1);
      }
    }
  }
}

TEST_CASE("IR sees other robots, bricks and corks but not lamps", "[sim][sensors]") {
  WorldDef def = EmptyArena({300, 500}, 0);
  World world(def, 1);
  RobotId robot = world.RobotAt(0);
  auto front = [&] { return world.Robot(robot).sensors.ir[2]; };
  CHECK(front() == 0);
  ObjectId lamp = world.AddObject(Lamp({300 + 27.5 + 20, 500}));
  CHECK(front() == 0);
  world.RemoveObject(lamp);
  ObjectDef cork;
  cork.type = ObjectType::kCork;
  cork.pos = {300 + 27.5 + 20 + 8, 505};
  ObjectId c = world.AddObject(cork);
  CHECK(front() > 300);
  world.RemoveObject(c);
  RobotId other = world.AddRobot({{300 + 55 + 25, 500}, 180});
  CHECK(front() > 300);
  CHECK(world.Robot(other).sensors.ir[2] > 300);  // and it sees us
}

TEST_CASE("light readings follow the lamp model", "[sim][sensors]") {
  // Sensor 2 faces +x; a lamp straight ahead at distance d from the sensor.
  const Vec2 robot{300, 500};
  const Vec2 sensor{robot.x + 24.5, robot.y + 5.5};
  struct Case {
    double d;
    int expected;
  };
  const Case cases[] = {{0, 50}, {50, 140}, {100, 230}, {150, 320}, {200, 410}, {250, 500}, {400, 500}};
  for (const Case& c : cases) {
    WorldDef def = EmptyArena(robot, 0);
    def.objects.push_back(Lamp({sensor.x + c.d, sensor.y}));
    World world(def, 1);
    INFO("distance " << c.d);
    CHECK(std::abs(world.Robot(world.RobotAt(0)).sensors.light[2] - c.expected) <= 1);
  }
  // 30 degrees off the axis at 100 mm: 500 - 450 cos(45°) (150 / 250).
  {
    WorldDef def = EmptyArena(robot, 0);
    double a = 30 * kgp::base::kDegToRad;
    def.objects.push_back(Lamp({sensor.x + 100 * kgp::base::Cos(a), sensor.y + 100 * kgp::base::Sin(a)}));
    World world(def, 1);
    double expected = 500 - 450 * std::cos(45 * kgp::base::kDegToRad) * 150.0 / 250.0;
    CHECK(std::abs(world.Robot(world.RobotAt(0)).sensors.light[2] - expected) <= 1);
  }
  // 70 degrees off the axis: outside the ±60° field of view.
  {
    WorldDef def = EmptyArena(robot, 0);
    double a = 70 * kgp::base::kDegToRad;
    def.objects.push_back(Lamp({sensor.x + 100 * kgp::base::Cos(a), sensor.y + 100 * kgp::base::Sin(a)}));
    World world(def, 1);
    CHECK(world.Robot(world.RobotAt(0)).sensors.light[2] == 500);
  }
}

TEST_CASE("light noise stays within ±5 %, and occlusion is an option", "[sim][sensors]") {
  WorldDef def = EmptyArena({300, 500}, 0);
  def.noise = NoiseDef{};
  def.objects.push_back(Lamp({300 + 24.5 + 100, 505.5}));
  World world(def, 3);
  for (int i = 0; i < 200; ++i) {
    world.SetRobotPose(world.RobotAt(0), {300, 500}, 0);
    int v = world.Robot(world.RobotAt(0)).sensors.light[2];
    CHECK(v >= std::floor(230 * 0.95) - 1);
    CHECK(v <= std::ceil(230 * 1.05) + 1);
  }
  WorldDef blocked = EmptyArena({300, 500}, 0);
  blocked.objects.push_back(Lamp({300 + 24.5 + 100, 505.5}));
  blocked.objects.push_back(Brick({300 + 24.5 + 50, 505.5}, {10, 80}));
  World open(blocked, 1);
  CHECK(open.Robot(open.RobotAt(0)).sensors.light[2] < 300);
  blocked.lightOcclusion = true;
  World occluded(blocked, 1);
  CHECK(occluded.Robot(occluded.RobotAt(0)).sensors.light[2] == 500);
}
