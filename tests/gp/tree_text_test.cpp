#include <catch2/catch.hpp>

#include "core/gp/tree_ops.h"
#include "core/gp/tree_text.h"
#include "tests/gp/gp_test_util.h"

using namespace kgp;
using namespace kgp::gp;
using namespace kgp::gp::testing;

namespace {

const TreeLimits kLimits{8, 256};

std::string ParseError(const std::string& text, const TreeLimits& limits = kLimits) {
  TreeProgram p;
  base::Diagnostics ds;
  return OnlyError(ParseTreeProgram(text, limits, &p, &ds), ds);
}

}  // namespace

TEST_CASE("canonical tree text survives a parse and format unchanged", "[gp]") {
  const char* texts[] = {
      "(m1 (Add s0 (Div l3 120)))\n(m2 (IFLTE s2 s3 (Sub s0 l1) 8192))\n",
      "(m1 0)\n(m2 l7)\n",
      "(m1 (SHL (SHR s7 3) (XOR (OR s1 s2) (AND l0 1))))\n(m2 (Mul (Sub 0 s4) 2))\n",
  };
  for (const char* text : texts) {
    TreeProgram p;
    base::Diagnostics ds;
    INFO(text);
    REQUIRE(ParseTreeProgram(text, kLimits, &p, &ds));
    CHECK(ds.empty());
    CHECK(FormatTreeProgram(p) == text);
  }
}

TEST_CASE("random tree programs round-trip through their text", "[gp]") {
  base::Rng rng(11);
  for (TreeInit init : {TreeInit::kFull, TreeInit::kGrow, TreeInit::kRamped}) {
    for (int n = 0; n < 300; ++n) {
      TreeProgram p = RandomProgram(rng, init, 1 + n % 6, kLimits);
      std::string text = FormatTreeProgram(p);
      TreeProgram back;
      base::Diagnostics ds;
      INFO(text);
      REQUIRE(ParseTreeProgram(text, kLimits, &back, &ds));
      CHECK(back == p);
      CHECK(FormatTreeProgram(back) == text);
    }
  }
}

TEST_CASE("tree text may use any layout, comments and order", "[gp]") {
  TreeProgram p;
  base::Diagnostics ds;
  std::string text =
      "; an obstacle avoider\n"
      "(m2\n   (Add s0\n        3))   ; right wheel\n"
      "\t( m1 s1 )\r\n";
  REQUIRE(ParseTreeProgram(text, kLimits, &p, &ds));
  CHECK(FormatTreeProgram(p) == "(m1 s1)\n(m2 (Add s0 3))\n");
}

TEST_CASE("bad tree text gives one located diagnostic", "[gp]") {
  CHECK(ParseError("") == "1:1: missing the (m1 ...) tree");
  CHECK(ParseError("(m1 s0)") == "1:8: missing the (m2 ...) tree");
  CHECK(ParseError("(m1 s0)\n(m1 s1)") == "2:1: a second m1 tree (the first is at line 1)");
  CHECK(ParseError("(m1 (Ad s0 s1))") == "1:6: unknown function 'Ad' (did you mean 'Add'?)");
  CHECK(ParseError("(m1 (add s0 s1))") == "1:6: unknown function 'add' (did you mean 'Add'?)");
  CHECK(ParseError("(m1 (iflte s0 s1 s2 s3))") == "1:6: unknown function 'iflte' (did you mean 'IFLTE'?)");
  CHECK(ParseError("(m1 (Add s0))\n(m2 s0)") == "1:6: 'Add' takes 2 arguments, found 1");
  CHECK(ParseError("(m1 (IFLTE s0 s1 s2))") == "1:6: 'IFLTE' takes 4 arguments, found 3");
  CHECK(ParseError("(m1 s8)") == "1:5: unknown terminal 's8' (did you mean 's0'?)");
  CHECK(ParseError("(m1 S3)") == "1:5: unknown terminal 'S3' (did you mean 's3'?)");
  CHECK(ParseError("(m1 s01)") == "1:5: unknown terminal 's01' (did you mean 's0'?)");
  CHECK(ParseError("(m1 ARG0)") == "1:5: unknown terminal 'ARG0'");
  CHECK(ParseError("(m1 Add)") == "1:5: 'Add' is a function: write (Add ...)");
  CHECK(ParseError("(m1 8193)") == "1:5: expected a constant in 0..8192, found '8193'");
  CHECK(ParseError("(m1 99999999999999999999)") == "1:5: expected a constant in 0..8192, found '99999999999999999999'");
  CHECK(ParseError("(m1 12ab)") == "1:5: expected a constant in 0..8192, found '12ab'");
  CHECK(ParseError("(m1 (Sub 0 -5))") == "1:12: expected a terminal or '(', found '-'");
  CHECK(ParseError("(m1 (Add s0 s1)") == "1:16: expected ')' after the m1 tree, found the end of the text");
  CHECK(ParseError("(m1 (Add s0 s1") == "1:15: expected ')' to close the '(' at line 1, column 5, found the end of the text");
  CHECK(ParseError("(m1 s0 s1)") == "1:8: expected ')' after the m1 tree, found 's1'");
  CHECK(ParseError("(m3 s0)") == "1:2: expected m1 or m2 after '(', found 'm3'");
  CHECK(ParseError("(defun ADF0 (ARG0) ARG0)") == "1:2: expected m1 or m2 after '(', found 'defun'");
  CHECK(ParseError("m1 s0") == "1:1: expected '(m1 ...)' or '(m2 ...)', found 'm1'");
  CHECK(ParseError("(m1 ())") == "1:6: expected a function name after '(', found ')'");
  CHECK(ParseError("(m1 s0)\n(m2 s0) #") == "2:9: expected '(m1 ...)' or '(m2 ...)', found '#'");
  CHECK(ParseError("(m1 (Add s0 \xc3\xa9))") == "1:13: expected a terminal or '(', found '\xc3'");
}

