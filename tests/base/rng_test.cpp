#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "core/base/hash.h"
#include "core/base/rng.h"

using namespace kgp::base;

TEST_CASE("UniformInt is unbiased and in range", "[base][rng]") {
  Rng rng(42);
  std::vector<int> counts(7, 0);
  const int n = 70000;
  for (int i = 0; i < n; ++i) {
    std::uint32_t v = UniformInt(rng, 7);
    REQUIRE(v < 7);
    ++counts[v];
  }
  for (int c : counts) CHECK(std::abs(c - n / 7) < 400);  // ~4.5 sigma
  CHECK(UniformInt(rng, 1) == 0);
  for (int i = 0; i < 1000; ++i) {
    std::int32_t v = UniformIntRange(rng, -3, 3);
    CHECK(v >= -3);
    CHECK(v <= 3);
  }
}

TEST_CASE("real distributions have the right moments", "[base][rng]") {
  Rng rng(7);
  double sum = 0, sumSq = 0, nsum = 0, nsumSq = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    double u = Uniform01(rng);
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    sum += u;
    sumSq += u * u;
    double g = Normal(rng);
    nsum += g;
    nsumSq += g * g;
  }
  CHECK(sum / n == Approx(0.5).margin(0.005));
  CHECK(sumSq / n - (sum / n) * (sum / n) == Approx(1.0 / 12).margin(0.002));
  CHECK(nsum / n == Approx(0.0).margin(0.01));
  CHECK(nsumSq / n == Approx(1.0).margin(0.02));
}

TEST_CASE("streams are independent and derived from stable names", "[base][rng]") {
  Rng a = MakeRng(1, "robot.0.motor");
  Rng b = MakeRng(1, "robot.0.motor");
  Rng c = MakeRng(1, "robot.0.ir");
  Rng d = MakeRng(2, "robot.0.motor");
  bool allEqual = true, anyEqualC = false, anyEqualD = false;
  for (int i = 0; i < 100; ++i) {
    std::uint32_t x = a.Next32();
    allEqual = allEqual && x == b.Next32();
    anyEqualC = anyEqualC || x == c.Next32();
    anyEqualD = anyEqualD || x == d.Next32();
  }
  CHECK(allEqual);
  CHECK_FALSE(anyEqualC);
  CHECK_FALSE(anyEqualD);
}

TEST_CASE("generator state round-trips through hex text", "[base][rng]") {
  Rng rng = MakeRng(9, "breeding");
  rng.Next32();
  Rng::State s = rng.GetState();
  std::uint64_t state = 0, inc = 0;
  REQUIRE(ParseHex64(ToHex64(s.state), &state));
  REQUIRE(ParseHex64(ToHex64(s.increment), &inc));
  Rng copy = Rng::FromState({state, inc});
  for (int i = 0; i < 10; ++i) CHECK(copy.Next32() == rng.Next32());
  std::uint64_t v;
  CHECK_FALSE(ParseHex64("xyz", &v));
  CHECK_FALSE(ParseHex64("", &v));
  CHECK_FALSE(ParseHex64("12345678901234567", &v));
}

// Every platform must draw the same numbers: checked by the native and WebAssembly binaries.
TEST_CASE("rng golden hash", "[base][rng][golden]") {
  Rng rng = MakeRng(2026, "golden");
  Hasher h;
  for (int i = 0; i < 10000; ++i) {
    h.Add(static_cast<std::uint64_t>(rng.Next32()));
    h.Add(static_cast<std::uint64_t>(UniformInt(rng, 1000)));
    h.Add(Uniform01(rng));
    h.Add(Normal(rng));
    h.Add(UniformNoise(rng, 0.9, 1.1));
  }
  CHECK(h.HexDigest() == "12f22873f3fc5999");
}
