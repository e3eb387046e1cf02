#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "core/gp/entropy.h"

using namespace kgp::gp;

TEST_CASE("entropy of hand-built populations", "[gp][entropy]") {
  CHECK(Entropy({}) == 0);
  CHECK(Entropy({5, 5, 5, 5}) == 0);  // one class
  // Two equal halves at the ends of the range: two bins, p = 1/2 each.
  CHECK(Entropy({0, 0, 10, 10}) == Approx(std::log(2.0)));
  // 20 values spread one per bin: the maximum, ln 20.
  std::vector<double> spread;
  for (int i = 0; i < 20; ++i) spread.push_back(i);
  CHECK(Entropy(spread) == Approx(std::log(20.0)));
  // 3 in the lowest bin, 1 in the highest: -(3/4 ln 3/4 + 1/4 ln 1/4).
  CHECK(Entropy({1, 1.01, 1.02, 100}) == Approx(-(0.75 * std::log(0.75) + 0.25 * std::log(0.25))));
  // The maximum value falls in the last bin, not past it.
  CHECK(Entropy({0, 1}, 2) == Approx(std::log(2.0)));
  CHECK(Entropy({0, 1}, 1) == 0);
  // A spread wider than the largest double: three values in three bins, as for any spread.
  const double max = std::numeric_limits<double>::max();
  CHECK(Entropy({-max, 0, max}) == Approx(std::log(3.0)));
  CHECK(Entropy({-max, -max, max, max}) == Approx(std::log(2.0)));
}
