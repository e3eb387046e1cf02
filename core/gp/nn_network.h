// gp::NnNetwork: the evolved neural controller of the `nn` method, the baseline evolutionary
// robotics compares genetic programming against (Floreano and Mondada's Khepera networks):
// the proximity (and optionally the light) readings scaled to [0, 1] feed an optional hidden
// layer and two motor units; the motor units feed each other's and their own next step
// (recurrent connections, on by default); each unit has a bias; every unit squashes its sum
// with tanh, so a motor output is in (-1, 1) (the controller scales it to the command range).
//
// The genome is the weight vector, in the order NnWeightLayout() names. Computation uses
// Eigen's fixed-size matrices with vectorisation off (CMake: EIGEN_DONT_VECTORIZE), so that
// native and WebAssembly builds add the same products in the same order; tanh comes from the
// project's deterministic maths.
//
//   gp::NnTopology t;                        // 16 inputs, no hidden layer, recurrent, biases
//   gp::NnNetwork net(t, weights);           // weights.size() == gp::NnWeightCount(t)
//   std::array<double, 2> m = net.Step(x);   // x: NnTopology::inputs values in [0, 1]
#ifndef KGP_GP_NN_NETWORK_H
#define KGP_GP_NN_NETWORK_H

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/base/rng.h"

namespace kgp::gp {

inline constexpr int kNnMaxInputs = 16;  ///< 8 IR + 8 light
inline constexpr int kNnMaxHidden = 16;
inline constexpr int kNnOutputs = 2;     ///< left and right motor

/// The network's shape (the method's parameters).
struct NnTopology {
  int inputs = 16;         ///< 8 (IR only, as Floreano and Mondada) or 16 (IR and light)
  int hidden = 0;          ///< hidden units, 0..kNnMaxHidden (0: inputs straight to the motors)
  bool recurrent = true;   ///< each motor unit sees both motor units' previous outputs
  bool biases = true;      ///< every unit has a bias weight
  double weightBound = 4;  ///< weights stay in [-weightBound, weightBound]
};

/// True if `t` is a shape NnNetwork accepts (inputs 8 or 16, hidden in range, bound > 0).
bool ValidTopology(const NnTopology& t);
/// The number of weights (the genome's length) of a network of shape `t`.
int NnWeightCount(const NnTopology& t);
/// What each weight connects, in genome order: "in3>h0", "h0>m1", "m0>m1" (recurrent),
/// "b>m0" (bias). Hidden units first (inputs, then bias), then the motors (hidden or inputs,
/// recurrent, bias).
std::vector<std::string> NnWeightLayout(const NnTopology& t);

/// tanh(x) from base::Exp: the same bits in every build.
double DeterministicTanh(double x);

class NnNetwork {
 public:
  /// `weights` has NnWeightCount(t) entries (programmer error otherwise); `t` is valid.
  NnNetwork(const NnTopology& t, const std::vector<double>& weights);
  ~NnNetwork();
  NnNetwork(NnNetwork&&) noexcept;
  NnNetwork& operator=(NnNetwork&&) noexcept;
  /// One control step: `inputs` holds topology().inputs values; returns the motor units'
  /// outputs in (-1, 1) and keeps them as the recurrent state of the next step.
  std::array<double, kNnOutputs> Step(const double* inputs);
  /// Forgets the recurrent state (both motor units' previous outputs become 0).
  void Reset() { previous_ = {0, 0}; }
  const std::array<double, kNnOutputs>& RecurrentState() const { return previous_; }
  void SetRecurrentState(const std::array<double, kNnOutputs>& state) { previous_ = state; }
  const NnTopology& Topology() const { return topology_; }

 private:
  struct Weights;  // nn_network.cpp: the weights as Eigen matrices, unpacked once
  NnTopology topology_;
  std::unique_ptr<const Weights> weights_;
  std::array<double, kNnOutputs> previous_ = {0, 0};
};

// --- Genetic operators over weight vectors (all randomness from `rng`) ---------------------

/// A random genome: every weight uniform in [-bound, bound).
std::vector<double> RandomWeights(base::Rng& rng, const NnTopology& t);
/// One-point crossover: the children swap the tails after a random cut in [1, n - 1].
void OnePointCrossover(base::Rng& rng, std::vector<double>* a, std::vector<double>* b);
/// Uniform crossover: each position is swapped with probability 1/2.
void UniformCrossover(base::Rng& rng, std::vector<double>* a, std::vector<double>* b);
/// Gaussian mutation: each weight, with probability `rate`, gains N(0, sigma²) and is
/// clamped to [-bound, bound].
void GaussianMutation(base::Rng& rng, double rate, double sigma, double bound, std::vector<double>* weights);

}  // namespace kgp::gp

#endif
