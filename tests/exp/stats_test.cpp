#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "core/exp/stats.h"

using namespace kgp::exp;

TEST_CASE("statistics rows round-trip through JSON and render as CSV", "[exp][stats]") {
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
  kgp::base::Diagnostics errors;
  REQUIRE(StatsFromJson(StatsToJson(s), "/row", &back, &errors));
  CHECK(StatsCsvRow(back) == StatsCsvRow(s));
  CHECK(back.bestProgram == s.bestProgram);
  CHECK(StatsCsvRow(s) == "7,181.5,-12.25,40,80.5,80.5,80.5,1.5,0,0,3,0,2,0,3\n");
  CHECK(StatsCsvHeader().rfind("generation,best_fitness,avg_fitness,collisions,avg_size,avg_sc,avg_ec,entropy", 0) == 0);
  CHECK_FALSE(StatsFromJson(kgp::base::Json::array(), "/row", &back, &errors));
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].path == "/row");
}
