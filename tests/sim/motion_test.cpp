#include <catch2/catch.hpp>

#include <cmath>

#include "core/base/det_math.h"
#include "core/base/rng.h"
#include "core/sim/world.h"
#include "tests/sim/sim_test_util.h"

using namespace kgp::sim;
using namespace kgp::sim::testing;

namespace {

void Drive(World& world, MotorCommand command, int steps) {
  for (int i = 0; i < steps; ++i) {
    for (std::size_t r = 0; r < world.RobotCount(); ++r) world.SetMotors(world.RobotAt(r), command);
    world.Step();
  }
}

}  // namespace

TEST_CASE("driving straight at +5/+5 covers 40 mm per simulated second", "[sim][motion]") {
  World world(EmptyArena({200, 500}, 0), 1);
  Drive(world, {5, 5}, 50);  // 5 s
  const RobotState& r = world.Robot(world.RobotAt(0));
  CHECK(r.pose.pos.x == Approx(200 + 5 * 40).margin(1e-9));
  CHECK(r.pose.pos.y == Approx(500).margin(1e-9));
  CHECK(r.distance == Approx(200).margin(1e-9));
  CHECK(r.collisions == 0);
}

TEST_CASE("spinning at -5/+5 turns at the rate the wheel base implies", "[sim][motion]") {
  World world(EmptyArena({500, 500}, 0), 1);
  Drive(world, {-5, 5}, 10);  // 1 s
  const RobotState& r = world.Robot(world.RobotAt(0));
  const double rate = (40.0 - -40.0) / 53.0;  // rad/s
  CHECK(r.pose.heading == Approx(rate * 1.0).margin(1e-9));
  CHECK(r.pose.pos.x == Approx(500).margin(1e-9));
  CHECK(r.pose.pos.y == Approx(500).margin(1e-9));
}

TEST_CASE("commands are clamped to the maximum command", "[sim][motion]") {
  World world(EmptyArena({200, 500}, 0), 1);
  Drive(world, {50, 50}, 10);
  CHECK(world.Robot(world.RobotAt(0)).pose.pos.x == Approx(200 + 80).margin(1e-9));
}

TEST_CASE("a robot driving into a wall stops there and counts collisions", "[sim][motion]") {
  World world(EmptyArena({900, 500}, 0), 1);
  Drive(world, {10, 10}, 40);
  const RobotState& r = world.Robot(world.RobotAt(0));
  CHECK(r.pose.pos.x <= 1000 - 27.5 + 0.2);
  CHECK(r.pose.pos.x >= 1000 - 27.5 - 1.0);
  CHECK(r.collisions >= 25);
  CHECK(r.collided);
  CHECK(r.sensors.ir[2] == 1023);
  Drive(world, {-5, -5}, 10);
  CHECK_FALSE(world.Robot(world.RobotAt(0)).collided);
}

TEST_CASE("random driving never puts a robot inside a wall or another body", "[sim][motion]") {
  WorldDef def;
  def.size = {600, 600};
  def.objects.push_back(Brick({300, 300}, {120, 30}, 30));
  def.objects.push_back(Brick({150, 450}, {20, 50}));
  ObjectDef cork;
  cork.type = ObjectType::kCork;
  cork.pos = {450, 150};
  def.objects.push_back(cork);
  ObjectDef box;
  box.type = ObjectType::kBox;
  box.pos = {450, 450};
  box.size = {60, 60};
  def.objects.push_back(box);
  def.robots = {{{100, 100}, 0}, {{500, 300}, 90}, {{200, 250}, 180}};
  World world(def, 11);
  kgp::base::Rng rng(99);
  double worst = 0;
  const int kSteps = 100000;
  for (int step = 0; step < kSteps; ++step) {
    for (std::size_t r = 0; r < world.RobotCount(); ++r) {
      double left = kgp::base::UniformReal(rng, -10, 10);
      double right = kgp::base::UniformReal(rng, -10, 10);
      world.SetMotors(world.RobotAt(r), {left, right});
    }
    world.Step();
    for (std::size_t r = 0; r < world.RobotCount(); ++r) {
      RobotId id = world.RobotAt(r);
      double c = world.ClearanceAt(id, world.Robot(id).pose.pos, 5);
      if (c < worst) worst = c;
    }
  }
  INFO("deepest overlap " << worst << " mm");
  // Box2D 2.4.1 makes a contact only once bodies overlap, so two robots closing during one
  // sub-step (at most 1 mm each) can overlap by up to ~2 mm before the solver pushes back.
  CHECK(worst > -1.5);
  CHECK(world.Counters().physicsSteps > 0);
  CHECK(world.Counters().physicsSteps < kSteps);
}

