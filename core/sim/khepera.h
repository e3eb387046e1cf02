// The Khepera I's sensors: layout (K-Team numbering) and response models (docs/simulator.md).
#ifndef KGP_SIM_KHEPERA_H
#define KGP_SIM_KHEPERA_H

#include <cstdint>

#include "core/sim/geometry.h"

namespace kgp::sim {

inline constexpr int kSensorCount = 8;
inline constexpr int kIrMax = 1023;
inline constexpr int kLightDark = 500;
inline constexpr int kLightBrightest = 50;
inline constexpr double kIrReachMm = 50;  ///< IR readings are 0 beyond this gap

/// Where sensor i sits in the robot frame (x forward, y left, mm) and where it faces.
struct SensorMount {
  Vec2 pos;
  double facingDeg;
};
/// s0 (9.5, 23) / 90°, s1 (18, 17.5) / 45°, s2 (24.5, 5.5) / 0°, s3 (24.5, -5.5) / 0°,
/// s4 (18, -17.5) / -45°, s5 (9.5, -23) / -90°, s6 (-23, -9.5) / 180°, s7 (-23, 9.5) / 180°.
const SensorMount& SensorMountAt(int index);

/// Noise-free IR value for a flat surface at `gapMm` from the body along the sensor's axis:
/// the real robot's sampled curve, interpolated linearly (1023 at <= 15 mm, 0 at >= 50 mm).
double IrResponse(double gapMm);

/// Noise-free light drop (0..450 × intensity) caused by one lamp at distance `distanceMm`
/// from the sensor and `cosAngle` = cos of the angle between the sensor's axis and the lamp:
/// 450·cos(1.5θ)·(range − d)/range within ±60° and the range, else 0.
double LightDrop(double distanceMm, double cosAngle, double intensity, double rangeMm);

/// Sensor readings of one robot: 8 IR (0..1023, higher = nearer) and 8 ambient light
/// (≈500 dark .. ≈50 facing a lamp), as integers like the real robot's.
struct SensorReadings {
  std::int32_t ir[kSensorCount] = {};
  std::int32_t light[kSensorCount] = {kLightDark, kLightDark, kLightDark, kLightDark,
                                      kLightDark, kLightDark, kLightDark, kLightDark};
};

/// Motor commands in units (1 unit = speedPerUnit mm/s); m1 drives the left wheel, m2 the right.
struct MotorCommand {
  double left = 0;
  double right = 0;
};

}  // namespace kgp::sim

#endif
