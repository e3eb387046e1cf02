#include "core/sim/khepera.h"

#include <cmath>

namespace kgp::sim {
namespace {

const SensorMount kMounts[kSensorCount] = {
    {{9.5, 23}, 90},    {{18, 17.5}, 45},  {{24.5, 5.5}, 0},    {{24.5, -5.5}, 0},
    {{18, -17.5}, -45}, {{9.5, -23}, -90}, {{-23, -9.5}, 180}, {{-23, 9.5}, 180},
};

struct CurvePoint {
  double gap, value;
};

// The real robot's response to a flat wall head-on (mean over its sensors).
constexpr CurvePoint kIrCurve[] = {
    {15, 1023}, {17, 1000}, {19, 940}, {21, 830}, {23, 710}, {25, 520}, {27, 340}, {29, 300},
    {31, 210},  {33, 140},  {35, 100}, {37, 60},  {39, 48},  {41, 30},  {43, 24},  {50, 0},
};

// The samples from 15 to 43 mm lie every 2 mm, so the segment holding a gap is found by
// division; the last one (43 to 50 mm) is wider. (gap - 15) and the halving are exact, so the
// segment is the one a search from the start would find.
constexpr int kEvenSamples = 15;
constexpr double kFirstGap = 15, kSampleStep = 2;
constexpr bool SamplesEven() {
  for (int i = 0; i < kEvenSamples; ++i)
    if (kIrCurve[i].gap != kFirstGap + kSampleStep * i) return false;
  return true;
}
static_assert(SamplesEven(), "IrResponse indexes the curve by (gap - 15) / 2");

double Interpolate(const CurvePoint& a, const CurvePoint& b, double gap) {
  return a.value + (b.value - a.value) * (gap - a.gap) / (b.gap - a.gap);
}

}  // namespace

const SensorMount& SensorMountAt(int index) { return kMounts[index]; }

double IrResponse(double gap) {
  constexpr int n = sizeof kIrCurve / sizeof kIrCurve[0];
  if (gap <= kFirstGap) return kIrCurve[0].value;
  if (gap < kIrCurve[kEvenSamples - 1].gap) {
    int i = static_cast<int>((gap - kFirstGap) * (1 / kSampleStep));
    return Interpolate(kIrCurve[i], kIrCurve[i + 1], gap);
  }
  if (gap < kIrCurve[n - 1].gap) return Interpolate(kIrCurve[n - 2], kIrCurve[n - 1], gap);
  return 0;
}

double LightDrop(double d, double cosAngle, double intensity, double range) {
  if (d >= range || cosAngle < 0.5) return 0;  // beyond the range or outside ±60°
  // cos(1.5θ) = 4c³ − 3c with c = cos(θ/2) = sqrt((1 + cos θ) / 2): no trigonometry needed.
  double half = std::sqrt((1.0 + cosAngle) * 0.5);
  double cos15 = 4.0 * half * half * half - 3.0 * half;
  if (cos15 < 0) cos15 = 0;
  return 450.0 * intensity * cos15 * (range - d) / range;
}

}  // namespace kgp::sim
