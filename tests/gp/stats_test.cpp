#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "core/gp/stats.h"

using namespace kgp::gp;

TEST_CASE("entropy of hand-built populations", "[gp][stats]") {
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
}

TEST_CASE("statistics rows round-trip through JSON and render as CSV", "[gp][stats]") {
  Stats s;
  s.generation = 7;
  s.bestFitness = 181.5;
  s.avgFitness = -12.25;
  s.collisions = 40;
  s.avgSize = 80.5;
  s.avgSc = 80.5;
  s.avgEc = 80.5;
  s.entropy = 1.5;
  s.method.functionSetSize = 3;
  s.rescues = 2;
  s.behaviour = 3;
  s.bestProgram = "(m1 s0)\n(m2 s1)\n";
  Stats back;
  REQUIRE(StatsFromJson(StatsToJson(s), &back));
  CHECK(StatsCsvRow(back) == StatsCsvRow(s));
  CHECK(back.bestProgram == s.bestProgram);
  CHECK(StatsCsvRow(s) == "7,181.5,-12.25,40,80.5,80.5,80.5,1.5,0,0,3,0,2,0,3\n");
  CHECK(StatsCsvHeader().rfind("generation,best_fitness,avg_fitness,collisions,avg_size,avg_sc,avg_ec,entropy", 0) == 0);
  CHECK_FALSE(StatsFromJson(kgp::base::Json::array(), &back));
}
