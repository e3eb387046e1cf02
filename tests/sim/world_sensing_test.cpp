// The sensing fast paths (culled rays, per-cell lists of obstacles and lamps, eight sensors at
// once) against a straightforward reference that casts every ray at every solid and looks at
// every lamp: the readings must be bit-identical, in random worlds and at awkward poses.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/base/det_math.h"
#include "core/base/hash.h"
#include "core/base/rng.h"
#include "core/sim/detail/world_impl.h"

using namespace kgp;
using namespace kgp::sim;

namespace {

// [SECTION] Random worlds ------------------------------------------------------------------------

double Uniform(base::Rng& rng, double lo, double hi) { return base::UniformReal(rng, lo, hi); }

ObjectDef RandomObject(base::Rng& rng, Vec2 arena, double maxRange) {
  const ObjectType types[] = {ObjectType::kBrick, ObjectType::kCork, ObjectType::kBox, ObjectType::kLamp,
                              ObjectType::kLightBox};
  ObjectDef o;
  o.type = types[base::UniformInt(rng, 5)];
  // Some objects stick out of the arena a little, as a loaded world's may.
  o.pos = {Uniform(rng, -20, arena.x + 20), Uniform(rng, -20, arena.y + 20)};
  o.size = {Uniform(rng, 5, 200), Uniform(rng, 5, 200)};
  o.angle = Uniform(rng, -180, 180);
  o.radius = Uniform(rng, 3, 40);
  o.range = Uniform(rng, 20, maxRange);
  o.intensity = Uniform(rng, 0.2, 2);
  return o;
}

// A world with objects and robots filled into the internals directly (sensing needs no
// physics), and the static grid built as World builds it.
struct TestWorld {
  WorldDef def;
  World::Impl impl;

