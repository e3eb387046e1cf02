// kgp bench gp: tournaments per second of each method on obstacle avoidance, and program
// node-evaluations per second of the evaluators.
#include <algorithm>
#include <cstdio>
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

// Tournaments per second of whole generations (simulation, programs, fitness, breeding).
double TournamentsPerSecond(const exp::ExperimentDef& def, int generations) {
  base::Diagnostics ds;
  std::unique_ptr<exp::Run> run = exp::Run::Create(def, &ds);
  if (!run) return 0;
  run->Start();
  double start = WallSeconds();
  for (int g = 0; g < generations; ++g) run->RunGeneration();
  return generations * (def.evolution.population / 2) / (WallSeconds() - start);
}

// Program nodes (or instructions) evaluated per second over a random population.
double NodeEvalsPerSecond(const std::string& method, int passes) {
  base::Diagnostics ds;
  std::unique_ptr<gp::Method> m = gp::CreateMethod(method, base::Json::object(), "", &ds);
  if (!m) return 0;
  base::Rng rng(7);
  m->Initialize(rng, 200);
  double nodes = 0;
  for (int i = 0; i < m->PopulationSize(); ++i) nodes += m->Measure(i).evaluational;
  std::vector<gp::ProgramInputs> inputs(64);
  for (gp::ProgramInputs& in : inputs) {
    for (int k = 0; k < 8; ++k) {
      in.s[k] = static_cast<std::int32_t>(base::UniformInt(rng, 1024));
      in.l[k] = static_cast<std::int32_t>(50 + base::UniformInt(rng, 451));
    }
  }
  std::int64_t checksum = 0;
  double start = WallSeconds();
  for (int p = 0; p < passes; ++p)
    for (int i = 0; i < m->PopulationSize(); ++i) checksum += m->Run(i, inputs[static_cast<std::size_t>((p + i) & 63)]).m1;
  double seconds = WallSeconds() - start;
  if (checksum == 42) std::printf(" ");  // keeps the loop from being optimised away
  return nodes * passes / seconds;
}

}  // namespace

int BenchGp(int repeats) {
  std::printf("evolution on obstacle avoidance (population 100, %d runs each):\n", repeats);
  for (const std::string& method : gp::MethodNames()) {
    exp::ExperimentDef def;
    if (!LoadObstacleExperiment(method, &def)) return kExitBadInput;
    std::vector<double> rates;
    for (int r = 0; r < repeats; ++r) rates.push_back(TournamentsPerSecond(def, 20));
    std::printf("  %-8s min %8.0f  median %8.0f tournaments/s\n", method.c_str(),
                *std::min_element(rates.begin(), rates.end()), MedianOf(rates));
  }
  std::printf("program evaluation (random initial population of 200):\n");
  for (const std::string& method : gp::MethodNames()) {
    std::vector<double> rates;
    for (int r = 0; r < repeats; ++r) rates.push_back(NodeEvalsPerSecond(method, 2000));
    std::printf("  %-8s min %7.1f M  median %7.1f M node-evals/s\n", method.c_str(),
                *std::min_element(rates.begin(), rates.end()) * 1e-6, MedianOf(rates) * 1e-6);
  }
  std::printf("  anchors: DEAP ~50 M node-evals/s; a plain C++ postfix interpreter ~800 M\n");
  return kExitOk;
}

}  // namespace kgp::cli
