#include <catch2/catch.hpp>

#include <algorithm>
#include <climits>
#include <set>

#include "core/gp/tree.h"
#include "core/gp/tree_ops.h"
#include "core/gp/tree_text.h"
#include "tests/gp/gp_test_util.h"

using namespace kgp;
using namespace kgp::gp;
using namespace kgp::gp::testing;

namespace {

Tree Parse(const std::string& text, const TreeSymbols& symbols = {}) {
  TextScanner scanner(text, false);
  Tree tree;
  base::Diagnostics ds;
  INFO(text << " -> " << First(ds));
  REQUIRE(ParseTree(&scanner, symbols, &tree, &ds));
  REQUIRE(ValidateTree(tree, {kMaxTreeDepth, kMaxTreeNodes}, symbols).empty());
  return tree;
}

std::int32_t Eval(const std::string& text, const ProgramInputs& in) { return EvaluateTree(Parse(text), in); }

const TreeLimits kWide{kMaxTreeDepth, kMaxTreeNodes};

}  // namespace

TEST_CASE("hand-written trees evaluate as expected", "[gp]") {
  ProgramInputs in = CountingInputs(100, 200);  // s_i = 100 + i, l_i = 200 + i
  CHECK(Eval("s3", in) == 103);
  CHECK(Eval("l7", in) == 207);
  CHECK(Eval("8192", in) == 8192);
  CHECK(Eval("(Add s0 (Div l3 120))", in) == 101);
  CHECK(Eval("(Sub s0 s1)", in) == -1);
  CHECK(Eval("(Mul s2 l0)", in) == 102 * 200);
  CHECK(Eval("(Div s0 0)", in) == 1);
  CHECK(Eval("(Div (Sub 0 s0) 7)", in) == -14);
  CHECK(Eval("(AND s7 6)", in) == (107 & 6));
  CHECK(Eval("(OR s7 1024)", in) == (107 | 1024));
  CHECK(Eval("(XOR s7 l7)", in) == (107 ^ 207));
  CHECK(Eval("(SHL 1 31)", in) == INT_MIN);
  CHECK(Eval("(SHL 1 s0)", in) == 16);                  // 100 & 31 = 4
  CHECK(Eval("(SHR (Sub 0 s0) 2)", in) == -25);         // arithmetic
  CHECK(Eval("(IFLTE s0 s1 l0 l1)", in) == 200);
  CHECK(Eval("(IFLTE s1 s0 l0 l1)", in) == 201);
  CHECK(Eval("(IFLTE s0 s0 l0 l1)", in) == 200);
  CHECK(Eval("(Mul (Mul 8192 8192) (Mul 8192 8192))", in) == 0);  // 2^52 wraps to 0
  CHECK(Eval("(Add (SHL 1 30) (SHL 1 30))", in) == INT_MIN);
  CHECK(Eval("(Div (SHL 1 31) (Sub 0 1))", in) == INT_MIN);
}

TEST_CASE("trees built node by node are postfix with subtree lengths", "[gp]") {
  Tree t;
  t.push_back(Terminal(Op::kSensor, 0));
  t.push_back(Terminal(Op::kLight, 3));
  t.push_back(Terminal(Op::kConst, 120));
  AppendFunction(&t, Op::kDiv, 2);
  AppendFunction(&t, Op::kAdd, 2);
  REQUIRE(t.size() == 5);
  CHECK(t[3].length == 2);
  CHECK(t[4].length == 4);
  CHECK(SubtreeStart(t, 3) == 1);
  CHECK(t == Parse("(Add s0 (Div l3 120))"));
  CHECK(TreeDepth(t) == 2);
  CHECK(SubtreeDepth(t, 3) == 1);
  CHECK(NodeLevel(t, 4) == 0);
  CHECK(NodeLevel(t, 0) == 1);
  CHECK(NodeLevel(t, 2) == 2);
  CHECK(ValidateTree(t, {2, 5}).empty());
  CHECK(ValidateTree(t, {1, 5}) == "depth 2; the maximum is 1");
  CHECK(ValidateTree(t, {2, 4}) == "5 nodes; the maximum is 4");
}

