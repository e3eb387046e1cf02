#include <catch2/catch.hpp>

#include "core/base/diagnostic.h"
#include "core/base/json.h"

using namespace kgp::base;

TEST_CASE("ParseJson reports syntax errors with line and column", "[base][json]") {
  Json j;
  Diagnostics ds;
  CHECK(ParseJson("{\"a\": [1, 2, 3]}", &j, &ds));
  CHECK(j["a"].size() == 3);
  CHECK_FALSE(ParseJson("{\n  \"a\": tru\n}", &j, &ds));
  REQUIRE(ds.size() == 1);
  CHECK(ds[0].line == 2);
  CHECK(ds[0].column == 8);
  CHECK(ds[0].message.find("invalid literal") != std::string::npos);
}

TEST_CASE("deep nesting is rejected before parsing", "[base][json]") {
  Json j;
  Diagnostics ds;
  std::string deep(1000000, '[');
  CHECK_FALSE(ParseJson(deep, &j, &ds));
  CHECK(ds[0].message == "nesting deeper than 64 levels");
  std::string ok = std::string(64, '[') + std::string(64, ']');
  CHECK(ParseJson(ok, &j, &ds));
  // Brackets inside strings do not count.
  CHECK(ParseJson("{\"s\": \"" + std::string(100, '[') + "\"}", &j, &ds));
}

TEST_CASE("ObjectReader checks types, ranges and unknown keys", "[base][json]") {
  Json j;
  Diagnostics ds;
  REQUIRE(ParseJson(R"({"n": 5, "x": "text", "p": [1, 2], "extra": 1, "i": 2.5})", &j, &ds));
  double n = 0, x = 0, px = 0, py = 0;
  int i = 0;
  {
    ObjectReader r(j, "/thing", &ds);
    CHECK(r.Number("n", &n, 0, 10));
    CHECK_FALSE(r.Number("x", &x));
    CHECK(r.Pair("p", &px, &py));
    CHECK_FALSE(r.Int("i", &i));
    CHECK(r.Number("absent", &x));  // missing: default kept
  }
  CHECK(n == 5);
  CHECK(px == 1);
  CHECK(py == 2);
  REQUIRE(ds.size() == 3);
  CHECK(FormatDiagnostic("f.json", ds[0]) == "f.json: /thing/x: expected a number, found a string");
  CHECK(FormatDiagnostic("f.json", ds[1]) == "f.json: /thing/i: expected an integer, found a fraction");
  CHECK(FormatDiagnostic("f.json", ds[2]) == "f.json: /thing/extra: unknown key 'extra'");
  Diagnostics warnings;
  {
    ObjectReader r(j, "", &warnings, UnknownKeys::kWarning);
    r.Get("n");
  }
  CHECK_FALSE(HasErrors(warnings));
  CHECK(warnings.size() == 4);
}

TEST_CASE("FormatDiagnostic shows the source line and a caret", "[base]") {
  Diagnostic d = TextError(2, 5, "unknown name 'alpah' (did you mean 'alpha'?)");
  CHECK(FormatDiagnostic("task.fit", d, "let a = 1;\nb = alpah\n") ==
        "task.fit:2:5: unknown name 'alpah' (did you mean 'alpha'?)\n  b = alpah\n      ^");
  CHECK(JoinPath("/a", "b/c~") == "/a/b~1c~0");
}

TEST_CASE("ObjectReader::Int checks both ends of the range for positive numbers", "[base][json]") {
  Json j;
  Diagnostics ds;
  REQUIRE(ParseJson(R"({"small": 2, "big": 3000000000, "ok": 7})", &j, &ds));
  int small = 0, big = 0, ok = 0;
  ObjectReader r(j, "", &ds);
  CHECK_FALSE(r.Int("small", &small, 4, 100));
  CHECK_FALSE(r.Int("big", &big, 0, 100));
  CHECK(r.Int("ok", &ok, 4, 100));
  CHECK(small == 0);
  CHECK(ok == 7);
  CHECK(ds.size() == 2);
}
