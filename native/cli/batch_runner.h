// Runs the runs of an expanded study plan (core/exp/batch.h) with worker threads, one run
// folder each (native/cli/run_folder.h), skipping finished runs and resuming interrupted ones.
// Used by `kgp batch` and `kgp bench study`. Results never depend on the number of workers:
// each run is computed by one worker from its own experiment and seed, and written to its
// own folder.
#ifndef KGP_CLI_BATCH_RUNNER_H
#define KGP_CLI_BATCH_RUNNER_H

#include <string>
#include <vector>

#include "core/exp/batch.h"

namespace kgp::cli {

/// The machine's worker count: hardware threads (1 where there are no threads, as in the
/// WebAssembly build).
int DefaultJobs();

/// Loads the experiment of every (experiment, method) of `runs` (the expanded `plan`) once,
/// printing located diagnostics (those the plan's own entries caused against the plan file);
/// fills each run's generation count and, if `costs` is given, an estimate of its work (control
/// steps). False if any experiment is bad.
bool CheckBatchExperiments(const exp::StudyPlan& plan, const std::vector<exp::BatchRun>& runs,
                           std::vector<int>* generations, std::vector<double>* costs = nullptr);

/// Writes `dir`/batch.json unless it already holds exactly this text; false after reporting.
bool WriteBatchFile(const std::string& dir, const std::string& text, const std::string& tag);

/// True when `dir` holds a finished run of `generations` generations.
bool RunFolderFinished(const std::string& dir, int generations);

struct BatchOptions {
  std::string outDir;   ///< the batch folder; run i goes to outDir/runs[i].folder
  int jobs = 1;         ///< worker threads (1 = the calling thread only)
  bool quiet = false;   ///< no progress display
  std::string label;    ///< shown in the progress display
  std::vector<double> costs;  ///< per run (as from CheckBatchExperiments): the costliest start
                              ///< first, so no long run is left for the end; empty: plan order
};

struct BatchOutcome {
  int ran = 0;                    ///< runs computed (started or resumed) now
  int skipped = 0;                ///< runs found finished
  std::vector<int> failed;        ///< indices of runs that failed
  double seconds = 0;             ///< wall clock of the whole call
  std::vector<double> runSeconds; ///< per selected run (same order), 0 when skipped
};

/// Runs `selected` (indices into `runs`) with opts.jobs workers.
BatchOutcome ExecuteBatch(const std::vector<exp::BatchRun>& runs, const std::vector<int>& generations,
                          const std::vector<int>& selected, const BatchOptions& opts);

}  // namespace kgp::cli

#endif
