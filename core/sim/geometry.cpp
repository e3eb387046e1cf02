#include "core/sim/geometry.h"

#include <cmath>

#include "core/base/det_math.h"

namespace kgp::sim {

Rot MakeRot(double radians) {
  Rot r;
  base::SinCos(radians, &r.s, &r.c);
  return r;
}

double RayCircle(Vec2 origin, Vec2 dir, const Circle& c, double maxT) {
  Vec2 m = origin - c.center;
  double b = Dot(m, dir);
  double cc = LengthSquared(m) - c.radius * c.radius;
  if (cc <= 0) return 0;  // inside
  if (b > 0) return kNoHit;  // pointing away
  double disc = b * b - cc;
  if (disc < 0) return kNoHit;
  double t = -b - std::sqrt(disc);
  return t <= maxT ? t : kNoHit;
}

double RayRect(Vec2 origin, Vec2 dir, const Rect& r, double maxT) {
  // Slab test in the rectangle's frame.
  Vec2 o = InvRotate(r.rot, origin - r.center);
  Vec2 d = InvRotate(r.rot, dir);
  double tMin = 0, tMax = maxT;
  const double oc[2] = {o.x, o.y}, dc[2] = {d.x, d.y}, hc[2] = {r.half.x, r.half.y};
  for (int axis = 0; axis < 2; ++axis) {
    if (std::fabs(dc[axis]) < 1e-300) {
      if (oc[axis] < -hc[axis] || oc[axis] > hc[axis]) return kNoHit;
      continue;
    }
    double inv = 1.0 / dc[axis];
    double t1 = (-hc[axis] - oc[axis]) * inv;
    double t2 = (hc[axis] - oc[axis]) * inv;
    if (t1 > t2) {
      double t = t1;
      t1 = t2;
      t2 = t;
    }
    if (t1 > tMin) tMin = t1;
    if (t2 < tMax) tMax = t2;
    if (tMin > tMax) return kNoHit;
  }
  return tMin;
}

double DistanceToCircle(Vec2 p, const Circle& c) { return Length(p - c.center) - c.radius; }

Vec2 NearestPointOnRect(Vec2 p, const Rect& r) {
  Vec2 q = InvRotate(r.rot, p - r.center);
  if (q.x < -r.half.x) q.x = -r.half.x;
  if (q.x > r.half.x) q.x = r.half.x;
  if (q.y < -r.half.y) q.y = -r.half.y;
  if (q.y > r.half.y) q.y = r.half.y;
  return r.center + Rotate(r.rot, q);
}

double DistanceToRect(Vec2 p, const Rect& r) { return Length(p - NearestPointOnRect(p, r)); }

void RectBounds(const Rect& r, Vec2* lo, Vec2* hi) {
  double ex = std::fabs(r.rot.c) * r.half.x + std::fabs(r.rot.s) * r.half.y;
  double ey = std::fabs(r.rot.s) * r.half.x + std::fabs(r.rot.c) * r.half.y;
  *lo = {r.center.x - ex, r.center.y - ey};
  *hi = {r.center.x + ex, r.center.y + ey};
}

}  // namespace kgp::sim
