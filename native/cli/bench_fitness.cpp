// kgp bench fitness: evaluations per second of the three paper fitness scripts.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "core/base/rng.h"
#include "core/fitness/fitness.h"
#include "native/cli/cli_common.h"
#include "native/cli/commands.h"

namespace kgp::cli {
namespace {

const char* const kScripts[] = {"obstacle_avoidance.fit", "wall_following.fit", "light_avoidance.fit"};
constexpr int kInputVectors = 1024;
constexpr double kSecondsPerRun = 0.25;

// assets/fitness/NAME from the working directory, else from the source tree this was built from.
bool ReadScript(const std::string& name, std::string* source, std::string* error) {
  if (ReadFile("assets/fitness/" + name, source, error)) return true;
  std::string here = __FILE__;
  std::size_t cut = here.rfind("native/cli/");
  return cut != std::string::npos && ReadFile(here.substr(0, cut) + "assets/fitness/" + name, source, error);
}

// Varied steps, so the scripts' branches are taken in no fixed pattern: free space, a wall
// at medium range and touching, motor commands over the usual -10..10.
std::vector<fitness::FitnessInputs> MakeInputs() {
  base::Rng rng(2024, 7);
  std::vector<fitness::FitnessInputs> inputs(kInputVectors);
  for (fitness::FitnessInputs& in : inputs) {
    in.m1 = base::UniformIntRange(rng, -10, 10);
    in.m2 = base::UniformIntRange(rng, -10, 10);
    std::uint32_t regime = base::UniformInt(rng, 3);
    std::int32_t top = regime == 0 ? 10 : regime == 1 ? 400 : 1023;
    for (double& s : in.s) s = base::UniformIntRange(rng, 0, top);
    for (double& l : in.l) l = base::UniformIntRange(rng, 50, 500);
  }
  return inputs;
}

// Evaluations per second over `rounds` passes through `inputs`.
double Measure(const fitness::Program& program, const std::vector<fitness::FitnessInputs>& inputs, long rounds,
               double* sink) {
  double start = WallSeconds();
  double sum = 0;
  for (long r = 0; r < rounds; ++r)
    for (const fitness::FitnessInputs& in : inputs) sum += program.Evaluate(in);
  double seconds = WallSeconds() - start;
  *sink += sum;
  return static_cast<double>(rounds) * static_cast<double>(inputs.size()) / seconds;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int BenchFitness(int repeats) {
  std::vector<fitness::FitnessInputs> inputs = MakeInputs();
  std::printf("fitness scripts (%d input vectors, %d runs each):\n", kInputVectors, repeats);
  double sink = 0;
  for (const char* name : kScripts) {
    std::string source, error;
    if (!ReadScript(name, &source, &error)) {
      PrintError("bench", error);
      return kExitFailure;
    }
    fitness::Program program;
    base::Diagnostics diags;
    if (!fitness::Compile(source, &program, &diags)) {
      PrintDiagnostics(name, diags, source);
      return kExitFailure;
    }
    double estimate = Measure(program, inputs, 200, &sink);  // also warms up
    long rounds = std::max(1L, static_cast<long>(estimate * kSecondsPerRun / kInputVectors));
    std::vector<double> rates;
    for (int r = 0; r < repeats; ++r) rates.push_back(Measure(program, inputs, rounds, &sink));
    double low = *std::min_element(rates.begin(), rates.end()), median = Median(rates);
    std::printf("  %-24s %3zu instructions  min %7.2f M  median %7.2f M evaluations/s  (%.1f ns each)\n", name,
                program.InstructionCount(), low * 1e-6, median * 1e-6, 1e9 / median);
  }
  if (sink == 0.5) std::printf("\n");  // keeps the sums observable
  return kExitOk;
}

}  // namespace kgp::cli
