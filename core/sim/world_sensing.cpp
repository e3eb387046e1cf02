// Scene queries and the sensor models of sim::World.
#include <cmath>

#include "core/base/det_math.h"
#include "core/sim/detail/world_impl.h"

namespace kgp::sim {
namespace {

constexpr double kIrNoiseFloor = 7;  // readings under this are replaced by U{0..6}
// Slack in the conservative bound tests that skip rays, solids and lamps: far more than the
// rounding in them (well under 1e-9 mm at the largest coordinates), far less than anything seen.
constexpr double kCullSlackMm = 1;

// Distance from the robot's centre to its farthest sensor, mm.
double SensorMountRadius() {
  double r = 0;
  for (int i = 0; i < kSensorCount; ++i) r = Max(r, Length(SensorMountAt(i).pos));
  return r;
}

// A robot's sensors in the world frame, placed once per reading (one array per coordinate,
// for the loops over all eight).
struct PlacedSensors {
  double x[kSensorCount], y[kSensorCount];    // positions, mm
  double ax[kSensorCount], ay[kSensorCount];  // unit axes
  Vec2 Pos(int i) const { return {x[i], y[i]}; }
  Vec2 Axis(int i) const { return {ax[i], ay[i]}; }
};

PlacedSensors PlaceSensors(const SensorGeometry& g, const Pose& pose, Rot rot) {
  PlacedSensors s;
  for (int i = 0; i < kSensorCount; ++i) {
    Vec2 p = pose.pos + Rotate(rot, g.pos[i]);
    Vec2 axis = Rotate(rot, g.axis[i]);
    s.x[i] = p.x;
    s.y[i] = p.y;
    s.ax[i] = axis.x;
    s.ay[i] = axis.y;
  }
  return s;
}

// [SECTION] Bound tests ---------------------------------------------------------------------------
// Conservative: each says "maybe" whenever the exact test could say yes, so skipping what
// they reject changes no result (a ray that meets nothing within its length reads nothing).

// Whether any ray of a sensor at `p` facing `axis` could reach the solid: it must lie within
// reach and not wholly behind the sensor (every ray points forward of the sensor's plane).
bool MaybeInView(Vec2 p, Vec2 axis, double reach, const Solid& s) {
  Vec2 d = s.center - p;
  double r = s.boundRadius + reach;
  return LengthSquared(d) < r * r && Dot(d, axis) > -s.boundRadius;
}

// Whether a wall (or the outside, for a point beyond one) lies within `reach` of `p`.
bool MayReachWall(Vec2 p, double reach, Vec2 arena) {
  double r = reach + kCullSlackMm;
  return p.x < r || p.y < r || p.x > arena.x - r || p.y > arena.y - r;
}

// Whether the segment from `p` along the unit `dir` for `length` may reach a wall (its
// bounding box comes within 1 mm of one, or it starts outside the arena).
bool SegmentMayReachWall(Vec2 p, Vec2 dir, double length, Vec2 arena) {
  Vec2 e = p + length * dir;
  return Min(p.x, e.x) < kCullSlackMm || Min(p.y, e.y) < kCullSlackMm ||
         Max(p.x, e.x) > arena.x - kCullSlackMm || Max(p.y, e.y) > arena.y - kCullSlackMm;
}

// Whether the segment from `p` along the unit `dir` for `length` may meet the solid: it must
// pass through the solid's bounding circle.
bool SegmentMayMeet(Vec2 p, Vec2 dir, double length, const Solid& s) {
  Vec2 d = s.center - p;
  double r = s.boundRadius + kCullSlackMm;
  double along = Dot(d, dir);     // where the centre's foot lies along the ray
  double across = Cross(dir, d);  // how far the centre lies off the ray's line
  return along > -r && along < length + r && across * across < r * r;
}

// [SECTION] Sensor models -------------------------------------------------------------------------

// Each ray's value comes from the nearest of the walls and the solids it meets within its
// length; the bound tests skip the walls and solids it cannot meet, and a sensor with nothing
// in reach casts no ray at all.
double IrValue(const SensorGeometry& g, Vec2 arena, Vec2 p, Vec2 axis, Rot rot, int i,
               const std::vector<Solid>& solids) {
  constexpr int kMaxCandidates = 32;
  const Solid* candidates[kMaxCandidates];
  int n = 0;
  for (const Solid& s : solids) {
    if (!MaybeInView(p, axis, g.maxRayLength, s)) continue;
    if (n == kMaxCandidates) {  // a crowded spot: test every solid
      n = -1;
      break;
    }
    candidates[n++] = &s;
  }
  if (n == 0 && !MayReachWall(p, g.maxRayLength, arena)) return 0;
  double value = 0;
  for (const SensorRay& ray : g.rays[i]) {
    Vec2 dir = Rotate(rot, ray.dir);
    const double maxT = ray.length;
    // Beyond maxT nothing is seen, so a wall known to lie farther counts as maxT + 1.
    double t = maxT + 1;
    if (SegmentMayReachWall(p, dir, maxT, arena)) t = Min(RayWalls(p, dir, arena), t);
    auto cast = [&](const Solid& s) {
      if (SegmentMayMeet(p, dir, maxT, s)) t = Min(t, RaySolid(p, dir, s, maxT));
    };
    if (n >= 0) {
      for (int k = 0; k < n; ++k) cast(*candidates[k]);
    } else {
      for (const Solid& s : solids) cast(s);
    }
    if (t > maxT) continue;
    value += ray.weight * IrResponse(t * ray.cosOffset - g.inset[i]);
  }
  return value;
}

bool Occluded(Vec2 p, Vec2 lamp, int emitter, const std::vector<Solid>& solids) {
  Vec2 d = lamp - p;
  double dist = Length(d);
  if (dist <= 0) return false;
  Vec2 dir = (1.0 / dist) * d;
  for (const Solid& s : solids)
    if (s.object != emitter && SegmentMayMeet(p, dir, dist, s) && RaySolid(p, dir, s, dist) < dist - 1e-6)
      return true;
  return false;
}

// The light emitters that may reach some sensor of a robot centred at `center`, in object
// order: a sensor lies within mountRadius of the centre, so an emitter farther than its range
// plus that (and 1 mm for rounding) is dark to all of them, and LightValues' result is the same
// as over every object. The grid lists the candidates near `center`, in object order.
void GatherEmitters(const World::Impl& w, Vec2 center, std::vector<int>* out) {
  out->clear();
  for (int k : w.grid.EmittersNear(center)) {
    const ObjectSlot& o = w.objects[static_cast<std::size_t>(k)];
    double reach = o.def.range + w.sensors.mountRadius + 1;
    bool near = o.def.type == ObjectType::kLamp ? LengthSquared(o.def.pos - center) < reach * reach
                                                : DistanceToSolid(center, o.solid) < reach;
    if (near) out->push_back(k);
  }
}

// LightDrop of one emitter at every sensor, 0 where it does not light the sensor. Most
// sensors face away from a given emitter or lie beyond its range: cheap tests without square
// roots or divisions settle those first, and only the others take the exact path (the
// operations the light model always did, in the same order).
void LightDrops(const PlacedSensors& s, const double sourceX[kSensorCount], const double sourceY[kSensorCount],
                double intensity, double range, double drop[kSensorCount]) {
  const double beyond = (range + kCullSlackMm) * (range + kCullSlackMm);
  for (int i = 0; i < kSensorCount; ++i) {
    double dx = sourceX[i] - s.x[i], dy = sourceY[i] - s.y[i];
    double lengthSq = dx * dx + dy * dy;
    double along = s.ax[i] * dx + s.ay[i] * dy;
    // A source over 1 mm away lights a sensor only within its range and within ±60° of the
    // axis, where cos = along / length >= 0.5, so 4 along² >= length² (4.01 covers rounding).
    bool dark = lengthSq > 1 && (lengthSq > beyond || along <= 0 || 4.01 * along * along < lengthSq);
    drop[i] = 0;
    if (dark) continue;
    double dist = std::sqrt(lengthSq);
    if (dist >= range) continue;
    double cosAngle = dist > 1e-9 ? along / dist : 1.0;
    double d = LightDrop(dist, cosAngle, intensity, range);
    if (d > 0) drop[i] = d;
  }
}

// The light readings: from 500, each emitter in object order takes its drop off each sensor it
// lights (unless an obstacle is in the way, with light occlusion), down to at most 50.
void LightValues(const World::Impl& w, bool occlusion, const PlacedSensors& s, const std::vector<int>& emitters,
                 const std::vector<Solid>& solids, double light[kSensorCount]) {
  for (int i = 0; i < kSensorCount; ++i) light[i] = kLightDark;
  for (int k : emitters) {
    const ObjectSlot& o = w.objects[static_cast<std::size_t>(k)];
    double sourceX[kSensorCount], sourceY[kSensorCount];  // where the light comes from
    for (int i = 0; i < kSensorCount; ++i) {
      Vec2 source = o.def.type == ObjectType::kLamp ? o.def.pos : NearestPointOnRect(s.Pos(i), o.solid.rect);
      sourceX[i] = source.x;
      sourceY[i] = source.y;
    }
    double drop[kSensorCount];
    LightDrops(s, sourceX, sourceY, o.def.intensity, o.def.range, drop);
    if (!occlusion) {
      for (int i = 0; i < kSensorCount; ++i) light[i] -= drop[i];  // x - 0 is x, bit for bit
      continue;
    }
    for (int i = 0; i < kSensorCount; ++i)
      if (drop[i] > 0 && !Occluded(s.Pos(i), {sourceX[i], sourceY[i]}, k, solids)) light[i] -= drop[i];
  }
  for (int i = 0; i < kSensorCount; ++i) light[i] = light[i] < kLightBrightest ? kLightBrightest : light[i];
}

// Rounds half up. For v >= 0 truncation equals floor(v + 0.5) exactly, without the libm call
// that std::floor is on baseline x86-64.
std::int32_t ClampReading(double v, double hi) {
  if (v < 0) v = 0;
  if (v > hi) v = hi;
  return static_cast<std::int32_t>(v + 0.5);
}

}  // namespace

// [SECTION] StaticGrid ----------------------------------------------------------------------------

void CellLists::Build(Vec2 origin, Vec2 extent, double cellMm, const std::vector<Box>& boxes) {
  cellMm_ = cellMm;
  origin_ = origin;
  nx_ = static_cast<int>(std::ceil(extent.x / cellMm));
  ny_ = static_cast<int>(std::ceil(extent.y / cellMm));
  auto forEachCover = [&](auto&& visit) {  // every (cell, slot) whose box meets the cell, boxes in order
    for (const Box& b : boxes)
      for (int y = CellY(b.lo.y); y <= CellY(b.hi.y); ++y)
        for (int x = CellX(b.lo.x); x <= CellX(b.hi.x); ++x) visit(static_cast<std::size_t>(y) * nx_ + x, b.slot);
  };
  // Two passes: count per cell, then fill.
  cellStart_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  forEachCover([&](std::size_t c, int) { ++cellStart_[c + 1]; });
  for (std::size_t c = 1; c < cellStart_.size(); ++c) cellStart_[c] += cellStart_[c - 1];
  items_.assign(static_cast<std::size_t>(cellStart_.back()), 0);
  std::vector<int> next(cellStart_.begin(), cellStart_.end() - 1);
  forEachCover([&](std::size_t c, int slot) { items_[static_cast<std::size_t>(next[c]++)] = slot; });
}

int CellLists::CellX(double x) const {
  int c = static_cast<int>(std::floor((x - origin_.x) / cellMm_));
  return c < 0 ? 0 : (c >= nx_ ? nx_ - 1 : c);
}

int CellLists::CellY(double y) const {
  int c = static_cast<int>(std::floor((y - origin_.y) / cellMm_));
  return c < 0 ? 0 : (c >= ny_ ? ny_ - 1 : c);
}

CellLists::Range CellLists::Row(int y, int x0, int x1) const {
  // The cells of a row are consecutive, and so are their lists.
  std::size_t first = static_cast<std::size_t>(y) * nx_ + x0;
  std::size_t last = static_cast<std::size_t>(y) * nx_ + x1 + 1;
  return {items_.data() + cellStart_[first], items_.data() + cellStart_[last]};
}

void StaticGrid::Build(Vec2 arena, const std::vector<ObjectSlot>& objects) {
  const double margin = 2 * kCellMm;  // objects may stick out of the arena a little
  const Vec2 origin{-margin, -margin}, extent{arena.x + 2 * margin, arena.y + 2 * margin};
  std::vector<CellLists::Box> obstacles, emitters;
  boxes_.clear();
  double widestReach = 0;
  for (std::size_t k = 0; k < objects.size(); ++k) {
    const ObjectSlot& o = objects[k];
    if (!o.alive) continue;
    const int slot = static_cast<int>(k);
    const Solid& s = o.solid;
    if (o.def.type == ObjectType::kBox) boxes_.push_back(slot);
    else if (IsObstacle(o.def.type))
      obstacles.push_back({slot, {s.center.x - s.boundRadius, s.center.y - s.boundRadius},
                           {s.center.x + s.boundRadius, s.center.y + s.boundRadius}});
    if (EmitsLight(o.def.type)) {
      // GatherEmitters' test, with 1 mm more for rounding: within `reach` of the lamp, or of
      // the light box's bounds.
      double reach = o.def.range + SensorMountRadius() + 1 + kCullSlackMm;
      Vec2 lo = o.def.pos, hi = o.def.pos;
      if (o.def.type != ObjectType::kLamp) RectBounds(s.rect, &lo, &hi);
      emitters.push_back({slot, {lo.x - reach, lo.y - reach}, {hi.x + reach, hi.y + reach}});
      widestReach = Max(widestReach, reach);
    }
  }
  obstacles_.Build(origin, extent, kCellMm, obstacles);
  // Cells a quarter of the widest reach across, so that an emitter is listed in at most
  // ~10 x 10 of them, and no more than ~65,000 cells in a huge arena.
  double emitterCellMm = Max(Max(kCellMm, widestReach / 4), std::sqrt(extent.x * extent.y / 65536));
  emitters_.Build(origin, extent, emitterCellMm, emitters);
  stamp_.assign(objects.size(), 0);
  queryId_ = 0;
}

void StaticGrid::Query(Vec2 lo, Vec2 hi, std::vector<int>* out) const {
  if (obstacles_.Empty()) return;
  if (++queryId_ == 0) {  // wrapped: reset the stamps
    std::fill(stamp_.begin(), stamp_.end(), 0);
    queryId_ = 1;
  }
  const int x0 = obstacles_.CellX(lo.x), x1 = obstacles_.CellX(hi.x);
  for (int y = obstacles_.CellY(lo.y); y <= obstacles_.CellY(hi.y); ++y) {
    for (int k : obstacles_.Row(y, x0, x1)) {
      if (stamp_[k] == queryId_) continue;
      stamp_[k] = queryId_;
      out->push_back(k);
    }
  }
}

CellLists::Range StaticGrid::EmittersNear(Vec2 p) const {
  if (emitters_.Empty()) return {nullptr, nullptr};
  const int x = emitters_.CellX(p.x);
  return emitters_.Row(emitters_.CellY(p.y), x, x);
}

// [SECTION] Shapes and queries --------------------------------------------------------------------

Solid MakeSolid(const ObjectDef& def) {
  Solid s;
  s.center = def.pos;
  s.movable = def.type == ObjectType::kBox;
  if (def.type == ObjectType::kCork) {
    s.isCircle = true;
    s.circle = {def.pos, def.radius};
    s.boundRadius = def.radius;
  } else {
    s.rect = {def.pos, 0.5 * def.size, MakeRot(def.angle * base::kDegToRad)};
    s.boundRadius = Length(s.rect.half);
  }
  return s;
}

Solid MakeRobotSolid(Vec2 pos, double radius, int robotSlot) {
  Solid s;
  s.isCircle = true;
  s.circle = {pos, radius};
  s.center = pos;
  s.boundRadius = radius;
  s.robot = robotSlot;
  return s;
}

SensorGeometry MakeSensorGeometry(const KheperaDef& k) {
  SensorGeometry g;
  const double radius = k.diameter * 0.5;
  const int n = k.irRays < 1 ? 1 : k.irRays;
  g.mountRadius = SensorMountRadius();
  for (int i = 0; i < kSensorCount; ++i) {
    const SensorMount& m = SensorMountAt(i);
    g.pos[i] = m.pos;
    Rot facing = MakeRot(m.facingDeg * base::kDegToRad);
    g.axis[i] = Rotate(facing, {1, 0});
    g.inset[i] = radius - Dot(m.pos, g.axis[i]);
    // Rays spread evenly across the cone, weighted 1, 2, ..., 2, 1 (a triangular profile).
    double total = 0;
    for (int r = 0; r < n; ++r) {
      double offsetDeg = n == 1 ? 0 : -k.irConeDeg + 2 * k.irConeDeg * r / (n - 1);
      double weight = 1 + ((n - 1) / 2.0 - std::fabs(r - (n - 1) / 2.0));
      Rot off = MakeRot(offsetDeg * base::kDegToRad);
      double length = (g.inset[i] + kIrReachMm) / off.c;
      g.rays[i].push_back({Rotate(facing, Rotate(off, {1, 0})), off.c, weight, length});
      total += weight;
      if (length > g.maxRayLength) g.maxRayLength = length;
    }
    for (SensorRay& ray : g.rays[i]) ray.weight /= total;
  }
  return g;
}

void GatherSolids(const World::Impl& w, const WorldDef& def, Vec2 center, double radius, int self,
                  bool withRobots, std::vector<Solid>* out) {
  out->clear();
  w.scratchSlots.clear();
  w.grid.Query({center.x - radius, center.y - radius}, {center.x + radius, center.y + radius}, &w.scratchSlots);
  for (int k : w.scratchSlots) out->push_back(w.objects[k].solid);
  for (int k : w.grid.Boxes()) {
    const Solid& s = w.objects[static_cast<std::size_t>(k)].solid;
    if (DistanceToSolid(center, s) < radius) out->push_back(s);
  }
  if (!withRobots) return;
  for (std::size_t r = 0; r < w.robots.size(); ++r) {
    const RobotSlot& other = w.robots[r];
    if (!other.alive || static_cast<int>(r) == self) continue;
    Solid s = MakeRobotSolid(other.state.pose.pos, w.radius, static_cast<int>(r));
    if (DistanceToCircle(center, s.circle) < radius) out->push_back(s);
  }
  (void)def;
}

double RayWalls(Vec2 p, Vec2 dir, Vec2 arena) {
  double t = kNoHit;
  if (dir.x < 0) t = Min(t, p.x / -dir.x);
  if (dir.x > 0) t = Min(t, (arena.x - p.x) / dir.x);
  if (dir.y < 0) t = Min(t, p.y / -dir.y);
  if (dir.y > 0) t = Min(t, (arena.y - p.y) / dir.y);
  return t < 0 ? 0 : t;
}

double RaySolid(Vec2 p, Vec2 dir, const Solid& s, double maxT) {
  return s.isCircle ? RayCircle(p, dir, s.circle, maxT) : RayRect(p, dir, s.rect, maxT);
}

double DistanceToSolid(Vec2 p, const Solid& s) {
  return s.isCircle ? DistanceToCircle(p, s.circle) : DistanceToRect(p, s.rect);
}

DiscClearances Clearances(Vec2 p, double radius, Vec2 arena, const std::vector<Solid>& solids) {
  double objects = Min(Min(p.x, arena.x - p.x), Min(p.y, arena.y - p.y));
  double boxes = kNoHit, robots = kNoHit;
  for (const Solid& s : solids) {
    double d = DistanceToSolid(p, s);
    if (s.robot >= 0) robots = Min(robots, d);
    else objects = Min(objects, d);
    if (s.movable) boxes = Min(boxes, d);
  }
  DiscClearances c;
  c.toObjects = objects - radius;
  c.toBoxes = boxes - radius;
  c.toAnything = Min(objects, robots) - radius;
  return c;
}

void SenseRaw(const World::Impl& w, const WorldDef& def, const Pose& pose, int self,
              const std::vector<Solid>& solids, double ir[kSensorCount], double light[kSensorCount]) {
  Rot rot = MakeRot(pose.heading);
  const PlacedSensors sensors = PlaceSensors(w.sensors, pose, rot);
  for (int i = 0; i < kSensorCount; ++i)
    ir[i] = IrValue(w.sensors, def.size, sensors.Pos(i), sensors.Axis(i), rot, i, solids);
  GatherEmitters(w, pose.pos, &w.scratchEmitters);
  LightValues(w, def.lightOcclusion, sensors, w.scratchEmitters, solids, light);
  (void)self;
}

SensorReadings Quantize(const double ir[kSensorCount], const double light[kSensorCount], const NoiseDef& noise,
                        base::Rng* irRng, base::Rng* lightRng) {
  SensorReadings out;
  for (int i = 0; i < kSensorCount; ++i) {
    double v = ir[i];
    if (noise.ir > 0) {
      if (v < kIrNoiseFloor) {
        out.ir[i] = static_cast<std::int32_t>(base::UniformInt(*irRng, 7));
        continue;
      }
      if (v < kIrMax) v *= base::UniformNoise(*irRng, 1 - noise.ir, 1 + noise.ir);
    }
    out.ir[i] = ClampReading(v, kIrMax);
  }
  for (int i = 0; i < kSensorCount; ++i) {
    double v = light[i];
    if (noise.light > 0) v *= base::UniformNoise(*lightRng, 1 - noise.light, 1 + noise.light);
    out.light[i] = ClampReading(v, kIrMax);
  }
  return out;
}

}  // namespace kgp::sim
