// No input may hurt the process: each limit gives a clean diagnostic, and nothing crashes.
#include <catch2/catch.hpp>

#include <cmath>
#include <iterator>
#include <string>

#include "core/base/rng.h"
#include "core/fitness/fitness.h"

namespace {

using kgp::base::Diagnostics;

struct Outcome {
  bool ok = false;
  Diagnostics diags;
  kgp::fitness::Program program;
};

Outcome CompileText(const std::string& source) {
  Outcome o;
  o.ok = kgp::fitness::Compile(source, &o.program, &o.diags);
  return o;
}

std::string Repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

bool HasMessage(const Diagnostics& ds, const std::string& text) {
  for (const auto& d : ds)
    if (d.message.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("fitness: source length limit: 16 KiB", "[fitness][limits]") {
  std::string fits = "1" + std::string(kgp::fitness::kMaxSourceBytes - 1, ' ');
  CHECK(CompileText(fits).ok);
  Outcome over = CompileText(fits + " ");
  CHECK_FALSE(over.ok);
  REQUIRE(over.diags.size() == 1);
  CHECK(over.diags[0].message == "the script is 16385 bytes long; the limit is 16384 bytes (it is passed here)");
  CHECK(over.diags[0].line == 1);
  CHECK(over.diags[0].column == 16385);
}

TEST_CASE("fitness: nesting limit: 64 levels", "[fitness][limits]") {
  const int n = kgp::fitness::kMaxDepth;
  Outcome parens = CompileText(Repeat("(", n) + "m1" + Repeat(")", n));
  CHECK(parens.ok);
  CHECK(CompileText(Repeat("-", n) + "m1").ok);
  for (const std::string& deeper :
       {Repeat("(", n + 1) + "m1" + Repeat(")", n + 1), Repeat("-", n + 1) + "m1", Repeat("not ", n + 1) + "m1",
        Repeat("abs(", n + 1) + "m1" + Repeat(")", n + 1), Repeat("if m1 then 1 else ", n + 1) + "2",
        Repeat("m1 + (", 40) + "1" + Repeat(")", 40)}) {
    Outcome o = CompileText(deeper);
    CHECK_FALSE(o.ok);
    REQUIRE(o.diags.size() == 1);
    CHECK(o.diags[0].message == "expression nested too deeply (the limit is 64 levels)");
    CHECK(o.diags[0].line == 1);
  }
  // Long flat chains are not deep: 1000 terms compile (without deep recursion) and evaluate.
  kgp::fitness::FitnessInputs in;
  in.m1 = 1;
  for (const char* op : {" + ", " and ", " * ", " < 5 or "}) {
    INFO(op);
    Outcome chain = CompileText(Repeat(std::string("m1") + op, 999) + "m1");
    REQUIRE(chain.ok);
    double expected = std::string(op) == " + " ? 1000 : 1;
    CHECK(chain.program.Evaluate(in) == expected);
  }
  Outcome args = CompileText("min(" + Repeat("m1, ", 1999) + "0)");
  REQUIRE(args.ok);
  CHECK(args.program.Evaluate(in) == 0);
}

TEST_CASE("fitness: syntax-tree limit: 4096 nodes", "[fitness][limits]") {
  Outcome fits = CompileText(Repeat("m1+", 2047) + "m1");  // 2048 leaves + 2047 operators
  CHECK(fits.ok);
  Outcome over = CompileText(Repeat("m1+", 2048) + "m1");
  CHECK_FALSE(over.ok);
  REQUIRE(over.diags.size() == 1);
  CHECK(over.diags[0].message == "the script is too large (the limit is 4096 expression nodes)");
}

TEST_CASE("fitness: let limit: 256 bindings", "[fitness][limits]") {
  std::string lets;
  for (int i = 0; i < kgp::fitness::kMaxLets; ++i)
    lets += "let v" + std::to_string(i) + " = m1 + " + std::to_string(i) + ";\n";
  Outcome fits = CompileText(lets + "v0 + v255");
  CHECK(fits.ok);
  kgp::fitness::FitnessInputs in;
  CHECK(fits.program.Evaluate(in) == 255);
  Outcome over = CompileText(lets + "let v256 = 1;\nv256");
  CHECK_FALSE(over.ok);
  CHECK(HasMessage(over.diags, "too many let bindings (the limit is 256)"));
}

TEST_CASE("fitness: frame limit: too many distinct constants", "[fitness][limits]") {
  std::string terms;
  for (int i = 1; i <= 1010; ++i) terms += (i > 1 ? "+m1*" : "m1*") + std::to_string(i);
  Outcome o = CompileText(terms);
  CHECK_FALSE(o.ok);
  REQUIRE(o.diags.size() == 1);
  CHECK(HasMessage(o.diags, "the script is too large to evaluate: it needs"));
  CHECK(HasMessage(o.diags, "the limit is 1024"));
}

TEST_CASE("fitness: error limit: at most 20 errors, then a note", "[fitness][limits]") {
  Outcome o = CompileText(Repeat("nope + ", 40) + "1");
  CHECK_FALSE(o.ok);
  REQUIRE(o.diags.size() == kgp::fitness::kMaxErrors + 1);
  CHECK(o.diags.back().message == "too many errors; stopped after 20");
  CHECK(o.diags.back().line == 0);
  CHECK(o.diags.front().line == 1);
}

TEST_CASE("fitness: random bytes and random token soup never crash", "[fitness][limits]") {
  kgp::base::Rng rng(42, 1);
  const char* pieces[] = {"m1",    "s[", "]",   "(",  ")",     "+",     "-",     "*",      "/",   "%",
                          "<",     "==", "and", "or", "not",   "if",    "then",  "else",   "let", "param",
                          "=",     ";",  "1",   "0",  "1e308", "abs(",  "min(",  "sum(s)", ",",   "x",
                          "alpha", "\n", "#",   "@",  "1/0",   "sqrt(", "l[m1]", "clamp("};
  for (int round = 0; round < 300; ++round) {
    std::string source;
    int length = static_cast<int>(kgp::base::UniformInt(rng, 200));
    for (int i = 0; i < length; ++i) {
      if (round % 3 == 0)
        source += static_cast<char>(kgp::base::UniformInt(rng, 256));
      else
        source += std::string(pieces[kgp::base::UniformInt(rng, std::size(pieces))]) + " ";
    }
    Outcome o = CompileText(source);
    CHECK(o.diags.size() <= static_cast<std::size_t>(kgp::fitness::kMaxErrors + 1 + 300));  // warnings are not capped
    if (o.ok) {
      kgp::fitness::FitnessInputs in;
      in.m1 = 3;
      double v = o.program.Evaluate(in);
      CHECK((o.program.ExplainNonFinite(in).line == 0) == std::isfinite(v));
    } else {
      CHECK(kgp::base::HasErrors(o.diags));
    }
  }
}