TEST_CASE("ReplaceSubtree splices ranges and fixes the ancestors' lengths", "[gp]") {
  Tree host = Parse("(Add s0 (Div l3 120))");
  Tree donor = Parse("(IFLTE s1 s2 (Mul 3 4) l0)");
  Tree out = ReplaceSubtree(host, 2, donor, 4);  // 120 -> (Mul 3 4)
  CHECK(out == Parse("(Add s0 (Div l3 (Mul 3 4)))"));
  out = ReplaceSubtree(host, 3, donor, 0);  // (Div l3 120) -> s1
  CHECK(out == Parse("(Add s0 s1)"));
  out = ReplaceSubtree(host, 4, donor, 6);  // the whole tree
  CHECK(out == donor);
}

TEST_CASE("the validator names each broken invariant", "[gp]") {
  Tree good = Parse("(Add s0 (Div l3 120))");
  CHECK(ValidateTree({}, kWide) == "empty tree");
  Tree t = good;
  t[4].length = 3;
  CHECK(ValidateTree(t, kWide) == "node 4 has length 3 but 4 nodes below it");
  t = good;
  t[3].arity = 4;
  CHECK(ValidateTree(t, kWide) == "node 3: Div with arity 4");
  t = good;
  t[2].value = 8193;
  CHECK(ValidateTree(t, kWide) == "node 2: const with value 8193 (allowed 0..8192)");
  t = good;
  t[2].value = -1;
  CHECK_FALSE(ValidateTree(t, kWide).empty());
  t = good;
  t[0].value = 8;
  CHECK(ValidateTree(t, kWide) == "node 0: s with value 8 (allowed 0..7)");
  t = good;
  t[4].value = 1;
  CHECK_FALSE(ValidateTree(t, kWide).empty());
  t = good;
  t[0].op = Op::kCount;
  CHECK(ValidateTree(t, kWide) == "node 0: invalid opcode 15");
  t = good;
  t.pop_back();
  CHECK(ValidateTree(t, kWide) == "2 roots instead of one");
  t = good;
  t.erase(t.begin());
  CHECK_FALSE(ValidateTree(t, kWide).empty());
  t = Parse("ARG0", TreeSymbols{{}, 1});
  CHECK(ValidateTree(t, kWide) == "node 0: argument ARG0 outside a function body");
  CHECK(ValidateTree(t, kWide, TreeSymbols{{}, 1}).empty());
  Tree call;
  call.push_back(Terminal(Op::kSensor, 1));
  AppendFunction(&call, Op::kCall, 1, 0);
  CHECK(ValidateTree(call, kWide) == "node 1: call of function 0, which does not exist");
  TreeSymbols one{{{"F", 2}}, 0};
  CHECK(ValidateTree(call, kWide, one) == "node 1: call of F with 1 arguments; it takes 2");
  TreeProgram p{{good, t}};
  CHECK(ValidateProgram(p, kWide).rfind("m2: ", 0) == 0);
}

TEST_CASE("calls evaluate function bodies with their arguments", "[gp]") {
  TreeSymbols symbols{{{"F0", 2}, {"F1", 1}, {"K", 0}}, 2};
  FunctionTable functions = {
      Parse("(Sub ARG0 ARG1)", symbols),  // F0(x, y) = x − y
      Parse("(Mul ARG0 (F0 ARG0 1))", TreeSymbols{{{"F0", 2}}, 1}),  // F1(x) = x·(x − 1)
      Parse("42"),                        // K() = 42
  };
  ProgramInputs in = CountingInputs(10, 50);
  Tree t = Parse("(Add (F0 s5 s0) (F1 (K)))", symbols);
  CHECK(t.size() == 6);
  CHECK(EvaluateTree(t, in, &functions) == 5 + 42 * 41);
  // Inside a body, ARGn reads the caller's argument values.
  std::int32_t args[2] = {7, 3};
  CHECK(EvaluateTree(functions[0], in, &functions, args) == 4);
}

TEST_CASE("full trees have every leaf at the initial depth", "[gp]") {
  base::Rng rng(1);
  TreeLimits limits{8, kMaxTreeNodes};
  for (int depth = 0; depth <= 5; ++depth) {
    for (int n = 0; n < 50; ++n) {
      Tree t = RandomTree(rng, TreeInit::kFull, depth, limits);
      REQUIRE(ValidateTree(t, limits).empty());
      CHECK(TreeDepth(t) == depth);
      for (int i = 0; i < static_cast<int>(t.size()); ++i)
        if (t[static_cast<std::size_t>(i)].arity == 0) CHECK(NodeLevel(t, i) == depth);
    }
  }
}

