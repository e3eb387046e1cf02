#include <catch2/catch.hpp>

#include <climits>

#include "core/gp/linear.h"
#include "core/gp/linear_text.h"
#include "tests/gp/gp_test_util.h"

using namespace kgp;
using namespace kgp::gp;
using namespace kgp::gp::testing;

namespace {

LinearProgram Parse(const std::string& text, int maxInstructions = 64) {
  LinearProgram p;
  base::Diagnostics ds;
  INFO(text);
  REQUIRE(ParseLinearProgram(text, maxInstructions, &p, &ds));
  return p;
}

ProgramOutputs Run(const std::string& text, const ProgramInputs& in) {
  LinearState state;
  return RunLinear(Parse(text), in, &state);
}

std::string ParseError(const std::string& text, int maxInstructions = 4) {
  LinearProgram p;
  base::Diagnostics ds;
  return OnlyError(ParseLinearProgram(text, maxInstructions, &p, &ds), ds);
}

}  // namespace

TEST_CASE("hand-written linear programs compute their outputs", "[gp]") {
  ProgramInputs in = CountingInputs(100, 200);
  ProgramOutputs out = Run("a = s0 + 120\nm1 = a SHL 1\nm2 = l3 - a\n", in);
  CHECK(out.m1 == 440);
  CHECK(out.m2 == 203 - 220);
  out = Run("m1 = s1 * l1\nm2 = s7 XOR 6\n", in);
  CHECK(out.m1 == 101 * 201);
  CHECK(out.m2 == (107 ^ 6));
  out = Run("b = a + 5\nc = b OR 16\nm1 = c AND 20\nm2 = f - 1\n", in);  // a and f start at 0
  CHECK(out.m1 == ((5 | 16) & 20));
  CHECK(out.m2 == -1);
  out = Run("a = s0 - 8191\nm1 = a SHR 1\nm2 = s0 SHL 8191\n", in);  // 8191 & 31 = 31
  CHECK(out.m1 == -4046);  // −8091 SHR 1: the arithmetic shift rounds toward −∞
  CHECK(out.m2 == 0);
  out = Run("a = l0 SHL 22\nm1 = a * a\nm2 = a + a\n", in);  // 200·2^22 overflows
  CHECK(out.m1 == 0);
  CHECK(out.m2 == static_cast<std::int32_t>(static_cast<std::uint32_t>(200u << 22) * 2u));
  out = Run("m1 = s0 + 1\nm1 = s1 + 2\n", in);
  CHECK(out.m1 == 103);  // the last write wins
  CHECK(out.m2 == 0);    // never written
}

TEST_CASE("the memory option carries registers between steps", "[gp]") {
  LinearProgram p = Parse("a = a + 1\nm1 = a + 0\n");
  ProgramInputs in;
  LinearState memory;
  for (int step = 1; step <= 5; ++step) CHECK(RunLinear(p, in, &memory).m1 == step);
  CHECK(memory.reg[2] == 5);  // a
  LinearState fresh;
  CHECK(RunLinear(p, in, &fresh).m1 == 1);
  // m2 keeps its last value when the program does not write it.
  LinearProgram q = Parse("a = s0 + 0\n");
  memory.reg[1] = 77;
  CHECK(RunLinear(q, in, &memory).m2 == 77);
}

TEST_CASE("instruction words encode every field and every word decodes validly", "[gp]") {
  Instruction ins = Parse("e = l2 XOR 8191\n")[0];
  std::uint32_t w = EncodeInstruction(ins);
  CHECK((w & 7u) == 6u);                       // e
  CHECK(((w >> 3) & 7u) == 5u);                // XOR
  CHECK(((w >> 6) & 31u) == 10u);              // l2
  CHECK(((w >> 11) & 1u) == 1u);               // constant
  CHECK(((w >> 12) & 8191u) == 8191u);
  CHECK(DecodeInstruction(w) == ins);
  base::Rng rng(21);
  for (int n = 0; n < 20000; ++n) {
    Instruction r = RandomInstruction(rng);
    REQUIRE(DecodeInstruction(EncodeInstruction(r)) == r);
    std::uint32_t word = rng.Next32();
    Instruction d = DecodeInstruction(word);
    REQUIRE(ValidateLinear({d}, 1).empty());
    REQUIRE(DecodeInstruction(EncodeInstruction(d)) == d);
  }
  // Register fields past 21 wrap modulo 22.
  CHECK(DecodeInstruction(27u << 6).source == 5);
  CHECK(DecodeInstruction(31u << 12).operand == 9);
}

