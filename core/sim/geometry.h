// 2D geometry for the simulator: vectors, poses and the ray and distance tests that the
// sensors and the physics shortcut use. Millimetres and radians throughout.
#ifndef KGP_SIM_GEOMETRY_H
#define KGP_SIM_GEOMETRY_H

#include <cmath>
#include <limits>

namespace kgp::sim {

inline constexpr double kNoHit = std::numeric_limits<double>::infinity();

/// Minimum and maximum without libm's NaN handling (inputs here are never NaN).
inline double Min(double a, double b) { return a < b ? a : b; }
inline double Max(double a, double b) { return a > b ? a : b; }

struct Vec2 {
  double x = 0, y = 0;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 v) { return {s * v.x, s * v.y}; }
inline double Dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double Cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double LengthSquared(Vec2 v) { return Dot(v, v); }
inline double Length(Vec2 v) { return std::sqrt(LengthSquared(v)); }

/// A rotation stored as its cosine and sine.
struct Rot {
  double c = 1, s = 0;
};
/// The rotation by `radians` (deterministic trigonometry).
Rot MakeRot(double radians);
inline Vec2 Rotate(Rot r, Vec2 v) { return {r.c * v.x - r.s * v.y, r.s * v.x + r.c * v.y}; }
inline Vec2 InvRotate(Rot r, Vec2 v) { return {r.c * v.x + r.s * v.y, -r.s * v.x + r.c * v.y}; }

/// A position (mm) and heading (radians, counter-clockwise from +x).
struct Pose {
  Vec2 pos;
  double heading = 0;
};

struct Circle {
  Vec2 center;
  double radius = 0;
};

/// An oriented rectangle: centre, half extents along its own axes, rotation.
struct Rect {
  Vec2 center;
  Vec2 half;
  Rot rot;
};

/// Distance along the unit direction `dir` from `origin` to the circle's boundary, for rays
/// starting outside it; kNoHit if missed or farther than maxT. A ray starting inside hits at 0.
double RayCircle(Vec2 origin, Vec2 dir, const Circle& c, double maxT);
/// The same for an oriented rectangle.
double RayRect(Vec2 origin, Vec2 dir, const Rect& r, double maxT);
/// Distance from p to the circle's boundary (negative inside).
double DistanceToCircle(Vec2 p, const Circle& c);
/// Distance from p to the rectangle (0 inside).
double DistanceToRect(Vec2 p, const Rect& r);
/// The point of the rectangle nearest to p (p itself if inside).
Vec2 NearestPointOnRect(Vec2 p, const Rect& r);
/// Axis-aligned bounds of a rectangle.
void RectBounds(const Rect& r, Vec2* lo, Vec2* hi);

}  // namespace kgp::sim

#endif
