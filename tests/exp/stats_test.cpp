#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "core/base/json.h"
#include "core/exp/report.h"
#include "core/exp/stats.h"

using namespace kgp::exp;
using kgp::base::Diagnostics;
using kgp::base::Json;

namespace {

// A row with a different value in every column: whole numbers where the column is an integer
// (within its range), fractions and a negative fitness elsewhere.
Stats EveryColumnSet() {
  Stats s;
  s.generation = 7;
  s.bestProgram = "(m1 s0)\n(m2 s1)\n";
  const std::vector<StatsColumn>& columns = StatsColumns();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const StatsColumn& c = columns[i];
    double v = c.field.kind == ColumnKind::kInteger ? static_cast<double>(i + 1) : static_cast<double>(i) + 0.25;
    if (v > c.max) v = c.max;
    if (c.min < 0) v = -v;
    c.field.set(s, v);
  }
  return s;
}

}  // namespace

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
  Diagnostics errors;
  REQUIRE(StatsFromJson(StatsToJson(s), "/row", &back, &errors));
  CHECK(StatsCsvRow(back) == StatsCsvRow(s));
  CHECK(back.bestProgram == s.bestProgram);
  CHECK(StatsCsvRow(s) == "7,181.5,-12.25,40,80.5,80.5,80.5,1.5,0,0,3,0,2,0,3\n");
  // Keys sorted as nlohmann's objects keep them, integers without a fraction.
  CHECK(StatsToJson(s).dump() ==
        "{\"adf_count\":0.0,\"avg_ec\":80.5,\"avg_fitness\":-12.25,\"avg_sc\":80.5,\"avg_size\":80.5,\"behaviour\":3,"
        "\"best_fitness\":181.5,\"best_program\":\"(m1 s0)\\n(m2 s1)\\n\",\"collisions\":40,\"entropy\":1.5,"
        "\"epochs\":0.0,\"function_set\":3.0,\"generation\":7,\"modules\":0.0,\"nonfinite\":0,\"rescues\":2}");
  CHECK_FALSE(StatsFromJson(Json::array(), "/row", &back, &errors));
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].path == "/row");
}

TEST_CASE("the CSV header is the table's column names after generation", "[exp][stats]") {
  std::string expected = "generation";
  std::set<std::string> names;
  for (const StatsColumn& c : StatsColumns()) {
    expected += std::string(",") + c.name;
    CHECK(names.insert(c.name).second);  // every name once
    CHECK(FindStatsColumn(c.name) == &c);
    CHECK(std::string(c.label).size() > 0);
    CHECK(std::string(c.title).size() > 0);
    CHECK(std::string(c.tooltip).back() == '.');
    CHECK(c.min <= c.max);
  }
  CHECK(StatsCsvHeader() == expected + "\n");
  // The file format: these bytes are what every stats.csv starts with.
  CHECK(StatsCsvHeader() ==
        "generation,best_fitness,avg_fitness,collisions,avg_size,avg_sc,avg_ec,entropy,adf_count,modules,"
        "function_set,epochs,rescues,nonfinite,behaviour\n");
  CHECK(FindStatsColumn("generation") == nullptr);  // the row's key, not a statistic
  CHECK(FindStatsColumn("best_program") == nullptr);
  CHECK(StatsColumnIndex("nope") == -1);
  CHECK(FindStatsColumn("collisions")->field.kind == ColumnKind::kInteger);
  CHECK(FindStatsColumn("avg_sc")->field.kind == ColumnKind::kReal);
}

TEST_CASE("every statistics column round-trips through JSON and CSV", "[exp][stats]") {
  const Stats s = EveryColumnSet();
  Stats back;
  Diagnostics errors;
  REQUIRE(StatsFromJson(StatsToJson(s), "/row", &back, &errors));
  CHECK(back.generation == s.generation);
  CHECK(back.bestProgram == s.bestProgram);
  Stats first = s;
  first.generation = 0;  // a stats.csv starts at generation 0
  RunStats csv;
  REQUIRE(ParseStatsCsv(StatsCsvHeader() + StatsCsvRow(first), &csv, &errors));
  REQUIRE(csv.columnNames.size() == StatsColumns().size());
  for (std::size_t i = 0; i < StatsColumns().size(); ++i) {
    const StatsColumn& c = StatsColumns()[i];
    INFO(c.name);
    CHECK(c.field.get(back) == c.field.get(s));
    CHECK(csv.columnNames[i] == c.name);
    CHECK(csv.columns[i][0] == c.field.get(s));
    CHECK(StatsToJson(s)[c.name].is_number_integer() == (c.field.kind == ColumnKind::kInteger));
  }
}

TEST_CASE("a malformed statistics row is refused with the path of the column", "[exp][stats]") {
  auto error = [](const std::string& key, const Json& value) {
    Json j = StatsToJson(EveryColumnSet());
    j[key] = value;
    Stats out;
    out.generation = 99;
    Diagnostics errors;
    CHECK_FALSE(StatsFromJson(j, "/history/3", &out, &errors));
    CHECK(out.generation == 99);  // unchanged
    REQUIRE(errors.size() == 1);
    return errors[0].path + ": " + errors[0].message;
  };
  CHECK(error("collisions", 1.5) == "/history/3/collisions: expected an integer, found a fraction");
  CHECK(error("behaviour", 4) == "/history/3/behaviour: value 4 is out of range [0, 3]");
  CHECK(error("avg_sc", -1).find("/history/3/avg_sc: value -1") == 0);
  CHECK(error("rescues", 1000000000000000000) ==
        "/history/3/rescues: value 1000000000000000000 is out of range [0, 9007199254740992]");
  CHECK(error("entropy", "high").find("/history/3/entropy: expected a number") == 0);
  CHECK(error("generation", -1).find("/history/3/generation:") == 0);
  CHECK(error("best_program", 3).find("/history/3/best_program:") == 0);
  CHECK(error("typo", 3).find("/history/3/typo:") == 0);
  // Every column is required: a row with one deleted is not taken for a row with a zero there.
  Json j = StatsToJson(EveryColumnSet());
  j.erase("rescues");
  Stats out;
  Diagnostics errors;
  CHECK_FALSE(StatsFromJson(j, "/row", &out, &errors));
  REQUIRE(errors.size() == 1);
  CHECK(errors[0].path == "/row");
  CHECK(errors[0].message == "missing required key 'rescues'");
}