TEST_CASE("bit-wise mutation always changes one field and keeps the instruction valid", "[gp]") {
  base::Rng rng(22);
  int kindFlips = 0;
  for (int n = 0; n < 20000; ++n) {
    Instruction before = RandomInstruction(rng);
    Instruction after = before;
    MutateInstruction(rng, &after);
    REQUIRE(ValidateLinear({after}, 1).empty());
    CHECK(after != before);
    int changed = (after.dest != before.dest) + (after.op != before.op) + (after.source != before.source) +
                  (after.immediate != before.immediate);
    if (after.immediate != before.immediate) ++kindFlips;
    else changed += after.operand != before.operand;
    CHECK(changed == 1);
  }
  // One bit in 25 (constant) or 17 (register) is the kind bit: about 1/21 of all mutations.
  CHECK(kindFlips / 20000.0 == Approx(0.5 / 25 + 0.5 / 17).margin(0.006));
  LinearProgram p(1000, Instruction{});
  int mutated = MutateLinear(rng, &p, 0.05);
  CHECK(mutated > 20);
  CHECK(mutated < 80);
}

TEST_CASE("thousands of linear crossovers keep lengths within 1..max", "[gp]") {
  base::Rng rng(23);
  const int maxLen = 12;
  std::vector<LinearProgram> pop;
  for (int i = 0; i < 20; ++i) pop.push_back(RandomLinearProgram(rng, maxLen));
  int crossed = 0;
  for (int n = 0; n < 5000; ++n) {
    std::size_t i = base::UniformInt(rng, 20), j = base::UniformInt(rng, 20);
    if (i == j) continue;
    std::size_t before = pop[i].size() + pop[j].size();
    crossed += CrossoverLinear(rng, &pop[i], &pop[j], maxLen);
    CHECK(pop[i].size() + pop[j].size() == before);
    MutateLinear(rng, &pop[i], 0.05);
    REQUIRE(ValidateLinear(pop[i], maxLen).empty());
    REQUIRE(ValidateLinear(pop[j], maxLen).empty());
  }
  CHECK(crossed > 3500);
}

TEST_CASE("linear crossover swaps whole segments", "[gp]") {
  base::Rng rng(24);
  LinearProgram a = Parse("a = s0 + 1\na = s0 + 2\na = s0 + 3\n");
  LinearProgram b = Parse("b = l0 + 4\nb = l0 + 5\n");
  for (int n = 0; n < 200; ++n) {
    LinearProgram x = a, y = b;
    REQUIRE(CrossoverLinear(rng, &x, &y, 100));
    // Each child is prefix + other's segment + suffix: its instructions come from the parents.
    for (const Instruction& ins : x) CHECK((ins.dest == 2 || ins.dest == 3));
    int fromB = 0;
    for (const Instruction& ins : x) fromB += ins.dest == 3;
    CHECK(fromB >= 1);
  }
  LinearProgram full = Parse("a = s0 + 1\n"), other = Parse("b = l0 + 4\nb = l0 + 5\n");
  // With a maximum of 2, only swaps that leave both children at most 2 long are taken.
  for (int n = 0; n < 50; ++n) {
    LinearProgram x = full, y = other;
    if (CrossoverLinear(rng, &x, &y, 2)) {
      CHECK(x.size() <= 2);
      CHECK(y.size() <= 2);
    } else {
      CHECK(x == full);
      CHECK(y == other);
    }
  }
}

TEST_CASE("random linear programs have lengths 1..max and round-trip through text", "[gp]") {
  base::Rng rng(25);
  int seen[9] = {};
  for (int n = 0; n < 2000; ++n) {
    LinearProgram p = RandomLinearProgram(rng, 8);
    REQUIRE(ValidateLinear(p, 8).empty());
    ++seen[p.size()];
    std::string text = FormatLinearProgram(p);
    LinearProgram back;
    base::Diagnostics ds;
    INFO(text);
    REQUIRE(ParseLinearProgram(text, 8, &back, &ds));
    CHECK(back == p);
    CHECK(FormatLinearProgram(back) == text);
  }
  CHECK(seen[0] == 0);
  for (int len = 1; len <= 8; ++len) CHECK(seen[len] > 150);
}

