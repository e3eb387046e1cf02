// libFuzzer target over experiment/1 files (exp::LoadExperiment, as kgp run reads them with
// unknown keys as errors and the viewer with unknown keys as warnings; exp::ParseRunInfo, as
// kgp report reads a run folder's experiment.json). The experiment may name any shipped world
// or fitness file (fuzz_common.h AssetReader). What loads is run: exp::Run::Create, Start and
// RunSteps in slices, at most kStepBudget control steps and kMaxGenerations generations.
// Besides crashes, hangs and sanitizer reports it catches broken invariants (each traps):
//   - a rejected experiment, and a run that cannot be created, says where and why;
//   - an experiment accepted as a file is accepted by the viewer too;
//   - the resolved experiment (a run folder's experiment.json) loads on its own, without
//     files, to the same resolved experiment, and the report reads it;
//   - the run's stats.csv reads back (exp::ParseStatsCsv) row for row, its best.json loads
//     (exp::ParseController), and its snapshot resumes a new run to the same snapshot.
//
// The harness bounds its own work: it skips experiments with more than kMaxPopulation
// individuals (Start makes them all, a generation breeds them all) and asks for a bounded
// number of steps. Everything else an experiment can ask for in one step or one generation
// (world objects and robots, test worlds, method parameters, the script) is the product's to
// bound: the fuzzer reports what is slow.
// Built by the optional experiment_fuzz target (clang, -DKGP_BUILD_FUZZERS=ON); the normal
// build replays the seed corpus through the same function (experiment_fuzz_replay, a ctest test).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "core/exp/controller_file.h"
#include "core/exp/report.h"
#include "core/exp/run.h"
#include "tests/fuzz/fuzz_common.h"
#include "tests/fuzz/json_mutator.h"

namespace {

using kgp::base::Diagnostics;
using kgp::base::UnknownKeys;
using kgp::exp::ExperimentDef;
using kgp::exp::Run;
using kgp::fuzz::Located;
using kgp::fuzz::Require;

constexpr int kMaxPopulation = 32;
constexpr int kStepBudget = 96;
constexpr int kMaxGenerations = 2;

bool Load(std::string_view text, const std::string& file, const kgp::exp::FileReader& read, UnknownKeys unknown,
          ExperimentDef* def) {
  Diagnostics ds;
  const bool ok = kgp::exp::LoadExperiment(text, file, read, {}, def, &ds, unknown);
  Require(ok || Located(ds));
  return ok;
}

// A run folder's experiment.json: self-contained, read by kgp run --resume and kgp report.
void CheckResolved(const ExperimentDef& def) {
  const std::string resolved = kgp::base::DumpJson(kgp::exp::ResolvedExperimentJson(def));
  auto noFiles = [](const std::string& path, std::string*, std::string* error) {
    *error = "no file '" + path + "' here";
    return false;
  };
  ExperimentDef again;
  Require(Load(resolved, "run/experiment.json", noFiles, UnknownKeys::kError, &again));
  Require(kgp::base::DumpJson(kgp::exp::ResolvedExperimentJson(again)) == resolved);
  kgp::exp::RunInfo info;
  Diagnostics ds;
  Require(kgp::exp::ParseRunInfo(resolved, &info, &ds));
}

// What a run leaves in its folder reads back.
void CheckOutputs(Run& run) {
  kgp::exp::RunStats stats;
  Diagnostics ds;
  if (!run.History().empty()) {
    Require(kgp::exp::ParseStatsCsv(run.StatsCsv(), &stats, &ds));
    Require(stats.rows.size() == run.History().size());
    kgp::exp::ControllerDef best;
    Require(kgp::exp::ParseController(kgp::base::DumpJson(run.BestController()), &best, &ds));
  }
  kgp::base::Json snapshot;
  Require(kgp::base::ParseJson(kgp::base::DumpJson(run.Snapshot()), &snapshot, &ds));
  std::unique_ptr<Run> resumed = Run::Create(run.Experiment(), &ds);
  Require(resumed != nullptr);
  Require(resumed->Resume(snapshot, &ds));
  Require(resumed->Snapshot() == run.Snapshot());
}

void RunBriefly(const ExperimentDef& def) {
  Diagnostics ds;
  std::unique_ptr<Run> run = Run::Create(def, &ds);
  if (!run) {
    Require(Located(ds));
    return;
  }
  run->Start();
  int generations = 0;
  for (int slice = 1, budget = kStepBudget; budget > 0 && generations < kMaxGenerations; slice = slice % 7 + 1) {
    int taken = 0;
    if (run->RunSteps(slice, &taken)) ++generations;
    Require(taken >= 0 && taken <= slice);
    budget -= taken > 0 ? taken : 1;
    const double progress = run->GenerationProgress();
    Require(progress >= 0 && progress <= 1);
  }
  CheckOutputs(*run);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = kgp::fuzz::InputText(data, size);
  kgp::exp::RunInfo info;
  Diagnostics ds;
  if (!kgp::exp::ParseRunInfo(text, &info, &ds)) Require(Located(ds));
  ExperimentDef file, viewer;
  const bool fileOk = Load(text, "experiments/fuzz.json", kgp::fuzz::AssetReader(), UnknownKeys::kError, &file);
  if (!Load(text, "experiments/fuzz.json", kgp::fuzz::AssetReader(), UnknownKeys::kWarning, &viewer)) {
    Require(!fileOk);
    return 0;
  }
  CheckResolved(viewer);
  if (viewer.evolution.population > kMaxPopulation) return 0;
  RunBriefly(viewer);
  return 0;
}
