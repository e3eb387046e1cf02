// The analytic contact model (core/sim/detail/contact.h): a robot against walls, corners and
// static obstacles, without Box2D.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/base/det_math.h"
#include "core/sim/detail/contact.h"
#include "core/sim/world.h"
#include "tests/sim/sim_test_util.h"

using namespace kgp::sim;
using namespace kgp::sim::testing;

namespace {

constexpr double kRadius = 27.5;

ObjectDef Cork(Vec2 pos, double radius) {
  ObjectDef o;
  o.type = ObjectType::kCork;
  o.pos = pos;
  o.radius = radius;
  return o;
}

// Drives every robot with `command` for `steps` steps and returns the smallest clearance of
// robot 0 to walls and objects seen after any step (negative = overlap).
double Drive(World& world, MotorCommand command, int steps) {
  double closest = 1e9;
  for (int i = 0; i < steps; ++i) {
    for (std::size_t r = 0; r < world.RobotCount(); ++r) world.SetMotors(world.RobotAt(r), command);
    world.Step();
    RobotId id = world.RobotAt(0);
    closest = std::fmin(closest, world.ClearanceAt(id, world.Robot(id).pose.pos, 100));
  }
  return closest;
}

const RobotState& First(const World& world) { return world.Robot(world.RobotAt(0)); }

}  // namespace

TEST_CASE("a robot driven into a wall stops touching it, without Box2D", "[sim][contact]") {
  World world(EmptyArena({900, 500}, 0), 1);
  double closest = Drive(world, {10, 10}, 40);
  CHECK(First(world).pose.pos.x == 1000 - kRadius);  // exactly touching
  CHECK(First(world).pose.pos.y == 500);
  CHECK(First(world).pose.heading == 0);
  CHECK(closest >= -1e-9);
  CHECK(First(world).collided);
  CHECK(First(world).collisions >= 25);
  CHECK(world.Counters().physicsSteps == 0);
  CHECK(world.Counters().contactRobotSteps > 0);
  Drive(world, {-5, -5}, 10);
  CHECK_FALSE(First(world).collided);
}

TEST_CASE("a robot driven into a corner ends in it, touching both walls", "[sim][contact]") {
  World world(EmptyArena({800, 800}, 40), 1);
  double closest = Drive(world, {10, 10}, 100);
  CHECK(First(world).pose.pos.x == 1000 - kRadius);
  CHECK(First(world).pose.pos.y == 1000 - kRadius);
  CHECK(closest >= -1e-9);
}

TEST_CASE("a robot driven at a grazing angle slides along the wall at its speed along it", "[sim][contact]") {
  const double angleDeg = 10;
  World world(EmptyArena({100, 1000 - kRadius - 5}, angleDeg), 1);
  const double x0 = First(world).pose.pos.x;
  double closest = Drive(world, {10, 10}, 30);  // 80 mm/s for 3 s
  const RobotState& r = First(world);
  CHECK(r.pose.pos.y == 1000 - kRadius);
  // Only the component of each move along the wall is kept.
  CHECK(r.pose.pos.x - x0 == Approx(80 * 3 * std::cos(angleDeg * kgp::base::kDegToRad)).epsilon(1e-9));
  CHECK(r.pose.heading == Approx(angleDeg * kgp::base::kDegToRad).margin(1e-12));
  CHECK(closest >= -1e-9);
  CHECK(r.collided);
}

TEST_CASE("a robot driving along a wall without touching it moves exactly as in open space", "[sim][contact]") {
  // Within reach of the wall (so the contact path is taken) but never touching it.
  World nearWall(EmptyArena({100, 1000 - kRadius - 0.75}, 0), 7);
  World open(EmptyArena({100, 500}, 0), 7);
  for (World* w : {&nearWall, &open}) Drive(*w, {7, 3}, 1);  // a slight right turn, away from it
  for (World* w : {&nearWall, &open}) Drive(*w, {6, 6}, 20);
  CHECK(nearWall.Counters().contactRobotSteps > 0);
  CHECK(open.Counters().contactRobotSteps == 0);
  CHECK(First(nearWall).pose.pos.x == First(open).pose.pos.x);
  CHECK(First(nearWall).pose.heading == First(open).pose.heading);
  CHECK(First(open).pose.pos.y - 500 == Approx(First(nearWall).pose.pos.y - (1000 - kRadius - 0.75)).margin(1e-9));
}