  explicit TestWorld(const WorldDef& d) : def(d), impl(d) {
    for (std::size_t k = 0; k < def.objects.size(); ++k) {
      ObjectSlot o;
      o.def = def.objects[k];
      o.alive = true;
      o.solid = MakeSolid(o.def);
      o.solid.object = static_cast<int>(k);
      impl.objects.push_back(o);
    }
    for (const RobotDef& r : def.robots) {
      RobotSlot s;
      s.alive = true;
      s.state.pose = {r.pos, r.heading * base::kDegToRad};
      impl.robots.push_back(s);
    }
    impl.grid.Build(def.size, impl.objects);
  }
};

WorldDef RandomWorld(base::Rng& rng) {
  WorldDef def;
  // One world in ten is huge, with lamps that reach far (coarser cells for the lamps).
  const bool huge = base::UniformInt(rng, 10) == 0;
  const double side = huge ? 30000 : 1500;
  def.size = {Uniform(rng, 150, side), Uniform(rng, 150, side)};
  def.lightOcclusion = base::UniformInt(rng, 2) == 1;
  int objects = static_cast<int>(base::UniformInt(rng, 40));
  for (int i = 0; i < objects; ++i) def.objects.push_back(RandomObject(rng, def.size, huge ? 20000 : 400));
  int robots = 1 + static_cast<int>(base::UniformInt(rng, 4));
  for (int i = 0; i < robots; ++i)
    def.robots.push_back({{Uniform(rng, 0, def.size.x), Uniform(rng, 0, def.size.y)}, Uniform(rng, -180, 180)});
  return def;
}

// A pose anywhere, hugging a wall, in a corner, with a sensor on an object, or next to (or
// inside) an object.
Pose RandomPose(base::Rng& rng, const WorldDef& def) {
  Pose p;
  p.heading = Uniform(rng, -base::kPi, base::kPi);
  const Vec2 size = def.size;
  switch (base::UniformInt(rng, 5)) {
    case 0:
      p.pos = {Uniform(rng, 0, size.x), Uniform(rng, 0, size.y)};
      break;
    case 1: {
      double gap = Uniform(rng, 20, 90);
      bool vertical = base::UniformInt(rng, 2) == 1, far = base::UniformInt(rng, 2) == 1;
      p.pos = vertical ? Vec2{far ? size.x - gap : gap, Uniform(rng, 0, size.y)}
                       : Vec2{Uniform(rng, 0, size.x), far ? size.y - gap : gap};
      break;
    }
    case 2:
      p.pos = {base::UniformInt(rng, 2) ? Uniform(rng, 20, 90) : size.x - Uniform(rng, 20, 90),
               base::UniformInt(rng, 2) ? Uniform(rng, 20, 90) : size.y - Uniform(rng, 20, 90)};
      break;
    case 3: {  // a sensor on (or within rounding of) an object's centre, a lamp's say
      Vec2 at = def.objects.empty() ? Vec2{size.x / 2, size.y / 2}
                                    : def.objects[base::UniformInt(rng, static_cast<std::uint32_t>(def.objects.size()))].pos;
      p.pos = at - Rotate(MakeRot(p.heading), SensorMountAt(static_cast<int>(base::UniformInt(rng, kSensorCount))).pos);
      break;
    }
    default: {
      Vec2 near = def.objects.empty() ? Vec2{size.x / 2, size.y / 2}
                                      : def.objects[base::UniformInt(rng, static_cast<std::uint32_t>(def.objects.size()))].pos;
      p.pos = {near.x + Uniform(rng, -110, 110), near.y + Uniform(rng, -110, 110)};
      break;
    }
  }
  return p;
}

// [SECTION] The reference ------------------------------------------------------------------------

// The real robot's curve (docs/simulator.md), searched for the segment holding `gap`.
double ReferenceIrResponse(double gap) {
  const double g[] = {15, 17, 19, 21, 23, 25, 27, 29, 31, 33, 35, 37, 39, 41, 43, 50};
  const double v[] = {1023, 1000, 940, 830, 710, 520, 340, 300, 210, 140, 100, 60, 48, 30, 24, 0};
  if (gap <= g[0]) return v[0];
  for (int i = 1; i < 16; ++i)
    if (gap < g[i]) return v[i - 1] + (v[i] - v[i - 1]) * (gap - g[i - 1]) / (g[i] - g[i - 1]);
  return 0;
}

// Every solid of the world: its obstacles and every robot but `self`.
std::vector<Solid> EverySolid(const World::Impl& w, int self) {
  std::vector<Solid> out;
  for (const ObjectSlot& o : w.objects)
    if (o.alive && IsObstacle(o.def.type)) out.push_back(o.solid);
  for (std::size_t r = 0; r < w.robots.size(); ++r)
    if (w.robots[r].alive && static_cast<int>(r) != self)
      out.push_back(MakeRobotSolid(w.robots[r].state.pose.pos, w.radius, static_cast<int>(r)));
  return out;
}

// Every ray of every sensor against the walls and every solid; every lamp of the world. Light
// is blocked (with light_occlusion) by the solids that sensing gathered around the robot.
// Returns how many lamps' light was blocked.
int ReferenceSense(const World::Impl& w, const WorldDef& def, const Pose& pose, int self,
                   const std::vector<Solid>& gathered, double ir[kSensorCount], double light[kSensorCount]) {
  int blockedCount = 0;
  const SensorGeometry& g = w.sensors;
  const std::vector<Solid> solids = EverySolid(w, self);
  Rot rot = MakeRot(pose.heading);
  for (int i = 0; i < kSensorCount; ++i) {
    Vec2 p = pose.pos + Rotate(rot, g.pos[i]);
    Vec2 axis = Rotate(rot, g.axis[i]);
    ir[i] = 0;
    for (const SensorRay& ray : g.rays[i]) {
      Vec2 dir = Rotate(rot, ray.dir);
      double maxT = (g.inset[i] + kIrReachMm) / ray.cosOffset;
      double t = Min(RayWalls(p, dir, def.size), maxT + 1);
      for (const Solid& s : solids) t = Min(t, RaySolid(p, dir, s, maxT));
      if (t <= maxT) ir[i] += ray.weight * ReferenceIrResponse(t * ray.cosOffset - g.inset[i]);
    }
    light[i] = kLightDark;
    for (std::size_t k = 0; k < w.objects.size(); ++k) {
      const ObjectSlot& o = w.objects[k];
      if (!o.alive || !EmitsLight(o.def.type)) continue;
      Vec2 source = o.def.type == ObjectType::kLamp ? o.def.pos : NearestPointOnRect(p, o.solid.rect);
      Vec2 d = source - p;
      double dist = Length(d);
      double cosAngle = dist > 1e-9 ? Dot(axis, d) / dist : 1.0;
      double drop = LightDrop(dist, cosAngle, o.def.intensity, o.def.range);
      if (drop <= 0) continue;
      bool blocked = false;
      if (def.lightOcclusion && dist > 0) {
        Vec2 dir = (1.0 / dist) * d;
        for (const Solid& s : gathered)
          if (s.object != static_cast<int>(k) && RaySolid(p, dir, s, dist) < dist - 1e-6) blocked = true;
      }
      if (!blocked) light[i] -= drop;
      blockedCount += blocked;
    }
    if (light[i] < kLightBrightest) light[i] = kLightBrightest;
  }
  return blockedCount;
}

// The slots a list of solids names: objects as themselves, robots as -1 - slot.
std::vector<int> Names(const std::vector<Solid>& solids) {
  std::vector<int> out;
  for (const Solid& s : solids) out.push_back(s.robot >= 0 ? -1 - s.robot : s.object);
  std::sort(out.begin(), out.end());
  return out;
}

// Calls visit(t, world, pose, p, solids) at `poses` random poses in each of `worlds` random
// worlds, with the solids gathered around the robot there.
template <class Visit>
void ForEachGatheredPose(base::Rng& rng, int worlds, int poses, Visit&& visit) {
  for (int world = 0; world < worlds; ++world) {
    TestWorld t(RandomWorld(rng));
    const World::Impl& w = t.impl;
    for (int pose = 0; pose < poses; ++pose) {
      Pose p = RandomPose(rng, t.def);
      std::vector<Solid>& solids = w.scratchSolids;
      GatherSolids(w, t.def, p.pos, w.gatherRadius, 0, true, &solids);
      visit(t, world, pose, p, solids);
    }
  }
}

}  // namespace

