#include "core/base/det_math.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <limits>

namespace kgp::base {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kLn2Hi = 6.93147180369123816490e-01;  // ln 2 in two parts: exact product k*hi
constexpr double kLn2Lo = 1.90821492927058770002e-10;

bool IsNaN(double x) { return x != x; }
bool IsFinite(double x) { return x - x == 0.0; }

std::uint64_t Bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

double FromBits(std::uint64_t b) {
  double x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

bool SignBit(double x) { return (Bits(x) >> 63) != 0; }

// 2^k for k in [-1022, 1023], built from the exponent bits (no ldexp: it lives in libm).
double Pow2(int k) { return FromBits(static_cast<std::uint64_t>(k + 1023) << 52); }

// x * 2^k for any k a double result can need.
double Scale(double x, int k) {
  if (k > 1023) return x * Pow2(1023) * Pow2(k - 1023);
  if (k < -1022) return x * Pow2(k + 1000) * Pow2(-1000);
  return x * Pow2(k);
}

// Round to nearest integer (ties away from zero), for |x| < 2^62.
double RoundNearest(double x) {
  return static_cast<double>(static_cast<std::int64_t>(x < 0 ? x - 0.5 : x + 0.5));
}

// 1/n! for n = 0..17, computed at compile time.
constexpr std::array<double, 18> kInvFactorial = [] {
  std::array<double, 18> t{};
  double f = 1.0;
  for (int n = 0; n < 18; ++n) {
    if (n > 0) f *= n;
    t[n] = 1.0 / f;
  }
  return t;
}();

// Taylor kernels on |r| <= pi/4; truncation error below 1e-16 relative. Horner's scheme over
// the coefficients below, signs included, written out so that every compiler folds them.
constexpr double kSinHorner[] = {kInvFactorial[15], -kInvFactorial[13], kInvFactorial[11], -kInvFactorial[9],
                                 kInvFactorial[7],  -kInvFactorial[5],  kInvFactorial[3]};
constexpr double kCosHorner[] = {kInvFactorial[16], -kInvFactorial[14], kInvFactorial[12], -kInvFactorial[10],
                                 kInvFactorial[8],  -kInvFactorial[6],  kInvFactorial[4],  -kInvFactorial[2]};

double SinKernel(double r) {
  const double r2 = r * r;
  // sin r = r - r^3 (1/3! - r^2/5! + r^4/7! - ...)
  const double* c = kSinHorner;
  double p = ((((c[0] * r2 + c[1]) * r2 + c[2]) * r2 + c[3]) * r2 + c[4]) * r2 + c[5];
  p = p * r2 + c[6];
  return r - r * r2 * p;
}

double CosKernel(double r) {
  const double r2 = r * r;
  // cos r = 1 + r^2 (-1/2! + r^2/4! - r^4/6! + ...)
  const double* c = kCosHorner;
  double p = ((((c[0] * r2 + c[1]) * r2 + c[2]) * r2 + c[3]) * r2 + c[4]) * r2 + c[5];
  p = (p * r2 + c[6]) * r2 + c[7];
  return 1.0 + r2 * p;
}

// x = k * pi/2 + r with |r| <= ~pi/4; pi/2 is split in three parts (Cody-Waite), so the
// reduction stays accurate for |x| up to about 1e9 radians.
double ReduceHalfPi(double x, int* quadrant) {
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPio2Hi = 1.57079632673412561417e+00;   // first 33 bits of pi/2
  constexpr double kPio2Mid = 6.07710050630396597660e-11;  // next 33 bits
  constexpr double kPio2Lo = 2.02226624879595063154e-21;   // the rest
  double k = RoundNearest(x * kTwoOverPi);
  double r = x - k * kPio2Hi;
  r = r - k * kPio2Mid;
  r = r - k * kPio2Lo;
  *quadrant = static_cast<int>(static_cast<std::int64_t>(k) & 3);
  return r;
}

// atan(t) for t in [0, 1].
double AtanUnit(double t) {
  constexpr double kTan15 = 0.26794919243112270647;  // tan(pi/12)
  constexpr double kSqrt3 = 1.73205080756887729353;
  double offset = 0.0;
  if (t > kTan15) {  // atan(t) = pi/6 + atan((sqrt3 t - 1) / (sqrt3 + t)), |new t| <= tan(pi/12)
    t = (kSqrt3 * t - 1.0) / (kSqrt3 + t);
    offset = kPi / 6.0;
  }
  double t2 = t * t;
  double p = 0.0;  // atan t = t - t^3/3 + t^5/5 - ... up to t^29
  for (int n = 29; n >= 3; n -= 2) p = ((n / 2) % 2 ? -1.0 : 1.0) / n + t2 * p;
  return offset + (t + t * t2 * p);
}

}  // namespace

void SinCos(double x, double* s, double* c) {
  if (!IsFinite(x)) {
    *s = kNaN;
    *c = kNaN;
    return;
  }
  int q = 0;
  double r = ReduceHalfPi(x, &q);
  double sr = SinKernel(r), cr = CosKernel(r);
  switch (q) {
    case 0: *s = sr; *c = cr; break;
    case 1: *s = cr; *c = -sr; break;
    case 2: *s = -sr; *c = -cr; break;
    default: *s = -cr; *c = sr; break;
  }
}

void SinCosF(double x, double* s, double* c) {
  if (!IsFinite(x)) {
    *s = kNaN;
    *c = kNaN;
    return;
  }
  int q = 0;
  double r = ReduceHalfPi(x, &q);
  double r2 = r * r;
  // Taylor to r^11 / r^12 on |r| <= pi/4: truncation error below 2e-10.
  double sr = r - r * r2 * (kInvFactorial[3] - r2 * (kInvFactorial[5] - r2 * (kInvFactorial[7] -
                  r2 * (kInvFactorial[9] - r2 * kInvFactorial[11]))));
  double cr = 1.0 - r2 * (kInvFactorial[2] - r2 * (kInvFactorial[4] - r2 * (kInvFactorial[6] -
                  r2 * (kInvFactorial[8] - r2 * (kInvFactorial[10] - r2 * kInvFactorial[12])))));
  switch (q) {
    case 0: *s = sr; *c = cr; break;
    case 1: *s = cr; *c = -sr; break;
    case 2: *s = -sr; *c = -cr; break;
    default: *s = -cr; *c = sr; break;
  }
}

double Sin(double x) {
  double s, c;
  SinCos(x, &s, &c);
  return s;
}

double Cos(double x) {
  double s, c;
  SinCos(x, &s, &c);
  return c;
}

double Atan2(double y, double x) {
  if (IsNaN(x) || IsNaN(y)) return kNaN;
  if (x == 0.0 && y == 0.0) return SignBit(x) ? (SignBit(y) ? -kPi : kPi) : y;
  double ax = x < 0 ? -x : x, ay = y < 0 ? -y : y;
  double a;
  if (ax == kInf && ay == kInf) a = kPi / 4.0;
  else if (ay <= ax) a = AtanUnit(ay / ax);
  else a = kPi / 2.0 - AtanUnit(ax / ay);
  if (SignBit(x)) a = kPi - a;
  return SignBit(y) ? -a : a;
}

double Exp(double x) {
  if (IsNaN(x)) return kNaN;
  if (x > 709.782712893384) return kInf;
  if (x < -745.1332191019412) return 0.0;
  constexpr double kInvLn2 = 1.44269504088896338700e+00;
  double k = RoundNearest(x * kInvLn2);
  double r = (x - k * kLn2Hi) - k * kLn2Lo;  // |r| <= ln2 / 2
  double p = kInvFactorial[14];
  for (int n = 13; n >= 0; --n) p = p * r + kInvFactorial[n];
  return Scale(p, static_cast<int>(k));
}

double Log(double x) {
  if (IsNaN(x) || x < 0) return kNaN;
  if (x == 0) return -kInf;
  if (x == kInf) return kInf;
  int e = 0;
  if (x < 2.2250738585072014e-308) {  // subnormal: lift into the normal range first
    x *= Pow2(54);
    e = -54;
  }
  std::uint64_t b = Bits(x);
  e += static_cast<int>((b >> 52) & 0x7ff) - 1023;
  double m = FromBits((b & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL);  // [1, 2)
  if (m > 1.41421356237309504880) {
    m *= 0.5;
    e += 1;
  }
  double s = (m - 1.0) / (m + 1.0);  // log m = 2 atanh s = 2 (s + s^3/3 + s^5/5 + ...)
  double s2 = s * s;
  double p = 0.0;
  for (int n = 23; n >= 3; n -= 2) p = 1.0 / n + s2 * p;
  double logM = 2.0 * s + 2.0 * s * s2 * p;
  return e * kLn2Hi + (logM + e * kLn2Lo);
}

double WrapAngle(double a) {
  if (!IsFinite(a)) return kNaN;
  constexpr double kTwoPi = 2.0 * kPi;
  if (a > kPi || a <= -kPi) {
    a -= kTwoPi * RoundNearest(a / kTwoPi);
    if (a <= -kPi) a += kTwoPi;
    if (a > kPi) a -= kTwoPi;
  }
  return a;
}

}  // namespace kgp::base