TEST_CASE("tree text beyond the limits is rejected at its tree", "[gp]") {
  std::string deep = "(m1 s0)\n(m2 (Add (Add (Add s0 s1) s2) s3))\n";
  CHECK(ParseError(deep, {2, 256}) == "2:1: the m2 tree has depth 3; the maximum is 2");
  CHECK(ParseError(deep, {3, 6}) == "2:1: the m2 tree has 7 nodes; the maximum is 6");
  CHECK(ParseError(deep, {3, 7}) == "(parsed)");
  // Nesting is bounded while parsing, before any limit is known.
  std::string nested = "(m1 ";
  for (int i = 0; i < 70; ++i) nested += "(Add 1 ";
  CHECK(ParseError(nested) == "1:" + std::to_string(5 + 7 * 64 + 5) + ": the tree is nested deeper than 64 levels");
  std::string wide = "(m1 (IFLTE";
  for (int i = 0; i < 3000; ++i) wide += " 1";
  CHECK(ParseError(wide) == "1:" + std::to_string(11 + 2 * 2048 + 1) + ": the tree has more than 2048 nodes");
}

TEST_CASE("calls and arguments print and parse by their signatures", "[gp]") {
  TreeSymbols symbols{{{"ADF0", 2}, {"ADF1", 1}}, 2};
  Tree t;
  t.push_back(Terminal(Op::kArg, 1));
  t.push_back(Terminal(Op::kSensor, 2));
  AppendFunction(&t, Op::kCall, 1, 1);
  AppendFunction(&t, Op::kCall, 2, 0);
  REQUIRE(ValidateTree(t, {8, 256}, symbols).empty());
  std::string text = FormatTree(t, symbols);
  CHECK(text == "(ADF0 ARG1 (ADF1 s2))");
  TextScanner scanner(text, false);
  Tree back;
  base::Diagnostics ds;
  REQUIRE(ParseTree(&scanner, symbols, &back, &ds));
  CHECK(back == t);
  TextScanner bad("(ADF1 ARG2)", false);
  CHECK_FALSE(ParseTree(&bad, symbols, &back, &ds));
  CHECK(First(ds) == "1:7: unknown terminal 'ARG2' (did you mean 'ARG0'?)");
}

TEST_CASE("a definition takes at most 255 parameters, so that a call of it fits its node", "[gp]") {
  auto text = [](int parameters) {
    std::string names, arguments;
    for (int a = 0; a < parameters; ++a) {
      names += " ARG" + std::to_string(a);
      arguments += " 1";
    }
    return "(defun F (" + names + ") (Add ARG0 ARG1))\n(m1 (F" + arguments + "))\n(m2 s0)\n";
  };
  const TreeLimits limits{8, 2048};
  DefinedProgram p;
  base::Diagnostics ds;
  REQUIRE(ParseDefinedProgram(text(255), limits, limits, &p, &ds));
  CHECK(p.functions[0].arity == 255);
  CHECK(p.program.results[0].back().arity == 255);
  const std::string wide = text(256);
  const std::size_t column = wide.find("ARG255") + 1;
  CHECK(OnlyError(ParseDefinedProgram(wide, limits, limits, &p, &ds), ds) ==
        "1:" + std::to_string(column) + ": too many parameters: a function takes at most 255");
}

TEST_CASE("mangled tree text is parsed or rejected, never accepted invalid", "[gp]") {
  base::Rng rng(12);
  const char alphabet[] = "()ms0123456789lAdSubMulDivANDORXIFLTEHR ;\n\t-x";
  for (int n = 0; n < 3000; ++n) {
    std::string text = FormatTreeProgram(RandomProgram(rng, TreeInit::kGrow, 4, kLimits));
    int edits = 1 + static_cast<int>(base::UniformInt(rng, 4));
    for (int e = 0; e < edits; ++e) {
      std::size_t at = base::UniformInt(rng, static_cast<std::uint32_t>(text.size()));
      char c = alphabet[base::UniformInt(rng, sizeof alphabet - 1)];
      if (base::UniformInt(rng, 2) == 0) text[at] = c;
      else text.erase(at, 1);
    }
    TreeProgram p;
    base::Diagnostics ds;
    if (ParseTreeProgram(text, kLimits, &p, &ds)) {
      CHECK(ValidateProgram(p, kLimits).empty());
      CHECK(ds.empty());
    } else {
      REQUIRE(ds.size() == 1);
      CHECK(ds[0].line >= 1);
      CHECK(ds[0].column >= 1);
    }
  }
}
