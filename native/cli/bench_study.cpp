// kgp bench study: the paper's study (assets/studies/paper.json) at a small seed and generation
// count, run end to end (files included) with 1 and with 2 workers; reports runs per second,
// the 1 -> 2 job scaling and the projected time of the full study at 30 seeds. Then the
// baseline workload: three fixed, self-contained experiments (assets/bench/) of 15
// generations each, the yardstick docs/batch.md compares releases with.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>

#include "core/exp/batch.h"
#include "native/cli/batch_runner.h"
#include "native/cli/cli_common.h"
#include "native/cli/commands.h"
#include "native/cli/progress.h"

namespace kgp::cli {
namespace {

bool LoadPaperPlan(exp::StudyPlan* plan) {
  std::string file = FindAsset("studies/paper.json"), text, error;
  base::Diagnostics ds;
  if (file.empty() || !ReadFile(file, &text, &error)) {
    PrintError("bench", "assets/studies/paper.json not found (run from the repository)");
    return false;
  }
  if (!exp::ParseStudyPlan(text, file, plan, &ds)) {
    PrintDiagnostics(file, ds, text);
    return false;
  }
  return true;
}

std::string TempFolder() {
  const char* base = std::getenv("TMPDIR");
  std::string pattern = std::string(base && *base ? base : "/tmp") + "/kgp-bench-study-XXXXXX";
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  return ::mkdtemp(buf.data()) ? std::string(buf.data()) : std::string();
}

// True when the two batch folders hold the same statistics and champions for every run.
bool SameResults(const std::vector<exp::BatchRun>& runs, const std::string& a, const std::string& b) {
  for (const exp::BatchRun& r : runs)
    for (const char* f : {"/stats.csv", "/best.json"}) {
      std::string x, y, error;
      if (!ReadFile(a + "/" + r.folder + f, &x, &error) || !ReadFile(b + "/" + r.folder + f, &y, &error) || x != y)
        return false;
    }
  return true;
}

// The baseline workload's wall-clock seconds, the minimum of `repeats` runs with one job; -1
// if it could not run.
double BaselineSeconds(const std::string& tmp, int repeats) {
  exp::StudyPlan plan;
  plan.name = "baseline";
  for (const char* name : {"light_tree", "obstacle_arl", "wall_adf"}) {
    std::string file = FindAsset(std::string("bench/") + name + ".json");
    if (file.empty()) return -1;
    plan.experiments.push_back(file);
  }
  plan.seeds = 1;
  plan.settings = {"evolution.generations=15"};
  std::vector<exp::BatchRun> runs = exp::ExpandPlan(plan);
  std::vector<int> gens, all = {0, 1, 2};
  if (!CheckBatchExperiments(plan, runs, &gens)) return -1;
  double best = -1;
  for (int r = 0; r < repeats; ++r) {
    BatchOptions opts;
    opts.outDir = tmp + "/baseline" + std::to_string(r);
    opts.quiet = true;
    BatchOutcome o = ExecuteBatch(runs, gens, all, opts);
    if (!o.failed.empty()) return -1;
    if (best < 0 || o.seconds < best) best = o.seconds;
  }
  return best;
}

}  // namespace

int BenchStudy(int seeds, int generations) {
  exp::StudyPlan real;
  if (!LoadPaperPlan(&real)) return kExitBadInput;
  exp::StudyPlan small = real;
  small.seeds = seeds;
  small.settings.push_back("evolution.generations=" + std::to_string(generations));
  std::vector<exp::BatchRun> runs = exp::ExpandPlan(small), realRuns = exp::ExpandPlan(real);
  std::vector<int> gens, realGens;
  std::vector<double> costs;
  if (!CheckBatchExperiments(small, runs, &gens, &costs) || !CheckBatchExperiments(real, realRuns, &realGens))
    return kExitBadInput;
  std::map<std::string, int> realGenerationsOf;  // key -> the plan's real generation count
  for (std::size_t i = 0; i < realRuns.size(); ++i) realGenerationsOf[realRuns[i].key] = realGens[i];
  std::vector<int> all(runs.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);

  std::string tmp = TempFolder();
  if (tmp.empty()) {
    PrintError("bench", std::string("cannot create a temporary folder: ") + std::strerror(errno));
    return kExitFailure;
  }
  std::printf("study '%s': %zu runs (%zu tasks x %zu methods x %d seed(s), %d generations each), files written:\n",
              small.name.c_str(), runs.size(), small.tasks.size(), small.methods.size(), seeds, generations);
  BatchOutcome one, two;
  for (int jobs : {1, 2}) {
    BatchOptions opts;
    opts.outDir = tmp + "/jobs" + std::to_string(jobs);
    opts.jobs = jobs;
    opts.quiet = true;
    opts.costs = costs;
    BatchOutcome o = ExecuteBatch(runs, gens, all, opts);
    if (!o.failed.empty()) {
      RemoveTree(tmp);
      return kExitFailure;
    }
    std::printf("  --jobs %d   %7.2f s   %6.2f runs/s   %7.1f generations/s\n", jobs, o.seconds,
                runs.size() / o.seconds, runs.size() * generations / o.seconds);
    (jobs == 1 ? one : two) = o;
  }
  std::size_t slowest = 0;
  for (std::size_t i = 1; i < runs.size(); ++i)
    if (one.runSeconds[i] > one.runSeconds[slowest]) slowest = i;
  std::printf("  slowest run %s: %.2f s of %.2f s (no job count finishes sooner)\n", runs[slowest].key.c_str(),
              one.runSeconds[slowest], one.seconds);
  bool same = SameResults(runs, tmp + "/jobs1", tmp + "/jobs2");
  double baseline = BaselineSeconds(tmp, 3);
  RemoveTree(tmp);
  double speedup = one.seconds / two.seconds;
  std::printf("  scaling 1 -> 2 jobs: %.2fx (%.0f%% parallel efficiency); results identical: %s\n", speedup,
              50 * speedup, same ? "yes" : "NO");

  // Each run's measured time per generation, times the plan's real generations, times 30 seeds.
  double serial = 0;
  for (std::size_t i = 0; i < runs.size(); ++i)
    serial += one.runSeconds[i] / generations * realGenerationsOf[runs[i].key] * 30.0 / seeds;
  std::printf("projected full study (%zu runs: 30 seeds, the plan's generations): %s with 1 job, %s with 2 jobs\n",
              small.tasks.size() * small.methods.size() * 30, FormatDuration(serial).c_str(),
              FormatDuration(serial / speedup).c_str());
  std::printf("  (extrapolated linearly from %d generations per run; programs that grow or shrink make it\n"
              "  approximate: --generations 100 times the plan's real runs)\n", generations);
  if (baseline < 0) {
    PrintError("bench", "the baseline workload (assets/bench/) could not run");
    return kExitFailure;
  }
  std::printf("baseline workload (assets/bench/: light_tree, obstacle_arl, wall_adf, 15 generations each,\n"
              "  1 job, files written): %.2f s (min of 3)\n", baseline);
  return same ? kExitOk : kExitFailure;
}

}  // namespace kgp::cli
