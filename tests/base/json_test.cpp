#include <catch2/catch.hpp>

#include <cstdint>
#include <limits>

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

TEST_CASE("integers are read range-checked: nothing wraps", "[base][json]") {
  Json j;
  Diagnostics ds;
  REQUIRE(ParseJson(R"([4294967297, 18446744073709551615, -9223372036854775808, 7, 7.5, "7"])", &j, &ds));
  std::int64_t v = 42;
  CHECK_FALSE(IntegerIn(j[0], 0, 2147483647, &v));  // a get<int>() would read 1
  CHECK(IntegerIn(j[0], 0, std::int64_t{1} << 40, &v));
  CHECK(v == 4294967297);
  CHECK_FALSE(IntegerIn(j[1], 0, std::numeric_limits<std::int64_t>::max(), &v));
  CHECK(IntegerIn(j[2], std::numeric_limits<std::int64_t>::min(), 0, &v));
  CHECK_FALSE(IntegerIn(j[3], 8, 9, &v));
  CHECK_FALSE(IntegerIn(j[4], 0, 10, &v));
  CHECK_FALSE(IntegerIn(j[5], 0, 10, &v));
  CHECK(v == std::numeric_limits<std::int64_t>::min());  // unchanged by the failures
}

TEST_CASE("ObjectReader reads fixed-length arrays, 64-bit integers and generator states", "[base][json]") {
  Rng rng = MakeRng(5, "test");
  rng.Next32();
  Json j = {{"pose", {1.5, 2, -3}}, {"short", {1, 2}}, {"ir", {0, 1023, 7}}, {"bad", {0, 2000, 7}},
            {"big", 9007199254740993LL}, {"rng", RngToJson(rng)}, {"even", {"1", "2"}}, {"list", {1, 2, 3}}};
  Diagnostics ds;
  double pose[3] = {}, two[3] = {9, 9, 9};
  int ir[3] = {}, bad[3] = {5, 5, 5};
  std::int64_t big = 0;
  Rng back, even;
  const Json* list = nullptr;
  {
    ObjectReader r(j, "/s", &ds);
    CHECK(r.Numbers("pose", 3, pose, -10, 10));
    CHECK_FALSE(r.Numbers("short", 3, two));
    CHECK(r.Ints("ir", 3, ir, 0, 1023));
    CHECK_FALSE(r.Ints("bad", 3, bad, 0, 1023));
    CHECK(r.Int64("big", &big, 0));
    CHECK(r.Generator("rng", &back));
    CHECK_FALSE(r.Generator("even", &even));
    CHECK_FALSE(r.Array("list", 2, "points", &list));
  }
  CHECK(pose[1] == 2);
  CHECK(two[0] == 9);  // a failed read changes nothing
  CHECK(ir[1] == 1023);
  CHECK(bad[0] == 5);
  CHECK(big == 9007199254740993LL);
  CHECK(back.Next32() == rng.Next32());
  CHECK(list == nullptr);
  REQUIRE(ds.size() == 4);
  CHECK(FormatDiagnostic("f", ds[0]) == "f: /s/short: expected an array of 3 numbers, found an array of 2");
  CHECK(FormatDiagnostic("f", ds[1]) == "f: /s/bad/1: value 2000 is out of range [0, 1023]");
  CHECK(FormatDiagnostic("f", ds[2]) == "f: /s/even: expected a generator state: [state, increment] as hex strings "
                                        "of 1 to 16 digits, the increment odd");
  CHECK(FormatDiagnostic("f", ds[3]) == "f: /s/list: expected 2 points, found an array of 3");
  CHECK(RngToJson(rng) == Json::array({ToHex64(rng.GetState().state), ToHex64(rng.GetState().increment)}));
}
