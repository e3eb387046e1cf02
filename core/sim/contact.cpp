#include "core/sim/detail/contact.h"

#include <cmath>

namespace kgp::sim {
namespace {

// Overlaps shallower than this count as contact without overlap: a projection leaves the disc
// exactly touching up to rounding, which must not count as overlap again.
constexpr double kOverlapToleranceMm = 1e-9;
// Passes over all shapes; a disc pushed between shapes (a corner) needs one per shape it
// bounces between, and a pass that moves nothing ends the loop.
constexpr int kMaxPasses = 8;

// The unit direction from `from` towards `to`, or +x if they coincide.
Vec2 Direction(Vec2 from, Vec2 to) {
  Vec2 d = to - from;
  double length = Length(d);
  return length > 0 ? (1.0 / length) * d : Vec2{1, 0};
}

bool ProjectOutOfWalls(Vec2 arena, double radius, Vec2* p) {
  bool moved = false;
  auto clamp = [&](double* v, double size) {
    if (*v < radius - kOverlapToleranceMm) *v = radius, moved = true;
    else if (*v > size - radius + kOverlapToleranceMm) *v = size - radius, moved = true;
  };
  clamp(&p->x, arena.x);
  clamp(&p->y, arena.y);
  return moved;
}

bool ProjectOutOfCircle(const Circle& c, double radius, Vec2 previous, Vec2* p) {
  const double touching = c.radius + radius;
  Vec2 d = *p - c.center;
  double length = Length(d);
  if (length >= touching - kOverlapToleranceMm) return false;
  // A centre exactly on the circle's goes back the way it came.
  Vec2 out = length > 0 ? (1.0 / length) * d : Direction(c.center, previous);
  *p = c.center + touching * out;
  return true;
}

// In the rectangle's frame: a centre outside it moves along the line to its nearest point, a
// centre inside it (a move deeper than the radius never happens, but an edit can put a robot
// there) leaves through the nearest face.
bool ProjectOutOfRect(const Rect& r, double radius, Vec2 previous, Vec2* p) {
  Vec2 q = InvRotate(r.rot, *p - r.center);
  Vec2 nearest = {Max(-r.half.x, Min(q.x, r.half.x)), Max(-r.half.y, Min(q.y, r.half.y))};
  Vec2 d = q - nearest;
  double length = Length(d);
  if (length >= radius - kOverlapToleranceMm) return false;
  if (length > 0) {
    q = nearest + (radius / length) * d;
  } else {
    Vec2 from = InvRotate(r.rot, previous - r.center);
    double depthX = r.half.x - std::fabs(q.x), depthY = r.half.y - std::fabs(q.y);
    if (depthX <= depthY) q.x = (from.x < 0 ? -1 : 1) * (r.half.x + radius);
    else q.y = (from.y < 0 ? -1 : 1) * (r.half.y + radius);
  }
  *p = r.center + Rotate(r.rot, q);
  return true;
}

bool ProjectOnce(Vec2 arena, double radius, const std::vector<Solid>& solids, Vec2 previous, Vec2* p) {
  bool moved = ProjectOutOfWalls(arena, radius, p);
  for (const Solid& s : solids) {
    if (s.robot >= 0) continue;
    moved |= s.isCircle ? ProjectOutOfCircle(s.circle, radius, previous, p) : ProjectOutOfRect(s.rect, radius, previous, p);
  }
  return moved;
}

}  // namespace

bool ResolveStaticContacts(Vec2 arena, double radius, const std::vector<Solid>& solids, Vec2 previous, Vec2* p) {
  bool touched = false;
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    if (!ProjectOnce(arena, radius, solids, previous, p)) return touched;
    touched = true;
  }
  if (DeepestOverlap(arena, radius, solids, *p) > kOverlapToleranceMm) *p = previous;
  return true;
}

double DeepestOverlap(Vec2 arena, double radius, const std::vector<Solid>& solids, Vec2 p) {
  double nearest = Min(Min(p.x, arena.x - p.x), Min(p.y, arena.y - p.y));
  for (const Solid& s : solids) {
    if (s.robot >= 0) continue;
    nearest = Min(nearest, DistanceToSolid(p, s));
  }
  return Max(0.0, radius - nearest);
}

}  // namespace kgp::sim
