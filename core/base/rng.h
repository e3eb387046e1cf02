// Random numbers that are identical on every platform.
//
// std:: distributions differ between libstdc++ and libc++, so the core uses its own: a PCG32
// generator (O'Neill, XSH-RR 64/32) and distributions written here. Each purpose (world noise,
// each robot's motors, breeding, ...) gets its own stream, derived from a stable key with
// DeriveSeed, so adding draws in one place never shifts another's sequence.
// Draw once per statement: f(rng.Next(), rng.Next()) evaluates in compiler-specific order.
#ifndef KGP_BASE_RNG_H
#define KGP_BASE_RNG_H

#include <cstdint>
#include <string>
#include <string_view>

namespace kgp::base {

class Rng {
 public:
  /// A generator on stream `stream` (any value; streams are independent) from `seed`.
  explicit Rng(std::uint64_t seed = 0x853c49e6748fea9bULL, std::uint64_t stream = 0xda3e39cb94b95bdbULL);

  /// Next 32 uniformly distributed bits (inline: the sensor noise draws 16 per robot-step).
  std::uint32_t Next32() {
    std::uint64_t old = state_;
    state_ = old * 6364136223846793005ULL + increment_;
    auto xorshifted = static_cast<std::uint32_t>(((old >> 18) ^ old) >> 27);
    auto rot = static_cast<std::uint32_t>(old >> 59);
    return (xorshifted >> rot) | (xorshifted << ((32 - rot) & 31));
  }
  /// Next 64 bits (two draws).
  std::uint64_t Next64();

  /// Generator state, for snapshots; FromState(State()) continues the same sequence.
  struct State {
    std::uint64_t state = 0, increment = 1;
  };
  State GetState() const { return {state_, increment_}; }
  static Rng FromState(State s);

 private:
  std::uint64_t state_ = 0, increment_ = 1;
};

/// Uniform integer in [0, bound), bound >= 1 (Lemire's multiply-and-reject: unbiased).
inline std::uint32_t UniformInt(Rng& rng, std::uint32_t bound) {
  if (bound <= 1) return 0;
  std::uint64_t m = static_cast<std::uint64_t>(rng.Next32()) * bound;
  auto low = static_cast<std::uint32_t>(m);
  if (low < bound) {
    std::uint32_t threshold = (0u - bound) % bound;
    while (low < threshold) {
      m = static_cast<std::uint64_t>(rng.Next32()) * bound;
      low = static_cast<std::uint32_t>(m);
    }
  }
  return static_cast<std::uint32_t>(m >> 32);
}
/// Uniform integer in [lo, hi], lo <= hi.
std::int32_t UniformIntRange(Rng& rng, std::int32_t lo, std::int32_t hi);
/// Uniform double in [0, 1) with 53 random bits.
double Uniform01(Rng& rng);
/// Uniform double in [lo, hi).
double UniformReal(Rng& rng, double lo, double hi);
/// Uniform double in [lo, hi) from one 32-bit draw (2^32 levels: plenty for noise, half the cost).
inline double UniformNoise(Rng& rng, double lo, double hi) {
  double u = static_cast<double>(rng.Next32()) * (1.0 / 4294967296.0);
  return lo + (hi - lo) * u;
}
/// True with probability p.
bool Bernoulli(Rng& rng, double p);
/// Standard normal (Marsaglia's polar method, deterministic log/sqrt).
double Normal(Rng& rng);

/// SplitMix64 finaliser: a strong 64-bit mix.
std::uint64_t Mix64(std::uint64_t x);
/// A seed for the stream named by `purpose` (e.g. "world.noise", "robot.3") of a run
/// seeded with `seed`. Stable across versions and platforms.
std::uint64_t DeriveSeed(std::uint64_t seed, std::string_view purpose);
/// A generator seeded by DeriveSeed(seed, purpose).
Rng MakeRng(std::uint64_t seed, std::string_view purpose);

/// 64-bit values as 16 hex digits (JSON cannot hold them as numbers); false on bad text.
std::string ToHex64(std::uint64_t v);
bool ParseHex64(std::string_view text, std::uint64_t* out);

}  // namespace kgp::base

#endif
