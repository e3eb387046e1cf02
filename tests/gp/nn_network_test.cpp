// The nn method's network (core/gp/nn_network.h): shapes and weight layout, the forward pass
// against hand-computed values, recurrent state carried across steps and reset, operators
// that keep weights within their bounds, and a golden hash of a long random run (the same in
// the native and the WebAssembly test binaries).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "core/base/hash.h"
#include "core/base/rng.h"
#include "core/gp/nn_network.h"

namespace kgp {
namespace {

using gp::NnNetwork;
using gp::NnTopology;

// 8 inputs, no hidden layer, `recurrent`, biases.
NnTopology Direct(bool recurrent) {
  NnTopology t;
  t.inputs = 8;
  t.recurrent = recurrent;
  return t;
}

}  // namespace

TEST_CASE("network shapes count their weights in the layout's order", "[gp][nn]") {
  NnTopology t = Direct(true);
  CHECK(gp::NnWeightCount(t) == 2 * (8 + 2 + 1));
  const std::vector<std::string> names = gp::NnWeightLayout(t);
  REQUIRE(names.size() == 22);
  CHECK(names[0] == "in0>m0");
  CHECK(names[8] == "m0>m0");
  CHECK(names[9] == "m1>m0");
  CHECK(names[10] == "b>m0");
  CHECK(names[21] == "b>m1");
  t.hidden = 3;
  t.inputs = 16;
  CHECK(gp::NnWeightCount(t) == 3 * 17 + 2 * (3 + 2 + 1));
  CHECK(gp::NnWeightLayout(t)[17] == "in0>h1");
  CHECK(gp::NnWeightLayout(t)[51] == "h0>m0");
  t.biases = t.recurrent = false;
  CHECK(gp::NnWeightCount(t) == 3 * 16 + 2 * 3);
  CHECK(gp::ValidTopology(t));
  t.inputs = 12;
  CHECK_FALSE(gp::ValidTopology(t));
}

TEST_CASE("tanh from the deterministic maths agrees with the library's", "[gp][nn]") {
  for (double x : {-30.0, -3.0, -0.5, -1e-9, 0.0, 1e-9, 0.25, 1.0, 2.5, 19.0, 40.0})
    CHECK(gp::DeterministicTanh(x) == Approx(std::tanh(x)).margin(1e-15));
  CHECK(std::isnan(gp::DeterministicTanh(std::nan(""))));
}

TEST_CASE("the forward pass matches hand-computed values", "[gp][nn]") {
  // No recurrence: m0 = tanh(0.5 x0 - 1 x1 + 0.1), m1 = tanh(2 x7 - 0.3).
  std::vector<double> w(18, 0.0);
  w[0] = 0.5, w[1] = -1, w[8] = 0.1;    // m0: in0, in1, bias
  w[9 + 7] = 2, w[17] = -0.3;           // m1: in7, bias
  NnNetwork net(Direct(false), w);
  const double x[8] = {1, 0.25, 0, 0, 0, 0, 0, 0.5};
  const std::array<double, 2> m = net.Step(x);
  CHECK(m[0] == Approx(std::tanh(0.5 - 0.25 + 0.1)).margin(1e-15));
  CHECK(m[1] == Approx(std::tanh(1 - 0.3)).margin(1e-15));
  // A hidden layer: h0 = tanh(x0), m0 = tanh(2 h0), m1 = tanh(-h0 + 0.5).
  NnTopology t;
  t.inputs = 8, t.hidden = 1, t.recurrent = false;
  std::vector<double> v(static_cast<std::size_t>(gp::NnWeightCount(t)), 0.0);
  REQUIRE(v.size() == 9 + 2 * 2);
  v[0] = 1;                // in0>h0
  v[9] = 2;                // h0>m0
  v[11] = -1, v[12] = 0.5;  // h0>m1, b>m1
  NnNetwork deep(t, v);
  const std::array<double, 2> d = deep.Step(x);
  const double h0 = std::tanh(1.0);
  CHECK(d[0] == Approx(std::tanh(2 * h0)).margin(1e-15));
  CHECK(d[1] == Approx(std::tanh(-h0 + 0.5)).margin(1e-15));
}

TEST_CASE("recurrent state carries across steps and resets", "[gp][nn]") {
  // m0 = tanh(1 + 0.5 m0' - m1'), m1 = tanh(m0'): inputs play no part.
  std::vector<double> w(22, 0.0);
  w[8] = 0.5, w[9] = -1, w[10] = 1;  // m0: m0>m0, m1>m0, bias
  w[11 + 8] = 1;                     // m1: m0>m1
  NnNetwork net(Direct(true), w);
  const double x[8] = {};
  const std::array<double, 2> first = net.Step(x);
  CHECK(first[0] == Approx(std::tanh(1.0)).margin(1e-15));
  CHECK(first[1] == 0);
  const std::array<double, 2> second = net.Step(x);
  CHECK(second[0] == Approx(std::tanh(1 + 0.5 * first[0])).margin(1e-15));
  CHECK(second[1] == Approx(std::tanh(first[0])).margin(1e-15));
  CHECK(net.RecurrentState() == second);
  net.Reset();
  CHECK(net.Step(x) == first);  // as from the start
  net.SetRecurrentState(second);
  NnNetwork again(Direct(true), w);
  again.SetRecurrentState(second);
  CHECK(net.Step(x) == again.Step(x));
}

TEST_CASE("the operators keep weights within the bound", "[gp][nn]") {
  base::Rng rng(7);
  NnTopology t;
  t.hidden = 4;
  std::vector<double> a = gp::RandomWeights(rng, t), b = gp::RandomWeights(rng, t);
  REQUIRE(static_cast<int>(a.size()) == gp::NnWeightCount(t));
  auto within = [&](const std::vector<double>& w) {
    for (double v : w)
      if (!(v >= -t.weightBound && v <= t.weightBound)) return false;
    return true;
  };
  CHECK(within(a));
  CHECK(a != b);
  const std::vector<double> a0 = a, b0 = b;
  gp::OnePointCrossover(rng, &a, &b);
  std::size_t cut = 0;
  while (cut < a.size() && a[cut] == a0[cut]) ++cut;
  CHECK(cut >= 1);
  CHECK(cut < a.size());
  for (std::size_t i = cut; i < a.size(); ++i) CHECK((a[i] == b0[i] && b[i] == a0[i]));
  gp::UniformCrossover(rng, &a, &b);
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(((a[i] == a0[i] && b[i] == b0[i]) || (a[i] == b0[i] && b[i] == a0[i])));
  for (int round = 0; round < 200; ++round) gp::GaussianMutation(rng, 0.5, 1.5, t.weightBound, &a);
  CHECK(within(a));
  CHECK(a != a0);
}

TEST_CASE("network golden hash", "[gp][nn][golden]") {
  // Random shapes, weights and inputs, a thousand recurrent steps each: every output bit.
  base::Rng rng(2026);
  base::Hasher hash;
  for (int shape = 0; shape < 8; ++shape) {
    NnTopology t;
    t.inputs = shape % 2 == 0 ? 8 : 16;
    t.hidden = (shape / 2) * 3;
    t.recurrent = shape % 3 != 2;
    NnNetwork net(t, gp::RandomWeights(rng, t));
    double x[gp::kNnMaxInputs];
    for (int step = 0; step < 1000; ++step) {
      for (double& v : x) v = base::Uniform01(rng);
      for (double out : net.Step(x)) hash.Add(out);
    }
  }
  CHECK(hash.HexDigest() == "696a5e0f21935b35");
}

}  // namespace kgp
