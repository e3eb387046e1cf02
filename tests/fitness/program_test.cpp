// The public API of the fitness language: programs, params, non-finite reports, the
// disassembler, helpers, and a golden hash of many evaluations (native and WebAssembly alike).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <new>
#include <sstream>
#include <string>

#include "core/base/hash.h"
#include "core/base/names.h"
#include "core/base/rng.h"
#include "core/fitness/fitness.h"

// Counts heap allocations while `gCountAllocations` is set, to check that evaluation makes none.
namespace {
bool gCountAllocations = false;
long gAllocations = 0;
}  // namespace

// GCC 12 takes malloc and free inside replacement operators for a new/free mismatch.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t size) {
  if (gCountAllocations) ++gAllocations;
  if (void* p = std::malloc(size > 0 ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

namespace {

using kgp::base::Diagnostics;
using kgp::fitness::FitnessInputs;
using kgp::fitness::Program;

Program MustCompile(const std::string& source, const std::map<std::string, double>& overrides = {}) {
  Program p;
  Diagnostics diags;
  bool ok = kgp::fitness::Compile(source, overrides, &p, &diags);
  INFO(kgp::base::FormatDiagnostics("test.fit", diags, source));
  REQUIRE(ok);
  return p;
}

std::string ReadAsset(const std::string& name) {
  std::ifstream in(std::string(KGP_SOURCE_DIR) + "/assets/fitness/" + name);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Exercises every operation, a computed index, both kinds of jump, and a division that is
// sometimes by zero.
const char kEverything[] = R"(
param gain = 3;
let turn = m1 - m2;
let near = max(s);
let bright = 500 - min(l);
let k = s[clamp(abs(m1) % 8, 0, 7)];
let smooth = sqrt(abs(turn) + 1) * exp(-near / 1023) + log(1 + mean(l));
let pick = if near > 800 and not collided then -near / (1 + abs(turn))
           else if bright > 300 or speed > 40 then bright % 7
           else smooth;
gain * pick + k / 1023 - (x - y) * 0.001 + heading / 360 + min(m1, m2, 0)
  + (sum(s) / 8 == mean(s)) + (l[2] != l[3]) + (s0 <= s1) - (s4 >= 512) + 1 / (3 + turn)
)";

FitnessInputs RandomStep(kgp::base::Rng& rng) {
  FitnessInputs in;
  in.m1 = kgp::base::UniformIntRange(rng, -10, 10);
  in.m2 = kgp::base::UniformIntRange(rng, -10, 10);
  for (double& s : in.s) s = kgp::base::UniformIntRange(rng, 0, 1023);
  for (double& l : in.l) l = kgp::base::UniformIntRange(rng, 50, 500);
  in.collided = kgp::base::UniformInt(rng, 2);
  in.speed = kgp::base::UniformReal(rng, -80, 80);
  in.x = kgp::base::UniformReal(rng, 0, 1000);
  in.y = kgp::base::UniformReal(rng, 0, 1000);
  in.heading = kgp::base::UniformReal(rng, -180, 180);
  return in;
}

}  // namespace

TEST_CASE("fitness: a default program evaluates to 0", "[fitness]") {
  Program p;
  CHECK(p.Evaluate(FitnessInputs{}) == 0);
  CHECK(p.Params().empty());
  CHECK(p.InstructionCount() == 1);
}

TEST_CASE("fitness: inputs by name follow FitnessInputs", "[fitness]") {
  const std::vector<std::string>& names = kgp::fitness::InputNames();
  REQUIRE(names.size() == 23);
  CHECK(names.front() == "m1");
  CHECK(names[2] == "s0");
  CHECK(names[17] == "l7");
  CHECK(names.back() == "heading");
  FitnessInputs in;
  for (std::size_t i = 0; i < names.size(); ++i) REQUIRE(kgp::fitness::SetInput(&in, names[i], 100.0 + i));
  CHECK(in.m1 == 100);
  CHECK(in.m2 == 101);
  CHECK(in.s[0] == 102);
  CHECK(in.s[7] == 109);
  CHECK(in.l[0] == 110);
  CHECK(in.l[7] == 117);
  CHECK(in.collided == 118);
  CHECK(in.speed == 119);
  CHECK(in.x == 120);
  CHECK(in.y == 121);
  CHECK(in.heading == 122);
  CHECK_FALSE(kgp::fitness::SetInput(&in, "s8", 1));
  // Each name reads the matching field.
  for (std::size_t i = 0; i < names.size(); ++i) CHECK(MustCompile(names[i]).Evaluate(in) == 100.0 + i);
}

TEST_CASE("fitness: params: declared, overridden, changed without recompiling", "[fitness][params]") {
  const std::string source = "param alpha = 10;\nparam beta = 1;\nalpha * m1 + beta";
  Program p = MustCompile(source);
  REQUIRE(p.Params().size() == 2);
  CHECK(p.Params()[0].name == "alpha");
  CHECK(p.Params()[0].defaultValue == 10);
  CHECK(p.Params()[0].value == 10);
  CHECK(p.Params()[0].line == 1);
  CHECK(p.Params()[0].column == 7);
  CHECK(p.Params()[1].line == 2);
  FitnessInputs in;
  in.m1 = 2;
  CHECK(p.Evaluate(in) == 21);

  Program copy = p;
  CHECK(copy.SetParam("alpha", -1));
  CHECK(copy.Evaluate(in) == -1);
  CHECK(copy.Params()[0].value == -1);
  CHECK(copy.Params()[0].defaultValue == 10);
  CHECK(p.Evaluate(in) == 21);  // copies have their own params
  CHECK_FALSE(copy.SetParam("gamma", 1));
  CHECK_FALSE(copy.SetParam("alpha", NAN));
  CHECK_FALSE(copy.SetParam("alpha", INFINITY));
  CHECK(copy.Params()[0].value == -1);

  Program overridden = MustCompile(source, {{"beta", 5}});
  CHECK(overridden.Evaluate(in) == 25);
  CHECK(overridden.Params()[1].value == 5);
  CHECK(overridden.Params()[1].defaultValue == 1);
}

TEST_CASE("fitness: a failed compile leaves the program as it was", "[fitness]") {
  Program p = MustCompile("m1 * 2");
  Diagnostics diags;
  CHECK_FALSE(kgp::fitness::Compile("m1 *", &p, &diags));
  REQUIRE(diags.size() == 1);
  FitnessInputs in;
  in.m1 = 4;
  CHECK(p.Evaluate(in) == 8);
  CHECK_FALSE(kgp::fitness::Compile("param a = 1; a", {{"b", 2}}, &p, &diags));
  CHECK(p.Evaluate(in) == 8);
}

TEST_CASE("fitness: warnings come with a successful compile", "[fitness]") {
  Program p;
  Diagnostics diags;
  REQUIRE(kgp::fitness::Compile("let unused = s0;\nparam p = 2;\nm1", &p, &diags));
  REQUIRE(diags.size() == 2);
  CHECK(diags[0].severity == kgp::base::Severity::kWarning);
  CHECK(diags[0].message == "let 'unused' is never used");
  CHECK(diags[1].message == "param 'p' is never used");
  CHECK_FALSE(kgp::base::HasErrors(diags));
}

TEST_CASE("fitness: diagnostics print as file:line:col, the line and a caret", "[fitness]") {
  const std::string source = "param alpha = 10;\nalpah * (abs(m1) + abs(m2))";
  Program p;
  Diagnostics diags;
  REQUIRE_FALSE(kgp::fitness::Compile(source, &p, &diags));
  CHECK(kgp::base::FormatDiagnostics("task.fit", diags, source) ==
        "task.fit:2:1: unknown name 'alpah' (did you mean 'alpha'?)\n"
        "  alpah * (abs(m1) + abs(m2))\n"
        "  ^\n");
}

TEST_CASE("fitness: non-finite results: the worst fitness, reported once with the location", "[fitness][nonfinite]") {
  Program p = MustCompile("let q = s0 / m1;\nq + 1");
  kgp::fitness::NonFiniteReport report;
  FitnessInputs in;
  in.s[0] = 5;
  in.m1 = 2;
  CHECK(kgp::fitness::EvaluateFitness(p, in, &report) == 3.5);
  CHECK(report.count == 0);
  in.m1 = 0;
  CHECK(kgp::fitness::EvaluateFitness(p, in, &report) == kgp::fitness::kWorstFitness);
  CHECK(kgp::fitness::kWorstFitness == -1.7976931348623157e308);
  CHECK(report.count == 1);
  CHECK(report.first.severity == kgp::base::Severity::kWarning);
  CHECK(report.first.line == 1);
  CHECK(report.first.column == 12);
  CHECK(report.first.message == "fitness is inf: division by zero: 5 / 0");
  CHECK(report.firstInputs.m1 == 0);
  in.s[0] = 0;  // 0 / 0 now, but the first report stays
  CHECK(kgp::fitness::EvaluateFitness(p, in, &report) == kgp::fitness::kWorstFitness);
  CHECK(report.count == 2);
  CHECK(report.first.message == "fitness is inf: division by zero: 5 / 0");
  CHECK(kgp::fitness::EvaluateFitness(p, in, nullptr) == kgp::fitness::kWorstFitness);  // no report wanted
}

TEST_CASE("fitness: non-finite explanations find the operation that caused it", "[fitness][nonfinite]") {
  struct Example {
    const char* source;
    FitnessInputs in;
    int line, column;
    const char* message;
  };
  FitnessInputs zero, nanS3, negative;
  nanS3.s[3] = NAN;
  negative.m1 = -1;
  negative.m2 = -4;
  const Example examples[] = {
      // The first non-finite value is absorbed by min; the square root is what reaches the result.
      {"min(1 / m1, 5) + sqrt(m2)", negative, 1, 18, "fitness is nan: square root of a negative number: sqrt(-4)"},
      {"min(1 / s0, 5) + 1", zero, 0, 0, ""},  // finite: nothing to explain
      {"let a = s3 * 2;\na + 1", nanS3, 1, 9, "fitness is nan: input 's3' is nan"},
      {"s3", nanS3, 1, 1, "fitness is nan: input 's3' is nan"},
      // A NaN condition makes the if NaN; the report points at where the NaN began.
      {"if sqrt(m1) > 1 then 1 else 2", negative, 1, 4, "fitness is nan: square root of a negative number: sqrt(-1)"},
      {"if m1 > 0 then 1 else if sqrt(m1) > 1 then exp(2) else 3", negative, 1, 26,
       "fitness is nan: square root of a negative number: sqrt(-1)"},
      {"log(m1) * 2", zero, 1, 1, "fitness is -inf: logarithm of zero: log(0)"},
      {"exp(700 - m1 * 100)", negative, 1, 1, "fitness is inf: overflow: exp(800)"},
      {"(m1 - 1e308) * 10", negative, 1, 14, "fitness is -inf: overflow: -1e+308 * 10"},
      {"s[m1 + 9]", negative, 1, 1, "fitness is nan: no element 8 in 's' (its indices are the integers 0 to 7)"},
      {"l[s3]", nanS3, 1, 3, "fitness is nan: input 's3' is nan"},
      {"m2 % (m1 + 1)", negative, 1, 4, "fitness is nan: remainder of a division by zero: -4 % 0"},
      {"not s3", nanS3, 1, 5, "fitness is nan: input 's3' is nan"},
      {"s3 > 1 and 1", nanS3, 1, 1, "fitness is nan: input 's3' is nan"},
      {"sum(s) - 1", nanS3, 1, 1, "fitness is nan: sum(s) is nan (an element is not finite, or the sum overflows)"},
  };
  for (const Example& e : examples) {
    INFO(e.source);
    Program p = MustCompile(e.source);
    kgp::base::Diagnostic d = p.ExplainNonFinite(e.in);
    CHECK(d.message == e.message);
    CHECK(d.line == e.line);
    CHECK(d.column == e.column);
  }
}

TEST_CASE("fitness: disassembly shows registers by name and the source positions", "[fitness]") {
  // A small if whose branches test nothing becomes a select; a larger one jumps, its
  // comparison fused with the jump.
  Program small = MustCompile("param k = 2;\nlet a = abs(m1);\nif a > 3 then k * a else s[m2]");
  CHECK(small.Disassemble() ==
        "; 6 instructions; registers: 23 inputs, 1 param, 1 constant, 1 let, 3 temporaries\n"
        "; param k = 2 (default 2)\n"
        "    0  2:9     abs         a, m1\n"
        "    1  3:17    mul         t0, k, a\n"
        "    2  3:26    index       t1, s[m2]\n"
        "    3  3:6     gt          t2, a, 3\n"
        "    4  3:1     select      t0, t2 ? t0 : t1\n"
        "    5  3:1     return      t0\n");
  FitnessInputs in;
  in.m1 = -5;
  CHECK(small.Evaluate(in) == 10);
  in.m1 = NAN;  // a NaN condition makes the if NaN
  CHECK(std::isnan(small.Evaluate(in)));

  Program jumps = MustCompile("param k = 2;\nlet a = abs(m1);\nif a > 3 then exp(k) * a else s[m2]");
  CHECK(jumps.Disassemble() ==
        "; 8 instructions; registers: 23 inputs, 1 param, 1 constant, 1 let, 2 temporaries\n"
        "; param k = 2 (default 2)\n"
        "    0  2:9     abs         a, m1\n"
        "    1  3:6     unless.gt   a, 3 -> 6\n"
        "    2  3:1     nan.exit    t0 -> 7\n"
        "    3  3:15    exp         t1, k\n"
        "    4  3:22    mul         t0, t1, a\n"
        "    5  3:1     jump        -> 7\n"
        "    6  3:31    index       t0, s[m2]\n"
        "    7  3:1     return      t0\n");
  jumps.SetParam("k", 0.5);
  CHECK(jumps.Disassemble().find("; param k = 0.5 (default 2)") != std::string::npos);
  in.m1 = 1;
  in.m2 = 3;
  in.s[3] = 40;
  CHECK(jumps.Evaluate(in) == 40);
  in.m2 = -1;
  CHECK(std::isnan(jumps.Evaluate(in)));
  in.m1 = NAN;
  CHECK(std::isnan(jumps.Evaluate(in)));
}

TEST_CASE("fitness: folding leaves no work for constants", "[fitness]") {
  CHECK(MustCompile("1000 / 20 * 3 + abs(-2) - min(4, 5)").InstructionCount() == 1);  // a return only
  CHECK(MustCompile("if 2 > 1 then m1 else m2").InstructionCount() == 1);
  CHECK(MustCompile("s[1 + 2] * 2").InstructionCount() == 2);
}

TEST_CASE("fitness: evaluation allocates nothing", "[fitness]") {
  Program p = MustCompile(kEverything);
  kgp::base::Rng rng(7, 7);
  FitnessInputs in = RandomStep(rng);
  kgp::fitness::NonFiniteReport report;
  gAllocations = 0;
  gCountAllocations = true;
  double sum = 0;
  for (int i = 0; i < 1000; ++i) {
    sum += p.Evaluate(in);
    in.m1 = i % 21 - 10;
    sum += kgp::fitness::EvaluateFitness(p, in, nullptr);
  }
  gCountAllocations = false;
  CHECK(gAllocations == 0);
  CHECK(sum != 0);
}

TEST_CASE("fitness: ClosestName suggests a near miss or nothing", "[fitness]") {
  using kgp::base::ClosestName;
  const std::vector<std::string> names = {"alpha", "beta", "m1", "m2", "s0", "speed", "If"};
  CHECK(ClosestName("alpah", names) == "alpha");  // a swap is one edit
  CHECK(ClosestName("alpa", names) == "alpha");
  CHECK(ClosestName("bet", names) == "beta");
  CHECK(ClosestName("S0", names) == "s0");  // case alone beats other one-edit matches
  CHECK(ClosestName("spede", names) == "speed");
  CHECK(ClosestName("gamma", names).empty());
  CHECK(ClosestName("q", names).empty());      // one letter: no guess
  CHECK(ClosestName("alpha", names).empty());  // itself is not a suggestion
  CHECK(ClosestName(std::string(100, 'a'), names).empty());
}

// The same inputs give bit-identical results on every platform: this constant is checked by
// the native and the WebAssembly test binaries alike.
TEST_CASE("fitness: fitness evaluation golden hash", "[fitness][golden]") {
  std::vector<Program> programs = {MustCompile(ReadAsset("obstacle_avoidance.fit")),
                                   MustCompile(ReadAsset("wall_following.fit")),
                                   MustCompile(ReadAsset("light_avoidance.fit")), MustCompile(kEverything)};
  kgp::base::Rng rng(2024, 11);
  kgp::base::Hasher h;
  kgp::fitness::NonFiniteReport report;
  for (int i = 0; i < 5000; ++i) {
    FitnessInputs in = RandomStep(rng);
    for (const Program& p : programs) h.Add(kgp::fitness::EvaluateFitness(p, in, &report));
  }
  h.Add(static_cast<std::int64_t>(report.count));
  CHECK(report.count > 0);  // the division by (3 + turn) is sometimes by zero
  CHECK(h.HexDigest() == "8ca4988165378e3f");
}

TEST_CASE("fitness: comments hold UTF-8 text only (the script is written into JSON files)", "[fitness]") {
  Program p;
  Diagnostics diags;
  CHECK(kgp::fitness::Compile("# caf\xC3\xA9 \xE2\x82\xAC\nm1", &p, &diags));
  CHECK_FALSE(kgp::fitness::Compile("m1 + m2\n\n# caf\xFF and \xE9\n", &p, &diags));
  REQUIRE(diags.size() == 1);
  CHECK(kgp::base::FormatDiagnostic("task.fit", diags[0]) == "task.fit:3:6: a byte that is not UTF-8 (0xFF) in a comment");
}
