// Calls between trees: expansion, inlining, measures, random trees with calls, and the text of
// programs with function definitions.
#include <catch2/catch.hpp>

#include "core/gp/tree_calls.h"
#include "core/gp/tree_ops.h"
#include "core/gp/tree_text.h"
#include "tests/gp/gp_test_util.h"

namespace kgp::gp {
namespace {

DefinedProgram Parse(const std::string& text) {
  DefinedProgram p;
  base::Diagnostics errors;
  INFO(text);
  REQUIRE(ParseDefinedProgram(text, TreeLimits{}, TreeLimits{}, &p, &errors));
  return p;
}

FunctionTable BodiesOf(const DefinedProgram& p) {
  FunctionTable table;
  for (const FunctionDefinition& f : p.functions) table.push_back(f.body);
  return table;
}

std::string ParseError(const std::string& text) {
  DefinedProgram p;
  base::Diagnostics errors;
  CHECK_FALSE(ParseDefinedProgram(text, TreeLimits{}, TreeLimits{}, &p, &errors));
  return testing::First(errors);
}

const char* const kNested =
    "(defun F0 (ARG0 ARG1) (Add ARG0 (Mul ARG1 ARG1)))\n"
    "(defun F1 (ARG0) (F0 ARG0 7))\n"
    "(defun F2 () (Sub s3 l2))\n"
    "(m1 (F1 (F0 s0 s1)))\n"
    "(m2 (IFLTE (F2) s2 (F0 (F1 l0) 3) 100))\n";

}  // namespace

TEST_CASE("programs with definitions round-trip through their text", "[gp]") {
  DefinedProgram p = Parse(kNested);
  CHECK(FormatDefinedProgram(p) == kNested);
  REQUIRE(p.functions.size() == 3);
  CHECK(p.functions[1].arity == 1);
  CHECK(p.functions[2].arity == 0);
}

TEST_CASE("definitions are checked: names, parameters, order", "[gp]") {
  CHECK(ParseError("(defun Add (ARG0) ARG0)\n(m1 1)(m2 2)") == "1:8: 'Add' is a primitive function and cannot name a function");
  CHECK(ParseError("(defun s3 () 1)\n(m1 1)(m2 2)") == "1:8: 's3' is a terminal and cannot name a function");
  CHECK(ParseError("(defun F (ARG1) ARG1)\n(m1 1)(m2 2)") == "1:11: expected parameter ARG0 or ')', found 'ARG1'");
  CHECK(ParseError("(defun F (ARG0) (G ARG0))\n(defun G (ARG0) ARG0)\n(m1 1)(m2 2)") ==
        "1:18: unknown function 'G'");
  CHECK(ParseError("(defun F (ARG0) ARG1)\n(m1 1)(m2 2)") == "1:17: unknown terminal 'ARG1' (did you mean 'ARG0'?)");
  CHECK(ParseError("(defun F () 1)\n(defun F () 2)\n(m1 1)(m2 2)") == "2:8: 'F' is already defined and cannot name a function");
  CHECK(ParseError("(defun F () 1)\n(m1 (F 3))(m2 2)") == "2:6: 'F' takes 0 arguments, found 1");
}

TEST_CASE("expanding a call gives the same values, and inlining every call too", "[gp]") {
  DefinedProgram p = Parse(kNested);
  FunctionTable table = BodiesOf(p);
  base::Rng rng = base::MakeRng(5, "calls");
  for (int k = 0; k < 2; ++k) {
    Tree expanded = p.program.results[static_cast<std::size_t>(k)];
    // Inline the outermost functions first: F1's body calls F0, so F0 goes last.
    for (int f : {2, 1, 0}) REQUIRE(InlineFunction(&expanded, f, table[static_cast<std::size_t>(f)], TreeLimits{}));
    for (const Node& n : expanded) CHECK(n.op != Op::kCall);
    CHECK(ValidateTree(expanded, TreeLimits{}) == "");
    for (int trial = 0; trial < 200; ++trial) {
      ProgramInputs in = testing::RandomInputs(rng);
      CHECK(EvaluateTree(expanded, in) == EvaluateTree(p.program.results[static_cast<std::size_t>(k)], in, &table));
    }
  }
}

TEST_CASE("expansion respects the limits and leaves the tree alone when it cannot", "[gp]") {
  DefinedProgram p = Parse("(defun F (ARG0) (Add ARG0 ARG0))\n(m1 (F (F (F s0))))\n(m2 1)\n");
  Tree tree = p.program.results[0];
  Tree before = tree;
  TreeLimits tight{8, 6};
  CHECK_FALSE(InlineFunction(&tree, 0, p.functions[0].body, tight));
  CHECK(tree == before);
  REQUIRE(InlineFunction(&tree, 0, p.functions[0].body, TreeLimits{}));
  CHECK(FormatTree(tree) == "(Add (Add (Add s0 s0) (Add s0 s0)) (Add (Add s0 s0) (Add s0 s0)))");
}

TEST_CASE("size, SC and EC of programs with calls, checked by hand", "[gp]") {
  DefinedProgram p = Parse(kNested);
  FunctionTable table = BodiesOf(p);
  // Bodies: F0 5 nodes (work 5), F1 3 nodes (work 2 + F0 = 7), F2 3 nodes (work 3).
  // m1 (F1 (F0 s0 s1)): 4 nodes, work s0 s1 + F0 + F1 = 2 + 5 + 7 = 14.
  // m2 (IFLTE (F2) s2 (F0 (F1 l0) 3) 100): 8 nodes; work IFLTE s2 l0 3 100 = 5, F2 3, F0 5, F1 7.
  Complexity c = MeasureWithCalls({&p.program.results[0], &p.program.results[1]}, table);
  CHECK(c.size == 12);
  CHECK(c.structural == 12 + 5 + 3 + 3);
  CHECK(c.evaluational == 14 + 20);
  DefinedProgram q = Parse("(m1 (Add s0 1))\n(m2 s1)\n");
  Complexity none = MeasureWithCalls({&q.program.results[0], &q.program.results[1]}, {});
  CHECK(none.size == 4);
  CHECK(none.structural == 4);
  CHECK(none.evaluational == 4);
}

TEST_CASE("renumbering calls and finding reachable functions", "[gp]") {
  DefinedProgram p = Parse(kNested);
  FunctionTable table = BodiesOf(p);
  std::vector<bool> reached(3, false);
  MarkReachable(p.program.results[0], table, &reached);
  CHECK(reached == std::vector<bool>{true, true, false});
  CHECK(Calls(p.program.results[1], 2));
  CHECK_FALSE(Calls(p.program.results[0], 2));
  Tree t = p.program.results[0];
  RenumberCalls(&t, {2, 0, 1});
  // m1 called F1 and F0; now they are F0 and F2.
  CHECK(Calls(t, 0));
  CHECK(Calls(t, 2));
  CHECK_FALSE(Calls(t, 1));
}

TEST_CASE("random trees over an alphabet use exactly its symbols", "[gp]") {
  TreeAlphabet bodies;  // an ADF body: functions, ARG0, ARG1 and constants, no inputs
  bodies.inputs = false;
  bodies.args = 2;
  TreeAlphabet results;  // a result branch calling two functions
  results.calls = {{0, 2}, {1, 3}};
  TreeSymbols symbols;
  symbols.functions = {{"F0", 2}, {"F1", 3}};
  symbols.argCount = 2;
  base::Rng rng = base::MakeRng(11, "alphabet");
  bool sawCall = false, sawArg = false;
  for (int i = 0; i < 300; ++i) {
    TreeInit init = i % 3 == 0 ? TreeInit::kFull : (i % 3 == 1 ? TreeInit::kGrow : TreeInit::kRamped);
    Tree body = RandomTree(rng, init, 4, TreeLimits{}, bodies);
    REQUIRE(ValidateTree(body, TreeLimits{}, symbols) == "");
    for (const Node& n : body) {
      CHECK(n.op != Op::kSensor);
      CHECK(n.op != Op::kLight);
      CHECK(n.op != Op::kCall);
      sawArg = sawArg || n.op == Op::kArg;
    }
    Tree result = RandomTree(rng, init, 4, TreeLimits{}, results);
    REQUIRE(ValidateTree(result, TreeLimits{}, symbols) == "");
    for (const Node& n : result) {
      CHECK(n.op != Op::kArg);
      sawCall = sawCall || n.op == Op::kCall;
    }
    MutateSubtree(rng, &result, 3, TreeLimits{}, PointSelection::kKoza, results);
    REQUIRE(ValidateTree(result, TreeLimits{}, symbols) == "");
  }
  CHECK(sawCall);
  CHECK(sawArg);
}

}  // namespace kgp::gp
