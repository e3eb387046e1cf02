// exp::Run: one evolution run of an experiment — it owns the world, the method's population,
// the compiled fitness script and the other robots' controllers — and the outputs a run
// leaves behind (statistics, best controller, snapshots). The CLI and the viewer are clients.
//
//   auto run = exp::Run::Create(def, &errors);
//   run->Start();
//   while (!run->Finished()) run->RunGeneration();
//   write run->StatsCsv(), run->BestController(), ...
//
// Interactive clients advance in slices instead (`run->RunSteps(budget)` once per frame) and
// may edit World() or replace the fitness script between slices; the results of an unedited
// run do not depend on how it was sliced.
#ifndef KGP_EXP_RUN_H
#define KGP_EXP_RUN_H

#include <memory>
#include <string>
#include <vector>

#include "core/base/diagnostic.h"
#include "core/base/json.h"
#include "core/exp/controller_file.h"
#include "core/exp/experiment.h"
#include "core/fitness/fitness.h"
#include "core/exp/evolution.h"
#include "core/gp/method.h"
#include "core/exp/stats.h"
#include "core/sim/world.h"

namespace kgp::exp {

inline constexpr const char* kSnapshotKind = "snapshot/1";

/// Where an inline fitness script is in an experiment file: errors in it are reported at this
/// JSON path with the script's own line and column in the message.
inline constexpr const char* kTaskSourcePath = "/task/source";

class Run {
 public:
  /// Compiles the script, creates the method and the world; nullptr with located errors. Errors
  /// in the script name its file (Diagnostic::file, with line and column in it) or, for an
  /// inline script, kTaskSourcePath ("/task/source: line 2, column 14: unknown name 'q'").
  static std::unique_ptr<Run> Create(const ExperimentDef& def, base::Diagnostics* errors);

  /// Starts with a random population (or call Resume instead).
  void Start();
  /// Runs the next generation and records its statistics.
  const exp::Stats& RunGeneration();
  /// Advances by at most `maxSteps` control steps (>= 1), stopping early at the end of a
  /// generation; true when a generation finished (its row is then History().back()).
  /// `stepsTaken` (may be null) receives the control steps made.
  bool RunSteps(int maxSteps, int* stepsTaken = nullptr);
  /// Fraction of the current generation done, 0 .. 1 (for progress displays).
  double GenerationProgress() const;
  /// Recompiles the fitness script with the task's param overrides and, if it compiles, makes
  /// the running evolution use it from the next step (Experiment().task.source follows). On
  /// errors the old script stays in force and false is returned with the diagnostics.
  bool SetFitnessSource(const std::string& source, base::Diagnostics* diagnostics);
  bool Finished() const { return Generation() >= def_.generations; }
  /// Raises the experiment's generations by `more` (> 0, up to kMaxGenerations), so that a
  /// finished run goes on; the generations run stay exactly as they were (a run does not
  /// depend on its length).
  void ExtendGenerations(int more);
  /// Where the on-line loop is now (Evolution::Moment).
  EvolutionMoment Moment() const { return evolution_->Moment(); }
  int Generation() const { return evolution_->Generation(); }

  const ExperimentDef& Experiment() const { return def_; }
  const std::vector<exp::Stats>& History() const { return history_; }
  const fitness::NonFiniteReport& NonFinite() const { return evolution_->NonFinite(); }
  sim::World& World() { return *world_; }
  gp::Method& Method() { return *method_; }

  /// stats.csv: header and one row per generation so far.
  std::string StatsCsv() const;
  /// stats.json: {"kgp": "stats/1", "rows": [...]} with each generation's best program.
  base::Json StatsJson() const;
  /// best.json: the last generation's best individual as a controller/1 document.
  base::Json BestController() const;

  /// The state between generations, enough to continue exactly (with the history so far);
  /// a generation that RunSteps has begun is not included.
  base::Json Snapshot() const;
  /// Continues from a Snapshot() of a run of the same experiment (a generation RunSteps had
  /// begun is dropped). All or nothing: false, with errors naming the JSON path of each bad
  /// value and what was expected, and the run exactly as before the call (its evolution, the
  /// method's population, the world and the history), if any part of the snapshot is wrong.
  bool Resume(const base::Json& snapshot, base::Diagnostics* errors);

 private:
  Run() = default;
  /// Classifies the generation's champion after every classify_every generations (so a run's
  /// statistics do not depend on how many generations it was asked for).
  void RecordBehaviour(exp::Stats* stats);

  /// Behaviour types of recently classified champions by program text, newest first. A
  /// classification depends only on the program and the experiment's fixed parts (test worlds,
  /// method, seed), and champions often stay champions for generations.
  struct Classified {
    std::string program;
    int type = 0;
  };
  static constexpr std::size_t kClassifiedKept = 8;

  ExperimentDef def_;
  std::unique_ptr<sim::World> world_;
  std::unique_ptr<gp::Method> method_;
  fitness::Program fitness_;
  std::vector<std::unique_ptr<sim::Controller>> others_;
  std::unique_ptr<exp::Evolution> evolution_;
  std::vector<exp::Stats> history_;
  std::vector<Classified> classified_;
};

}  // namespace kgp::exp

#endif
