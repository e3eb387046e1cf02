#include <catch2/catch.hpp>

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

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

namespace {

// The message of ParseJson's error for `text`, with its line and column.
std::string ParseError(std::string_view text) {
  Json j;
  Diagnostics ds;
  if (ParseJson(text, &j, &ds)) return "";
  REQUIRE(ds.size() == 1);
  return FormatDiagnostic("f.json", ds[0]);
}

// The first error ObjectReader reports for the value of "v" in `text`, read by `read`.
template <typename Read>
std::string ReadError(std::string_view text, Read read) {
  Json j;
  Diagnostics ds;
  REQUIRE(ParseJson(text, &j, &ds));
  {
    ObjectReader r(j, "", &ds);
    CHECK_FALSE(read(r));
  }
  REQUIRE(!ds.empty());
  return FormatDiagnostic("f.json", ds[0]);
}

}  // namespace

TEST_CASE("a key repeated in one object is an error at its second occurrence", "[base][json]") {
  CHECK(ParseError("{\"a\": 1,\n \"b\": {\"c\": 1, \"c\": 2}}") ==
        "f.json:2:16: key 'c' appears twice in this object (first at line 2, column 8)");
  CHECK(ParseError(R"({"a": 1, "\u0061": 2})") == "f.json:1:10: key 'a' appears twice in this object (first at line 1, column 2)");
  CHECK(ParseError(R"({"q\"": 1, "q\"": 2})") == "f.json:1:12: key 'q\"' appears twice in this object (first at line 1, column 2)");
  CHECK(ParseError(R"([{"x": 1}, {"x": 2}, {"a": {"x": 3}, "x": 4}])").empty());  // other objects
}

TEST_CASE("bytes that are not UTF-8 are located and named", "[base][json]") {
  CHECK(ParseError("{\"name\":\n \"caf\xE9\"}") == "f.json:2:6: invalid JSON: a byte that is not UTF-8 (0xE9)");
  CHECK(ParseError("\xFF").find("f.json:1:1: invalid JSON: a byte that is not UTF-8 (0xFF)") == 0);
}

TEST_CASE("numbers too large for a double are ours to describe, at the number", "[base][json]") {
  const std::string tail = " is too large (the largest magnitude is about 1.8e308)";
  CHECK(ParseError(R"({"a": 1e309})") == "f.json:1:7: invalid JSON: number 1e309" + tail);
  CHECK(ParseError(R"([0, -1e309])").find("f.json:1:5: invalid JSON: number -1e309" + tail) == 0);
  CHECK(ParseError("{\n \"a\": 1e400}").find("f.json:2:7: invalid JSON: number 1e400" + tail) == 0);
  CHECK(ParseError(R"({"a": 1e308})").empty());
}

TEST_CASE("serialising never throws: bad bytes become U+FFFD, UTF-8 stays byte for byte", "[base][json]") {
  CHECK(DumpJson(Json{{"name", "caf\xE9"}}) == "{\n  \"name\": \"caf\xEF\xBF\xBD\"\n}\n");
  CHECK(DumpJsonLine(Json::array({"x\xFF", 1})) == "[\"x\xEF\xBF\xBD\",1]");
  CHECK(DumpJson(Json{{"name", "caf\xC3\xA9"}, {"n", 2.5}}) == Json{{"name", "caf\xC3\xA9"}, {"n", 2.5}}.dump(2) + "\n");
}

TEST_CASE("integer reads say what is wrong: a fraction, the range, or the notation", "[base][json]") {
  auto Int = [](ObjectReader& r) {
    int v = 0;
    return r.Int("v", &v, 4, 100000);
  };
  auto Seed = [](ObjectReader& r) {
    std::uint64_t v = 0;
    return r.UInt64("v", &v);
  };
  CHECK(ReadError(R"({"v": 1e20})", Int) == "f.json: /v: value 1e+20 is out of range [4, 100000]");
  CHECK(ReadError(R"({"v": 18446744073709551616})", Int) ==
        "f.json: /v: value 1.8446744073709552e+19 is out of range [4, 100000]");
  CHECK(ReadError(R"({"v": 3000000000})", Int) == "f.json: /v: value 3000000000 is out of range [4, 100000]");
  CHECK(ReadError(R"({"v": 2.5})", Int) == "f.json: /v: expected an integer, found a fraction");
  CHECK(ReadError(R"({"v": 1e2})", Int) == "f.json: /v: expected an integer, found 100 written with a decimal point or exponent");
  CHECK(ReadError(R"({"v": "7"})", Int) == "f.json: /v: expected an integer, found a string");
  CHECK(ReadError(R"({"v": 18446744073709551616})", Seed) ==
        "f.json: /v: value 1.8446744073709552e+19 is out of range [0, 18446744073709551615]");
  CHECK(ReadError(R"({"v": -1})", Seed) == "f.json: /v: value -1 is out of range [0, 18446744073709551615]");
  CHECK(ReadError(R"({"v": 0.5})", Seed) == "f.json: /v: expected a non-negative integer, found a fraction");
  CHECK(ReadError(R"({"v": 5.0})", Seed) ==
        "f.json: /v: expected a non-negative integer, found 5 written with a decimal point or exponent");
}

TEST_CASE("number ranges print whole numbers without a fraction", "[base][json]") {
  auto Unit = [](ObjectReader& r) {
    double v = 0;
    return r.Number("v", &v, 0, 1);
  };
  auto Threshold = [](ObjectReader& r) {
    double v = 0;
    return r.Number("v", &v, 0.1, 3);
  };
  CHECK(ReadError(R"({"v": 2})", Unit) == "f.json: /v: value 2 is out of range [0, 1]");
  CHECK(ReadError(R"({"v": -0.25})", Unit) == "f.json: /v: value -0.25 is out of range [0, 1]");
  CHECK(ReadError(R"({"v": 0})", Threshold) == "f.json: /v: value 0 is out of range [0.1, 3]");
}

TEST_CASE("diagnostics about another file get no excerpt of this one", "[base]") {
  Diagnostic d = TextError(1, 3, "unknown name 'q'");
  d.file = "task.fit";
  CHECK(FormatDiagnostic("exp.json", d, "{\"task\": 1}") == "task.fit:1:3: unknown name 'q'");
  CHECK(SourceExcerpt("a\nxyz q\n", 2, 5) == "\n  xyz q\n      ^");
  Diagnostics addressed;
  AddressTextErrors({TextError(2, 14, "unknown name 'q'"), PathError("", "empty")}, "/task/source", &addressed);
  REQUIRE(addressed.size() == 2);
  CHECK(FormatDiagnostic("exp.json", addressed[0], "{\n\"task\": 1}") ==
        "exp.json: /task/source: line 2, column 14: unknown name 'q'");
  CHECK(FormatDiagnostic("exp.json", addressed[1]) == "exp.json: /task/source: empty");
}