TEST_CASE("linear text allows spacing, blank lines and comments", "[gp]") {
  LinearProgram p = Parse("; light avoider\n\n  a=s0+120   ; scale\r\nm1 = a SHL l3");
  CHECK(FormatLinearProgram(p) == "a = s0 + 120\nm1 = a SHL l3\n");
}

TEST_CASE("bad linear text gives one located diagnostic", "[gp]") {
  CHECK(ParseError("") == "1:1: the program has no instructions");
  CHECK(ParseError("; nothing\n\n") == "3:1: the program has no instructions");
  CHECK(ParseError("s0 = a + 1") == "1:1: 's0' is an input and cannot be assigned (destinations: m1, m2, a..f)");
  CHECK(ParseError("g = a + 1") == "1:1: expected a destination (m1, m2, a..f), found 'g'");
  CHECK(ParseError("M1 = a + 1") == "1:1: expected a destination (m1, m2, a..f), found 'M1' (did you mean 'm1'?)");
  CHECK(ParseError("a + s0") == "1:3: expected '=' after 'a', found '+'");
  CHECK(ParseError("a = m1 + 1") == "1:5: 'm1' is an output and cannot be read");
  CHECK(ParseError("a = s9 + 1") == "1:5: expected a register (s0..s7, l0..l7, a..f), found 's9' (did you mean 's0'?)");
  CHECK(ParseError("a = 5 + s0") == "1:5: expected a register (s0..s7, l0..l7, a..f), found '5'");
  CHECK(ParseError("a = s0 shl 2") == "1:8: expected an operator (+ - * SHL SHR XOR OR AND), found 'shl' (did you mean 'SHL'?)");
  CHECK(ParseError("a = s0 / 2") == "1:8: expected an operator (+ - * SHL SHR XOR OR AND), found '/'");
  CHECK(ParseError("a = s0 + 8192") == "1:10: expected a constant in 0..8191, found '8192'");
  CHECK(ParseError("a = s0 + -1") == "1:10: expected a register (s0..s7, l0..l7, a..f) or a constant 0..8191, found '-'");
  CHECK(ParseError("a = s0 + m2") == "1:10: 'm2' is an output and cannot be read");
  CHECK(ParseError("a = s0 + ff") == "1:10: expected a register (s0..s7, l0..l7, a..f) or a constant 0..8191, found 'ff' (did you mean 'f'?)");
  CHECK(ParseError("a = s0 + 1 + 2") == "1:12: expected the end of the line after the instruction, found '+'");
  CHECK(ParseError("a = s0 +\nb = s1 + 1") == "1:9: expected a register (s0..s7, l0..l7, a..f) or a constant 0..8191, found the end of the line");
  CHECK(ParseError("a = s0 + 1\n\nb = s1 +") == "3:9: expected a register (s0..s7, l0..l7, a..f) or a constant 0..8191, found the end of the text");
  CHECK(ParseError("a = s0 + 1\na = s0 + 1\na = s0 + 1\na = s0 + 1\na = s0 + 1\n") ==
        "5:1: more than 4 instructions (the maximum)");
  CHECK(ParseError("a = s0 + 1\na = s0 + 1\na = s0 + 1\na = s0 + 1\n; ok\n") == "(parsed)");
}

TEST_CASE("mangled linear text is parsed or rejected, never accepted invalid", "[gp]") {
  base::Rng rng(26);
  const char alphabet[] = "abcdefm12s0l7+-*=SHLRXORAND 8191;\n";
  for (int n = 0; n < 3000; ++n) {
    std::string text = FormatLinearProgram(RandomLinearProgram(rng, 8));
    int edits = 1 + static_cast<int>(base::UniformInt(rng, 4));
    for (int e = 0; e < edits; ++e) {
      std::size_t at = base::UniformInt(rng, static_cast<std::uint32_t>(text.size()));
      char c = alphabet[base::UniformInt(rng, sizeof alphabet - 1)];
      if (base::UniformInt(rng, 2) == 0) text[at] = c;
      else text.erase(at, 1);
    }
    LinearProgram p;
    base::Diagnostics ds;
    if (ParseLinearProgram(text, 8, &p, &ds)) {
      CHECK(ValidateLinear(p, 8).empty());
    } else {
      REQUIRE(ds.size() == 1);
      CHECK(ds[0].line >= 1);
      CHECK(ds[0].column >= 1);
    }
  }
}
