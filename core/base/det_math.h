// Deterministic elementary functions.
//
// libm's sin/cos/atan2/exp/log differ in the last ulp between glibc (native) and musl
// (WebAssembly), so the core never calls them. These are written with + - * / and IEEE sqrt
// only, which every platform rounds identically (the build also passes -ffp-contract=off).
// Accuracy is within a few ulp of the true value; identical results everywhere is the point.
#ifndef KGP_BASE_DET_MATH_H
#define KGP_BASE_DET_MATH_H

namespace kgp::base {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;

/// sin(x), x in radians; NaN for NaN or infinite x.
double Sin(double x);
/// cos(x), x in radians; NaN for NaN or infinite x.
double Cos(double x);
/// Both at once (one range reduction).
void SinCos(double x, double* s, double* c);
/// atan2(y, x) in (-pi, pi]; atan2(0, 0) = 0.
double Atan2(double y, double x);
/// e^x; +inf on overflow, 0 on underflow, NaN for NaN.
double Exp(double x);
/// Natural logarithm; -inf at 0, NaN for negative x or NaN.
double Log(double x);
/// sin and cos to float precision (for Box2D's float rotations): a shorter polynomial after
/// the same range reduction, accurate to ~1e-9, ample for a float result.
void SinCosF(double x, double* s, double* c);
/// Angle wrapped into (-pi, pi].
double WrapAngle(double radians);

}  // namespace kgp::base

#endif