TEST_CASE("grow and ramped trees stay within their depths", "[gp]") {
  base::Rng rng(2);
  TreeLimits limits{8, 256};
  int ramped[7] = {};
  for (int n = 0; n < 600; ++n) {
    Tree g = RandomTree(rng, TreeInit::kGrow, 5, limits);
    REQUIRE(ValidateTree(g, limits).empty());
    CHECK(TreeDepth(g) <= 5);
    CHECK(g.back().arity > 0);  // Koza: the root is a function
    Tree r = RandomTree(rng, TreeInit::kRamped, 6, limits);
    REQUIRE(ValidateTree(r, limits).empty());
    CHECK(TreeDepth(r) <= 6);
    ++ramped[TreeDepth(r)];
  }
  CHECK(ramped[0] == 0);
  CHECK(ramped[6] > 0);  // full trees of the deepest ramp step
}

TEST_CASE("random trees respect a small size limit", "[gp]") {
  base::Rng rng(3);
  for (int maxSize : {1, 2, 3, 7, 20, 60}) {
    TreeLimits limits{10, maxSize};
    for (int n = 0; n < 100; ++n) {
      Tree t = RandomTree(rng, TreeInit::kFull, 10, limits);
      INFO("max size " << maxSize);
      REQUIRE(ValidateTree(t, limits).empty());
    }
  }
}

TEST_CASE("random trees draw every primitive with its odds", "[gp]") {
  base::Rng rng(7);
  TreeLimits limits{8, kMaxTreeNodes};
  int functions[kOpCount] = {}, sensors[2 * kInputsPerKind] = {};
  int constants = 0, terminals = 0, functionNodes = 0;
  std::int32_t lowest = kMaxTreeConstant, highest = 0;
  for (int n = 0; n < 2000; ++n) {
    for (const Node& node : RandomTree(rng, TreeInit::kFull, 3, limits)) {
      if (node.arity > 0) {
        ++functions[static_cast<int>(node.op)];
        ++functionNodes;
        continue;
      }
      ++terminals;
      if (node.op == Op::kConst) {
        ++constants;
        lowest = std::min(lowest, node.value);
        highest = std::max(highest, node.value);
      } else {
        ++sensors[(node.op == Op::kLight ? kInputsPerKind : 0) + node.value];
      }
    }
  }
  // Functions uniformly from the ten of the function set; terminals one in 17 each (s0..s7,
  // l0..l7, the random constant), constants uniformly over 0..8192.
  for (int op = static_cast<int>(kFirstFunction); op <= static_cast<int>(kLastFunction); ++op) {
    INFO(OpName(static_cast<Op>(op)));
    CHECK(functions[op] / static_cast<double>(functionNodes) == Approx(0.1).margin(0.015));
  }
  for (int input = 0; input < 2 * kInputsPerKind; ++input) {
    INFO("input " << input);
    CHECK(sensors[input] / static_cast<double>(terminals) == Approx(1.0 / 17).margin(0.01));
  }
  CHECK(constants / static_cast<double>(terminals) == Approx(1.0 / 17).margin(0.01));
  CHECK(lowest < 200);
  CHECK(highest > kMaxTreeConstant - 200);
}

TEST_CASE("size-limited and grown random trees stay varied and use the room they have", "[gp]") {
  base::Rng rng(8);
  for (int maxSize : {7, 20, 60}) {
    TreeLimits limits{10, maxSize};
    double total = 0;
    int largest = 0;
    for (int n = 0; n < 200; ++n) {
      int size = static_cast<int>(RandomTree(rng, TreeInit::kFull, 10, limits).size());
      total += size;
      largest = std::max(largest, size);
    }
    INFO("max size " << maxSize);
    CHECK(total / 200 > maxSize / 4.0);  // not a single terminal: the depth is lowered step by step
    CHECK(largest > maxSize / 2);
  }
  std::set<std::size_t> sizes;
  for (int n = 0; n < 300; ++n) sizes.insert(RandomTree(rng, TreeInit::kGrow, 6, {8, 256}).size());
  CHECK(sizes.size() > 20);  // grow: trees of many shapes
}

