#include "core/gp/nn_network.h"

#include <Eigen/Core>
#include <algorithm>
#include <utility>

#include "core/base/assert.h"
#include "core/base/det_math.h"

#ifndef EIGEN_DONT_VECTORIZE
#error "nn_network.cpp must be built with EIGEN_DONT_VECTORIZE (see core/CMakeLists.txt)"
#endif

namespace kgp::gp {
namespace {

// Every matrix has the largest shape; the parts a smaller network does not use stay 0, so a
// product adds the same terms in the same order whatever the shape.
using InputVector = Eigen::Matrix<double, kNnMaxInputs, 1>;
using HiddenVector = Eigen::Matrix<double, kNnMaxHidden, 1>;
using MotorVector = Eigen::Matrix<double, kNnOutputs, 1>;
using HiddenWeights = Eigen::Matrix<double, kNnMaxHidden, kNnMaxInputs>;
constexpr int kNnMaxSources = kNnMaxHidden > kNnMaxInputs ? kNnMaxHidden : kNnMaxInputs;
using SourceVector = Eigen::Matrix<double, kNnMaxSources, 1>;
using MotorWeights = Eigen::Matrix<double, kNnOutputs, kNnMaxSources>;
using RecurrentWeights = Eigen::Matrix<double, kNnOutputs, kNnOutputs>;

// The units feeding the motors: the hidden layer, or the inputs when there is none.
int MotorSources(const NnTopology& t) { return t.hidden > 0 ? t.hidden : t.inputs; }

}  // namespace

// The weight vector unpacked in NnWeightLayout's order.
struct NnNetwork::Weights {
  HiddenWeights hidden = HiddenWeights::Zero();
  HiddenVector hiddenBias = HiddenVector::Zero();
  MotorWeights motor = MotorWeights::Zero();
  RecurrentWeights recurrent = RecurrentWeights::Zero();
  MotorVector motorBias = MotorVector::Zero();

  Weights(const NnTopology& t, const std::vector<double>& w) {
    std::size_t k = 0;
    for (int h = 0; h < t.hidden; ++h) {
      for (int i = 0; i < t.inputs; ++i) hidden(h, i) = w[k++];
      if (t.biases) hiddenBias(h) = w[k++];
    }
    for (int m = 0; m < kNnOutputs; ++m) {
      for (int s = 0; s < MotorSources(t); ++s) motor(m, s) = w[k++];
      if (t.recurrent)
        for (int r = 0; r < kNnOutputs; ++r) recurrent(m, r) = w[k++];
      if (t.biases) motorBias(m) = w[k++];
    }
    KGP_ASSERT(k == w.size());
  }
};

namespace {

template <typename Vector>
Vector Squash(const Vector& v) {
  return v.unaryExpr([](double x) { return DeterministicTanh(x); });
}

}  // namespace

bool ValidTopology(const NnTopology& t) {
  return (t.inputs == 8 || t.inputs == 16) && t.hidden >= 0 && t.hidden <= kNnMaxHidden && t.weightBound > 0 &&
         t.weightBound <= 1e6;
}

int NnWeightCount(const NnTopology& t) {
  const int bias = t.biases ? 1 : 0;
  return t.hidden * (t.inputs + bias) + kNnOutputs * (MotorSources(t) + (t.recurrent ? kNnOutputs : 0) + bias);
}

std::vector<std::string> NnWeightLayout(const NnTopology& t) {
  std::vector<std::string> names;
  for (int h = 0; h < t.hidden; ++h) {
    for (int i = 0; i < t.inputs; ++i) names.push_back("in" + std::to_string(i) + ">h" + std::to_string(h));
    if (t.biases) names.push_back("b>h" + std::to_string(h));
  }
  const char* source = t.hidden > 0 ? "h" : "in";
  for (int m = 0; m < kNnOutputs; ++m) {
    const std::string motor = ">m" + std::to_string(m);
    for (int s = 0; s < MotorSources(t); ++s) names.push_back(source + std::to_string(s) + motor);
    if (t.recurrent)
      for (int r = 0; r < kNnOutputs; ++r) names.push_back("m" + std::to_string(r) + motor);
    if (t.biases) names.push_back("b" + motor);
  }
  return names;
}

double DeterministicTanh(double x) {
  if (!(x == x)) return x;  // NaN
  if (x > 20) return 1;     // tanh(20) is 1 to double precision
  if (x < -20) return -1;
  return 1 - 2 / (base::Exp(2 * x) + 1);
}

NnNetwork::NnNetwork(const NnTopology& t, const std::vector<double>& weights) : topology_(t) {
  KGP_ASSERT(ValidTopology(t));
  KGP_ASSERT(static_cast<int>(weights.size()) == NnWeightCount(t));
  weights_ = std::make_unique<const Weights>(t, weights);
}

NnNetwork::~NnNetwork() = default;
NnNetwork::NnNetwork(NnNetwork&&) noexcept = default;
NnNetwork& NnNetwork::operator=(NnNetwork&&) noexcept = default;

std::array<double, kNnOutputs> NnNetwork::Step(const double* inputs) {
  const Weights& u = *weights_;
  InputVector x = InputVector::Zero();
  for (int i = 0; i < topology_.inputs; ++i) x(i) = inputs[i];
  SourceVector sources = SourceVector::Zero();
  if (topology_.hidden > 0) sources.head<kNnMaxHidden>() = Squash(HiddenVector(u.hidden * x + u.hiddenBias));
  else sources.head<kNnMaxInputs>() = x;
  const MotorVector previous(previous_[0], previous_[1]);
  const MotorVector out = Squash(MotorVector(u.motor * sources + u.recurrent * previous + u.motorBias));
  previous_ = {out(0), out(1)};
  return previous_;
}

std::vector<double> RandomWeights(base::Rng& rng, const NnTopology& t) {
  std::vector<double> w(static_cast<std::size_t>(NnWeightCount(t)));
  for (double& v : w) v = base::UniformReal(rng, -t.weightBound, t.weightBound);
  return w;
}

void OnePointCrossover(base::Rng& rng, std::vector<double>* a, std::vector<double>* b) {
  KGP_ASSERT(a->size() == b->size());
  if (a->size() < 2) return;
  const std::size_t cut = 1 + base::UniformInt(rng, static_cast<std::uint32_t>(a->size() - 1));
  std::swap_ranges(a->begin() + static_cast<std::ptrdiff_t>(cut), a->end(), b->begin() + static_cast<std::ptrdiff_t>(cut));
}

void UniformCrossover(base::Rng& rng, std::vector<double>* a, std::vector<double>* b) {
  KGP_ASSERT(a->size() == b->size());
  for (std::size_t i = 0; i < a->size(); ++i)
    if (base::Bernoulli(rng, 0.5)) std::swap((*a)[i], (*b)[i]);
}

void GaussianMutation(base::Rng& rng, double rate, double sigma, double bound, std::vector<double>* weights) {
  for (double& w : *weights)
    if (base::Bernoulli(rng, rate)) w = std::clamp(w + sigma * base::Normal(rng), -bound, bound);
}

}  // namespace kgp::gp
