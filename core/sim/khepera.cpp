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
const CurvePoint kIrCurve[] = {
    {15, 1023}, {17, 1000}, {19, 940}, {21, 830}, {23, 710}, {25, 520}, {27, 340}, {29, 300},
    {31, 210},  {33, 140},  {35, 100}, {37, 60},  {39, 48},  {41, 30},  {43, 24},  {50, 0},
};

}  // namespace

const SensorMount& SensorMountAt(int index) { return kMounts[index]; }

double IrResponse(double gap) {
  const int n = sizeof kIrCurve / sizeof kIrCurve[0];
  if (gap <= kIrCurve[0].gap) return kIrCurve[0].value;
  for (int i = 1; i < n; ++i) {
    if (gap < kIrCurve[i].gap) {
      const CurvePoint& a = kIrCurve[i - 1];
      const CurvePoint& b = kIrCurve[i];
      return a.value + (b.value - a.value) * (gap - a.gap) / (b.gap - a.gap);
    }
  }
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
