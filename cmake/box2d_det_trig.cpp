// Definitions of Box2D's deterministic trigonometry hooks (see cmake/box2d_det_trig.h).
#include "box2d/b2_det_trig.h"

#include "core/base/det_math.h"

namespace {

// b2Rot::Set asks for sin(angle) and then cos(angle): compute both once and remember them.
struct SinCosCache {
  float angle = 0.0f;
  float sin = 0.0f;
  float cos = 1.0f;
};
thread_local SinCosCache t_cache;

const SinCosCache& Lookup(float x) {
  if (x != t_cache.angle) {
    double s, c;
    kgp::base::SinCosF(x, &s, &c);
    t_cache = {x, static_cast<float>(s), static_cast<float>(c)};
  }
  return t_cache;
}

}  // namespace

float b2DetSin(float x) { return Lookup(x).sin; }
float b2DetCos(float x) { return Lookup(x).cos; }
float b2DetAtan2(float y, float x) { return static_cast<float>(kgp::base::Atan2(y, x)); }
float b2DetExp(float x) { return static_cast<float>(kgp::base::Exp(x)); }