TEST_CASE("a robot pushing a box moves it, and the box stops when no longer pushed", "[sim][motion]") {
  WorldDef def = EmptyArena({300, 500}, 0);
  ObjectDef box;
  box.type = ObjectType::kBox;
  box.pos = {300 + 27.5 + 30 + 5, 500};
  box.size = {60, 60};
  def.objects.push_back(box);
  World world(def, 1);
  ObjectId boxId = world.Objects()[0];
  const double startX = world.FindObject(boxId)->pos.x;
  Drive(world, {5, 5}, 50);  // 5 s at 40 mm/s, pushing against the box's floor friction
  double pushedX = world.FindObject(boxId)->pos.x;
  CHECK(pushedX > startX + 100);
  CHECK(world.Robot(world.RobotAt(0)).collisions > 30);
  Drive(world, {-5, -5}, 5);  // back off
  Drive(world, {0, 0}, 5);
  double restX = world.FindObject(boxId)->pos.x;
  CHECK(restX - pushedX < 10);  // slides a little at most
  Drive(world, {0, 0}, 20);
  CHECK(world.FindObject(boxId)->pos.x == restX);  // at rest
}

TEST_CASE("with max_acceleration a wheel's speed changes by at most that much per second", "[sim][motion]") {
  WorldDef def = EmptyArena({200, 500}, 0);
  def.khepera.maxAcceleration = 400;  // mm/s²: 40 mm/s per 100 ms step, 5 command units
  World world(def, 1);
  auto wheels = [&] { return world.Robot(world.RobotAt(0)).wheelSpeed[0]; };
  const double expected[] = {40, 80, 80, 40, 0, -40, -80, -80};
  for (int i = 0; i < 8; ++i) {
    Drive(world, i < 3 ? MotorCommand{10, 10} : MotorCommand{-10, -10}, 1);
    CHECK(wheels() == Approx(expected[i]).margin(1e-9));
    CHECK(world.Robot(world.RobotAt(0)).wheelSpeed[1] == wheels());
  }
  // 0.1 s at each of the speeds above: 4 + 8 + 8 + 4 + 0 - 4 - 8 - 8 mm.
  CHECK(world.Robot(world.RobotAt(0)).pose.pos.x == Approx(204).margin(1e-9));

  // Reversing every step, as an exploit of instant reversal would, goes nowhere fast.
  def.khepera.maxAcceleration = 200;
  World jitter(def, 1);
  for (int i = 0; i < 40; ++i) Drive(jitter, i % 2 == 0 ? MotorCommand{10, 10} : MotorCommand{-10, -10}, 1);
  const RobotState& r = jitter.Robot(jitter.RobotAt(0));
  CHECK(std::fabs(r.wheelSpeed[0]) <= 20 + 1e-9);
  CHECK(r.distance < 0.1 * 40 * 20 + 1e-9);  // never faster than 20 mm/s, against 80 without the limit
}

TEST_CASE("motor noise varies wheel speeds within ±5 %", "[sim][motion]") {
  WorldDef def = EmptyArena({100, 500}, 0);
  def.noise.motor = 0.05;
  World world(def, 5);
  for (int i = 0; i < 100; ++i) {
    world.SetMotors(world.RobotAt(0), {5, 5});
    world.Step();
    const RobotState& r = world.Robot(world.RobotAt(0));
    CHECK(r.wheelSpeed[0] >= 40 * 0.95);
    CHECK(r.wheelSpeed[0] < 40 * 1.05);
    CHECK(r.wheelSpeed[1] >= 40 * 0.95);
    CHECK(r.wheelSpeed[1] < 40 * 1.05);
  }
}