// [SECTION] Tests ---------------------------------------------------------------------------------

TEST_CASE("sensing reads exactly what casting every ray at every solid reads", "[sim][sensors]") {
  base::Rng rng = base::MakeRng(11, "tests.sensing.worlds");
  int lit = 0, seen = 0, blocked = 0;
  ForEachGatheredPose(rng, 300, 40, [&](const TestWorld& t, int world, int pose, const Pose& p,
                                        const std::vector<Solid>& solids) {
    double ir[kSensorCount], light[kSensorCount], refIr[kSensorCount], refLight[kSensorCount];
    SenseRaw(t.impl, t.def, p, 0, solids, ir, light);
    blocked += ReferenceSense(t.impl, t.def, p, 0, solids, refIr, refLight);
    for (int i = 0; i < kSensorCount; ++i) {
      INFO("world " << world << " pose " << pose << " (" << p.pos.x << ", " << p.pos.y << ", " << p.heading
                    << ") sensor " << i);
      REQUIRE(ir[i] == refIr[i]);
      REQUIRE(light[i] == refLight[i]);
      seen += ir[i] > 0;
      lit += light[i] < kLightDark;
    }
  });
  // The poses do exercise the sensors (not only empty readings).
  CHECK(seen > 40000);
  CHECK(lit > 20000);
  CHECK(blocked > 10000);
}

TEST_CASE("the IR curve, indexed, gives what searching it gives", "[sim][sensors]") {
  std::vector<double> gaps = {-1, 0, 14.999, 43.5, 49.999, 50, 51, 1e9};
  for (int mm = 13; mm <= 52; ++mm) {
    double below = mm, above = mm;
    for (int step = 0; step < 4; ++step) {  // each sample and its neighbours, a few ulps apart
      gaps.push_back(below = std::nextafter(below, 0.0));
      gaps.push_back(above = std::nextafter(above, 100.0));
    }
    gaps.push_back(mm);
  }
  base::Rng rng = base::MakeRng(14, "tests.sensing.curve");
  for (int i = 0; i < 10000; ++i) gaps.push_back(Uniform(rng, 10, 55));
  for (double gap : gaps) {
    INFO("gap " << gap);
    REQUIRE(IrResponse(gap) == ReferenceIrResponse(gap));
  }
}

TEST_CASE("gathering lists every solid within reach, boxes and robots exactly", "[sim][sensors]") {
  base::Rng rng = base::MakeRng(12, "tests.sensing.gather");
  for (int world = 0; world < 200; ++world) {
    TestWorld t(RandomWorld(rng));
    const World::Impl& w = t.impl;
    for (int pose = 0; pose < 20; ++pose) {
      Pose p = RandomPose(rng, t.def);
      double radius = base::UniformInt(rng, 2) ? w.gatherRadius : Uniform(rng, 1, 300);
      std::vector<Solid> solids;
      GatherSolids(w, t.def, p.pos, radius, 0, true, &solids);
      std::vector<int> got = Names(solids);
      INFO("world " << world << " pose " << pose);
      REQUIRE(std::adjacent_find(got.begin(), got.end()) == got.end());  // each once
      for (const Solid& s : EverySolid(w, 0)) {
        bool listed = std::binary_search(got.begin(), got.end(), s.robot >= 0 ? -1 - s.robot : s.object);
        bool near = DistanceToSolid(p.pos, s) < radius;
        bool moves = s.robot >= 0 || w.objects[static_cast<std::size_t>(s.object)].def.type == ObjectType::kBox;
        if (near) REQUIRE(listed);
        if (moves) REQUIRE(listed == near);
      }
    }
  }
}

// Pins the raw (noise-free, unrounded) sensor values of many random worlds and poses, with and
// without light occlusion, to those of the plain implementation the fast paths replaced: any
// change in any bit of any value changes the hash. Checked natively and in WebAssembly.
TEST_CASE("golden hash of raw sensor values in random worlds", "[sim][sensors][golden]") {
  base::Rng rng = base::MakeRng(13, "tests.sensing.golden");
  base::Hasher h;
  ForEachGatheredPose(rng, 200, 40, [&](const TestWorld& t, int, int, const Pose& p, const std::vector<Solid>& solids) {
    const DiscClearances c = Clearances(p.pos, t.impl.radius, t.def.size, solids);
    double ir[kSensorCount], light[kSensorCount];
    SenseRaw(t.impl, t.def, p, 0, solids, ir, light);
    h.Add(c.toObjects);
    h.Add(c.toAnything);
    for (int i = 0; i < kSensorCount; ++i) {
      h.Add(ir[i]);
      h.Add(light[i]);
    }
  });
  CHECK(h.HexDigest() == "d670f1e4dddffcbc");
}
