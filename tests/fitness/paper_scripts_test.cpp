// The paper's three fitness functions (assets/fitness/*.fit) on hand-computed inputs.
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "core/fitness/fitness.h"

namespace {

using kgp::fitness::FitnessInputs;
using kgp::fitness::Program;

std::string ReadAsset(const std::string& name) {
  std::ifstream in(std::string(KGP_SOURCE_DIR) + "/assets/fitness/" + name);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

Program CompileAsset(const std::string& name, const std::map<std::string, double>& overrides = {}) {
  Program program;
  kgp::base::Diagnostics diags;
  bool ok = kgp::fitness::Compile(ReadAsset(name), overrides, &program, &diags);
  INFO(kgp::base::FormatDiagnostics(name, diags));
  REQUIRE(ok);
  CHECK(diags.empty());  // no warnings either
  return program;
}

FitnessInputs Step(double m1, double m2, std::initializer_list<double> s = {}, std::initializer_list<double> l = {}) {
  FitnessInputs in;
  in.m1 = m1;
  in.m2 = m2;
  int i = 0;
  for (double v : s) in.s[i++] = v;
  i = 0;
  for (double v : l) in.l[i++] = v;
  return in;
}

}  // namespace

// alpha * (|m1| + |m2| - |m1 - m2|) - beta * (s0 + ... + s7), alpha 10, beta 1.
TEST_CASE("fitness: obstacle avoidance (equation 3.4)", "[fitness][paper]") {
  Program p = CompileAsset("obstacle_avoidance.fit");
  CHECK(p.Evaluate(Step(10, 10)) == 200);                                 // full speed ahead, nothing near
  CHECK(p.Evaluate(Step(5, -5)) == 0);                                    // spinning on the spot
  CHECK(p.Evaluate(Step(10, 5, {100, 200, 0, 0, 0, 0, 0, 50})) == -250);  // 10*10 - 350
  CHECK(p.Evaluate(Step(-7, -3, {1023, 1023, 1023, 1023, 1023, 1023, 1023, 1023})) == -8124);      // 10*6 - 8184
  CHECK(p.Evaluate(Step(0, 0, {0, 0, 0, 0, 0, 0, 0, 0}, {50, 50, 50, 50, 50, 50, 50, 50})) == 0);  // light ignored

  Program tuned = CompileAsset("obstacle_avoidance.fit", {{"alpha", 2}, {"beta", 0.5}});
  CHECK(tuned.Evaluate(Step(10, 10, {1000})) == -460);  // 2*20 - 0.5*1000
  REQUIRE(tuned.Params().size() == 2);
  CHECK(tuned.Params()[0].name == "alpha");
  CHECK(tuned.Params()[0].defaultValue == 10);
  CHECK(tuned.Params()[0].value == 2);
}

// Algorithm 3.1: Left = s0+s1+s2, Right = s5+s4+s3; SidePart(x) = 1000 - x if x > 1023,
// 50x if x < 20, else 1000; fitness = 100 * MotorPart + 1 * (SidePart(Right) + SidePart(Left)).
TEST_CASE("fitness: wall following (Algorithm 3.1), every branch on both sides", "[fitness][paper]") {
  Program p = CompileAsset("wall_following.fit");
  // Both sides too close (> 1023): Left 1500, Right 1200; motor 20.
  CHECK(p.Evaluate(Step(10, 10, {500, 500, 500, 400, 400, 400})) == 2000 - 200 - 500);
  // Both sides too far (< 20): Left 10, Right 6; motor 3 + 2 - 5 = 0.
  CHECK(p.Evaluate(Step(3, -2, {5, 5, 0, 1, 2, 3})) == 50 * 6 + 50 * 10);
  // Both sides in the band, at its edges: Left exactly 20, Right exactly 1023; motor 8.
  CHECK(p.Evaluate(Step(4, 6, {20, 0, 0, 1023, 0, 0})) == 800 + 1000 + 1000);
  // Left too close (3069), Right too far (0); backwards at full speed, motor 20.
  CHECK(p.Evaluate(Step(-10, -10, {1023, 1023, 1023, 0, 0, 0})) == 2000 + (1000 - 3069) + 0);
  // Left too far (19), Right in the band (500); standing still.
  CHECK(p.Evaluate(Step(0, 0, {0, 0, 19, 0, 500, 0})) == 50 * 19 + 1000);
  // Left in the band (600), Right just too close (1024); motor 2.
  CHECK(p.Evaluate(Step(1, 1, {0, 600, 0, 0, 0, 1024})) == 200 + (1000 - 1024) + 1000);
  // The back sensors s6 and s7 do not count.
  CHECK(p.Evaluate(Step(1, 1, {0, 600, 0, 0, 0, 1024, 1023, 1023})) == 1176);

  // The sensor weights a0..a5 and alpha, beta are params.
  Program weighted = CompileAsset("wall_following.fit", {{"a0", 2}, {"beta", 3}, {"alpha", 1}});
  CHECK(weighted.Evaluate(Step(2, 2, {10, 0, 0, 0, 0, 0})) == 4 + 3 * (0 + 1000));  // Left 2*10 = 20: in band
  CHECK(p.Params().size() == 8);
}

// alpha * (|m1| + |m2| - |m1 - m2|) - beta * (4000 - (l0 + ... + l7)), alpha 10, beta 1.
TEST_CASE("fitness: light avoidance (equation 3.5)", "[fitness][paper]") {
  Program p = CompileAsset("light_avoidance.fit");
  const std::initializer_list<double> dark = {500, 500, 500, 500, 500, 500, 500, 500};
  const std::initializer_list<double> lamp = {50, 50, 50, 50, 50, 50, 50, 50};
  CHECK(p.Evaluate(Step(10, 10, {}, dark)) == 200);
  CHECK(p.Evaluate(Step(10, 10, {}, lamp)) == 200 - 3600);
  CHECK(p.Evaluate(Step(10, -10, {}, {500, 500, 500, 500, 500, 500, 100, 100})) == -800);
  CHECK(p.Evaluate(Step(6, 8, {}, {300, 300, 300, 300, 300, 300, 300, 300})) == 120 - 1600);
  CHECK(p.Evaluate(Step(10, 10, {1023, 1023}, dark)) == 200);  // proximity ignored
}

TEST_CASE("fitness: the paper scripts report a non-finite input with its location", "[fitness][paper]") {
  Program p = CompileAsset("wall_following.fit");
  FitnessInputs in = Step(1, 1, {0, 600, 0});
  in.s[0] = NAN;
  kgp::fitness::NonFiniteReport report;
  CHECK(kgp::fitness::EvaluateFitness(p, in, &report) == kgp::fitness::kWorstFitness);
  CHECK(report.count == 1);
  CHECK(report.first.message == "fitness is nan: input 's0' is nan");
  CHECK(report.first.line == 16);  // let left = a0 * s0 + ...
  CHECK(report.first.column == 17);
}
