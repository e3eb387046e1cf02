#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>

#include "core/base/det_math.h"
#include "core/base/hash.h"

using namespace kgp::base;

TEST_CASE("det_math agrees with the true functions to a few ulp", "[base]") {
  for (int i = -2000; i <= 2000; ++i) {
    double x = i * 0.0137;
    CHECK(Sin(x) == Approx(std::sin(x)).margin(1e-15));
    CHECK(Cos(x) == Approx(std::cos(x)).margin(1e-15));
    CHECK(Atan2(x, 1.3 - x * 0.5) == Approx(std::atan2(x, 1.3 - x * 0.5)).margin(1e-15));
    double e = x * 20.0;
    CHECK(Exp(e) == Approx(std::exp(e)).epsilon(1e-15));
    double l = std::fabs(x) * 1e3 + 1e-300;
    CHECK(Log(l) == Approx(std::log(l)).epsilon(1e-15).margin(1e-15));
  }
}

TEST_CASE("det_math edge cases", "[base]") {
  CHECK(Atan2(0.0, -1.0) == Approx(kPi));
  CHECK(Atan2(-0.0, -1.0) == Approx(-kPi));
  CHECK(Atan2(0.0, 0.0) == 0.0);
  CHECK(Atan2(1.0, 0.0) == Approx(kPi / 2));
  CHECK(std::isnan(Sin(INFINITY)));
  CHECK(std::isnan(Log(-1.0)));
  CHECK(Log(0.0) == -INFINITY);
  CHECK(Exp(1000.0) == INFINITY);
  CHECK(Exp(-1000.0) == 0.0);
  CHECK(Log(1.0) == 0.0);
  CHECK(Exp(0.0) == 1.0);
  CHECK(WrapAngle(3 * kPi) == Approx(kPi));
  CHECK(WrapAngle(-3.5 * kPi) == Approx(0.5 * kPi));
}

// The same inputs must give bit-identical outputs on every platform: this constant is checked
// by the native and the WebAssembly test binaries alike.
TEST_CASE("det_math golden hash", "[base][golden]") {
  Hasher h;
  for (int i = -5000; i <= 5000; ++i) {
    double x = i * 0.00731 + i * i * 1e-7;
    h.Add(Sin(x));
    h.Add(Cos(x));
    h.Add(Atan2(x, 0.7 + i * 1e-3));
    h.Add(Exp(x * 3.0));
    h.Add(Log(std::fabs(x) + 1e-9));
  }
  CHECK(h.HexDigest() == "a2f22b202aba4e9b");
}