TEST_CASE("Koza point selection picks functions nine times in ten", "[gp]") {
  base::Rng rng(4);
  Tree t = Parse("(Add (Mul s0 s1) (Sub (Div l0 3) (SHL 5 s7)))");
  int functions = 0, total = 20000;
  for (int n = 0; n < total; ++n) functions += t[static_cast<std::size_t>(SelectPoint(rng, t, PointSelection::kKoza))].arity > 0;
  CHECK(functions / static_cast<double>(total) == Approx(0.9).margin(0.01));
  Tree leaf = Parse("s3");
  CHECK(SelectPoint(rng, leaf, PointSelection::kKoza) == 0);
  int uniformFunctions = 0;
  for (int n = 0; n < total; ++n) uniformFunctions += t[static_cast<std::size_t>(SelectPoint(rng, t, PointSelection::kUniform))].arity > 0;
  CHECK(uniformFunctions / static_cast<double>(total) == Approx(5.0 / 11).margin(0.015));
}

TEST_CASE("thousands of crossovers and mutations keep trees valid and within limits", "[gp]") {
  base::Rng rng(5);
  TreeLimits limits{7, 120};
  std::vector<TreeProgram> pop;
  for (int i = 0; i < 30; ++i) pop.push_back(RandomProgram(rng, TreeInit::kRamped, 5, limits));
  int crossed = 0;
  for (int n = 0; n < 4000; ++n) {
    std::size_t i = base::UniformInt(rng, 30), j = base::UniformInt(rng, 30);
    if (i == j) continue;
    PointSelection sel = n % 2 ? PointSelection::kKoza : PointSelection::kUniform;
    int before = ProgramSize(pop[i]) + ProgramSize(pop[j]);
    crossed += CrossoverPrograms(rng, &pop[i], &pop[j], limits, sel);
    CHECK(ProgramSize(pop[i]) + ProgramSize(pop[j]) == before);  // a swap conserves nodes
    if (n % 5 == 0) MutateProgram(rng, &pop[i], 4, limits, sel);
    REQUIRE(ValidateProgram(pop[i], limits).empty());
    REQUIRE(ValidateProgram(pop[j], limits).empty());
  }
  CHECK(crossed > 2000);
}

TEST_CASE("crossover gives up and keeps the parents when no attempt fits", "[gp]") {
  base::Rng rng(6);
  // Two full binary trees that fill the limits: only swaps of equal-sized subtrees fit, so a
  // fair share of crossovers runs out of attempts.
  const Tree a0 = Parse("(Add (Add (Add s0 s1) (Add s2 s3)) (Add (Add s4 s5) (Add s6 s7)))");
  const Tree b0 = Parse("(Mul (Mul (Mul l0 l1) (Mul l2 l3)) (Mul (Mul l4 l5) (Mul l6 l7)))");
  TreeLimits full{3, 15};
  int failures = 0;
  for (int n = 0; n < 1000; ++n) {
    Tree a = a0, b = b0;
    if (CrossoverTrees(rng, &a, &b, full, PointSelection::kKoza)) {
      REQUIRE(ValidateTree(a, full).empty());
      REQUIRE(ValidateTree(b, full).empty());
    } else {
      ++failures;
      CHECK(a == a0);
      CHECK(b == b0);
    }
  }
  CHECK(failures > 5);
  CHECK(failures < 100);
}

TEST_CASE("subtree mutation respects the limits near them", "[gp]") {
  base::Rng rng(7);
  TreeLimits limits{4, 15};
  for (int n = 0; n < 2000; ++n) {
    Tree t = RandomTree(rng, TreeInit::kFull, 3, limits);
    MutateSubtree(rng, &t, 4, limits, PointSelection::kUniform);
    REQUIRE(ValidateTree(t, limits).empty());
  }
}

TEST_CASE("initial trees far deeper than the size limit allows come back quickly", "[gp]") {
  base::Rng rng(8);
  TreeLimits limits{kMaxTreeDepth, 100};
  for (TreeInit init : {TreeInit::kFull, TreeInit::kGrow, TreeInit::kRamped}) {
    for (int n = 0; n < 20; ++n) {
      Tree t = RandomTree(rng, init, kMaxTreeDepth, limits);
      REQUIRE(ValidateTree(t, limits).empty());
    }
  }
}