TEST_CASE("a robot driven at a cork stops touching it, and slides round it when off-centre", "[sim][contact]") {
  WorldDef def = EmptyArena({300, 500}, 0);
  def.objects.push_back(Cork({500, 500}, 15));
  World headOn(def, 1);
  double closest = Drive(headOn, {8, 8}, 60);
  CHECK(First(headOn).pose.pos.x == Approx(500 - 15 - kRadius).margin(1e-9));
  CHECK(First(headOn).pose.pos.y == 500);
  CHECK(closest >= -1e-9);
  def.robots[0].pos = {300, 490};
  World offCentre(def, 1);
  closest = Drive(offCentre, {8, 8}, 80);
  // Pushed aside until its path passed tangent to the cork, then straight on.
  CHECK(First(offCentre).pose.pos.x > 500 + 15 + kRadius);
  CHECK(First(offCentre).pose.pos.y == Approx(500 - 15 - kRadius).margin(0.01));
  CHECK(closest >= -1e-9);
  CHECK(First(offCentre).collisions > 0);
}

TEST_CASE("random driving among rotated bricks never overlaps them and never needs Box2D", "[sim][contact]") {
  WorldDef def = EmptyArena({500, 500}, 0);
  def.objects.push_back(Brick({300, 300}, {120, 20}, 30));
  def.objects.push_back(Brick({700, 650}, {40, 200}, -20));
  def.objects.push_back(Brick({500, 850}, {300, 10}, 5));
  def.objects.push_back(Cork({750, 250}, 20));
  def.noise = {0.05, 0.1, 0.05};
  World world(def, 3);
  kgp::base::Rng rng = kgp::base::MakeRng(11, "drive");
  double closest = 1e9;
  for (int i = 0; i < 300; ++i) {
    double left = kgp::base::UniformNoise(rng, -10, 10), right = kgp::base::UniformNoise(rng, -10, 10);
    if (i % 50 < 30) left = right = 10;  // long straight runs reach the obstacles
    closest = std::fmin(closest, Drive(world, {left, right}, 10));
  }
  CHECK(closest >= -1e-9);
  CHECK(world.Counters().physicsSteps == 0);
  CHECK(world.Counters().contactRobotSteps > 100);
  CHECK(First(world).collisions > 10);
}

TEST_CASE("a disc pushed into a gap narrower than itself ends touching, not overlapping", "[sim][contact]") {
  // Two bricks 40 mm apart: the disc (55 mm) driven up into the gap meets both inner corners.
  Solid left, right;
  left.rect = {{100, 100}, {10, 50}, MakeRot(0)};
  right.rect = {{160, 100}, {10, 50}, MakeRot(0)};
  std::vector<Solid> solids = {left, right};
  const double touchingY = 50 - std::sqrt(kRadius * kRadius - 20 * 20);
  Vec2 previous = {130, touchingY - 1};
  Vec2 p = {130, touchingY + 2};
  CHECK(DeepestOverlap({1000, 1000}, kRadius, solids, previous) == 0);
  CHECK(DeepestOverlap({1000, 1000}, kRadius, solids, p) > 1);
  CHECK(ResolveStaticContacts({1000, 1000}, kRadius, solids, previous, &p));
  CHECK(DeepestOverlap({1000, 1000}, kRadius, solids, p) <= 1e-9);
  CHECK(p.y <= touchingY + 1e-9);
}

TEST_CASE("a disc placed inside a brick leaves it through the nearest face", "[sim][contact]") {
  Solid brick;
  brick.rect = {{100, 100}, {40, 10}, MakeRot(0)};
  std::vector<Solid> solids = {brick};
  Vec2 p = {110, 103};
  CHECK(ResolveStaticContacts({1000, 1000}, kRadius, solids, {110, 200}, &p));
  CHECK(p.x == 110);
  CHECK(p.y == Approx(110 + kRadius).margin(1e-9));
}
