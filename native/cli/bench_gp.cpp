// kgp bench gp: tournaments per second of each method on obstacle avoidance, and the time of
// one control step of the evolved programs with the reference interpreter and compiled.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

#include "core/base/rng.h"
#include "core/exp/experiment.h"
#include "core/exp/run.h"
#include "core/gp/registry.h"
#include "native/cli/cli_common.h"
#include "native/cli/commands.h"

namespace kgp::cli {
namespace {

double MedianOf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

bool LoadObstacleExperiment(const std::string& method, exp::ExperimentDef* def) {
  std::string file = FindAsset("experiments/obstacle_tree.json"), text, error;
  base::Diagnostics ds;
  if (file.empty() || !ReadFile(file, &text, &error)) {
    PrintError("bench", "assets/experiments/obstacle_tree.json not found (run from the repository)");
    return false;
  }
  if (!exp::LoadExperiment(text, file, ReadFileForCore, {"method.name=" + method}, def, &ds)) {
    PrintDiagnostics(file, ds, text);
    return false;
  }
  return true;
}

// A run of `def` after `generations` generations; *rate receives its tournaments per second
// (simulation, programs, fitness, breeding).
std::unique_ptr<exp::Run> EvolvedRun(const exp::ExperimentDef& def, int generations, double* rate) {
  base::Diagnostics ds;
  std::unique_ptr<exp::Run> run = exp::Run::Create(def, &ds);
  *rate = 0;
  if (!run) return nullptr;
  run->Start();
  double start = WallSeconds();
  for (int g = 0; g < generations; ++g) run->RunGeneration();
  *rate = generations * (def.evolution.population / 2) / (WallSeconds() - start);
  return run;
}

// Sensor-like inputs (IR 0..1023, light 50..500), a few dozen to cycle through.
std::vector<gp::ProgramInputs> BenchInputs() {
  base::Rng rng(7);
  std::vector<gp::ProgramInputs> inputs(64);
  for (gp::ProgramInputs& in : inputs) {
    for (int k = 0; k < 8; ++k) {
      in.s[k] = static_cast<std::int32_t>(base::UniformInt(rng, 1024));
      in.l[k] = static_cast<std::int32_t>(50 + base::UniformInt(rng, 451));
    }
  }
  return inputs;
}

// Nanoseconds per control step of one individual, as evolution runs it: each individual of the
// population in turn for `steps` consecutive steps on varied inputs, with the compiled code (Run)
// or the reference interpreter (RunReference).
double NsPerStep(gp::Method& m, bool compiled, int steps) {
  static const std::vector<gp::ProgramInputs> inputs = BenchInputs();
  std::int64_t checksum = 0;
  for (int i = 0; i < m.PopulationSize(); ++i) checksum += m.Run(i, inputs[0]).m1;  // compiles what changed
  double start = WallSeconds();
  for (int i = 0; i < m.PopulationSize(); ++i) {
    for (int step = 0; step < steps; ++step) {
      const gp::ProgramInputs& in = inputs[static_cast<std::size_t>((step + i) & 63)];
      gp::ProgramOutputs out = compiled ? m.Run(i, in) : m.RunReference(i, in);
      checksum += out.m1 ^ out.m2;
    }
  }
  double seconds = WallSeconds() - start;
  if (checksum == 42) std::printf(" ");  // keeps the loop from being optimised away
  return seconds * 1e9 / (static_cast<double>(steps) * m.PopulationSize());
}

// Mean evaluational complexity (node evaluations per step of the reference interpreter).
double MeanEc(const gp::Method& m) {
  double ec = 0;
  for (int i = 0; i < m.PopulationSize(); ++i) ec += m.Measure(i).evaluational;
  return ec / m.PopulationSize();
}

}  // namespace

int BenchGp(int repeats) {
  constexpr int kGenerations = 20;
  constexpr int kStepsPerEvaluation = 200;  // the paper's evaluation length
  std::printf("evolution on obstacle avoidance (population 100, %d generations, %d runs each):\n", kGenerations,
              repeats);
  std::vector<std::unique_ptr<exp::Run>> evolved;
  for (const std::string& method : gp::MethodNames()) {
    exp::ExperimentDef def;
    if (!LoadObstacleExperiment(method, &def)) return kExitBadInput;
    std::vector<double> rates(static_cast<std::size_t>(repeats));
    std::unique_ptr<exp::Run> last;  // its population is timed below
    for (double& rate : rates) last = EvolvedRun(def, kGenerations, &rate);
    std::printf("  %-8s min %8.0f  median %8.0f tournaments/s\n", method.c_str(),
                *std::min_element(rates.begin(), rates.end()), MedianOf(rates));
    evolved.push_back(std::move(last));
  }
  // The fastest of the repeats: on a shared machine the others measure the other work.
  std::printf("program evaluation (those evolved populations; best of %d):\n", repeats);
  std::printf("  %-8s %8s %22s %22s %8s\n", "method", "EC", "reference ns/step", "compiled ns/step", "speedup");
  for (std::size_t k = 0; k < evolved.size(); ++k) {
    if (!evolved[k]) return kExitBadInput;
    gp::Method& m = evolved[k]->Method();
    std::vector<double> reference, compiled;
    for (int r = 0; r < repeats; ++r) {
      reference.push_back(NsPerStep(m, false, kStepsPerEvaluation));
      compiled.push_back(NsPerStep(m, true, kStepsPerEvaluation));
    }
    const double ec = MeanEc(m);
    const double ref = *std::min_element(reference.begin(), reference.end());
    const double fast = *std::min_element(compiled.begin(), compiled.end());
    std::printf("  %-8s %8.1f %11.1f (%5.2f/node) %11.1f (%5.2f/node) %7.2fx\n", m.Name().c_str(), ec, ref, ref / ec,
                fast, fast / ec, ref / fast);
  }
  std::printf("  (each individual for %d consecutive steps, as in an evaluation; EC: node evaluations\n"
              "   per step of the reference interpreter, the population mean)\n", kStepsPerEvaluation);
  return kExitOk;
}

}  // namespace kgp::cli
