#include "core/base/rng.h"

#include <cmath>

#include "core/base/det_math.h"
#include "core/base/hash.h"

namespace kgp::base {

Rng::Rng(std::uint64_t seed, std::uint64_t stream) : state_(0), increment_((stream << 1) | 1) {
  Next32();
  state_ += seed;
  Next32();
}

Rng Rng::FromState(State s) {
  Rng r;
  r.state_ = s.state;
  r.increment_ = s.increment | 1;
  return r;
}

std::uint64_t Rng::Next64() {
  std::uint64_t hi = Next32();
  std::uint64_t lo = Next32();
  return (hi << 32) | lo;
}

std::int32_t UniformIntRange(Rng& rng, std::int32_t lo, std::int32_t hi) {
  auto span = static_cast<std::uint32_t>(static_cast<std::int64_t>(hi) - lo + 1);
  if (span == 0) return static_cast<std::int32_t>(rng.Next32());  // the full 32-bit range
  return static_cast<std::int32_t>(static_cast<std::int64_t>(lo) + UniformInt(rng, span));
}

double Uniform01(Rng& rng) {
  return static_cast<double>(rng.Next64() >> 11) * (1.0 / 9007199254740992.0);
}

double UniformReal(Rng& rng, double lo, double hi) {
  double u = Uniform01(rng);
  return lo + (hi - lo) * u;
}

bool Bernoulli(Rng& rng, double p) { return Uniform01(rng) < p; }

double Normal(Rng& rng) {
  for (;;) {
    double u = UniformReal(rng, -1.0, 1.0);
    double v = UniformReal(rng, -1.0, 1.0);
    double s = u * u + v * v;
    if (s > 0.0 && s < 1.0) return u * std::sqrt(-2.0 * Log(s) / s);
  }
}

std::uint64_t Mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t DeriveSeed(std::uint64_t seed, std::string_view purpose) {
  return Mix64(seed ^ Mix64(HashString(purpose)));
}

Rng MakeRng(std::uint64_t seed, std::string_view purpose) {
  std::uint64_t s = DeriveSeed(seed, purpose);
  return Rng(s, Mix64(s ^ 0x5851f42d4c957f2dULL));
}

std::string ToHex64(std::uint64_t v) {
  static const char kDigits[] = "0123456789abcdef";
  std::string out(16, '0');
  for (int i = 15; i >= 0; --i, v >>= 4) out[i] = kDigits[v & 15];
  return out;
}

bool ParseHex64(std::string_view text, std::uint64_t* out) {
  if (text.empty() || text.size() > 16) return false;
  std::uint64_t v = 0;
  for (char c : text) {
    int d;
    if (c >= '0' && c <= '9') d = c - '0';
    else if (c >= 'a' && c <= 'f') d = c - 'a' + 10;
    else if (c >= 'A' && c <= 'F') d = c - 'A' + 10;
    else return false;
    v = (v << 4) | static_cast<std::uint64_t>(d);
  }
  *out = v;
  return true;
}

}  // namespace kgp::base
