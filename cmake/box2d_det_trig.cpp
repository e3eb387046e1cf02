// Definitions of Box2D's deterministic trigonometry hooks (see cmake/box2d_det_trig.h).
#include "box2d/b2_det_trig.h"

#include <cstdint>
#include <cstring>

#include "core/base/det_math.h"

namespace {

// b2Rot::Set asks for sin(angle) and then cos(angle), and a contact asks for both bodies'
// rotations in turn: compute each pair once and remember the last few (a pure function, so
// the cache changes no result).
struct SinCos {
  std::uint32_t angleBits = 0;  // the angle's bits: -0 and 0 are different angles here
  float sin = 0.0f;
  float cos = 1.0f;
};
constexpr int kCached = 4;
struct SinCosCache {
  SinCos entries[kCached];
  int next = 0;  // the entry the next miss replaces
};
thread_local SinCosCache t_cache;

const SinCos& Lookup(float x) {
  std::uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  for (const SinCos& e : t_cache.entries)
    if (e.angleBits == bits) return e;
  double s, c;
  kgp::base::SinCosF(x, &s, &c);
  SinCos& e = t_cache.entries[t_cache.next];
  t_cache.next = (t_cache.next + 1) % kCached;
  e = {bits, static_cast<float>(s), static_cast<float>(c)};
  return e;
}

}  // namespace

float b2DetSin(float x) { return Lookup(x).sin; }
float b2DetCos(float x) { return Lookup(x).cos; }
float b2DetAtan2(float y, float x) { return static_cast<float>(kgp::base::Atan2(y, x)); }
float b2DetExp(float x) { return static_cast<float>(kgp::base::Exp(x)); }
