// Run folders (docs/file-formats.md#run-folder): what `kgp run` and `kgp batch` leave behind —
// experiment.json, stats.csv, stats.json, best.json, snapshots/ — and how an interrupted run
// continues from its last snapshot. Every file is written atomically. Messages go to stderr
// as "kgp COMMAND: ..." (or located diagnostics naming the file).
#ifndef KGP_CLI_RUN_FOLDER_H
#define KGP_CLI_RUN_FOLDER_H

#include <functional>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/json.h"
#include "core/exp/experiment.h"
#include "core/exp/run.h"
#include "core/exp/stats.h"

namespace kgp::cli {

/// "gen-000010.json": the snapshot written after generation 10.
std::string SnapshotName(int generation);
/// True if `name` is exactly a SnapshotName (temporaries and other files are not snapshots).
bool IsSnapshotName(const std::string& name);

/// Writes `j` (canonical layout) to `path` atomically; false after reporting the error.
bool WriteJsonFile(std::string_view command, const std::string& path, const base::Json& j);

/// What loading an experiment file and creating its run gave.
struct LoadedRun {
  std::string text;               ///< the experiment file's text
  std::string readError;          ///< why the file could not be read ("" if it was)
  exp::ExperimentDef def;         ///< the experiment, once it loaded
  base::Diagnostics diagnostics;  ///< located problems (and warnings)
  std::unique_ptr<exp::Run> run;  ///< nullptr if anything was wrong
};
/// Loads the experiment `file` with `settings` overrides and creates its run; prints nothing.
LoadedRun LoadRunQuietly(const std::string& file, const std::vector<std::string>& settings);
/// Prints why `loaded` failed: the read error as "kgp COMMAND: ...", the diagnostics against
/// `file` (quoting its lines, or the fitness script's for errors in the script's file).
/// Lines already in `shown` (if given) are skipped, and every printed line is added to it.
void PrintLoadProblems(std::string_view command, const std::string& file, const LoadedRun& loaded,
                       std::set<std::string>* shown = nullptr);
/// Loads the experiment `file` with `settings` overrides and creates its run; nullptr after
/// printing located diagnostics.
std::unique_ptr<exp::Run> LoadRun(std::string_view command, const std::string& file,
                                  const std::vector<std::string>& settings);

/// Creates `dir` and `dir/snapshots` (removing temporaries a killed first write left); false
/// after reporting the error.
bool MakeRunFolder(std::string_view command, const std::string& dir);
/// Removes what a killed writer left in run folder `dir` and its snapshots (never an output).
void RemoveRunTemporaries(const std::string& dir);

/// Writes experiment.json, the resolved experiment; false after reporting the error.
bool WriteExperimentFile(std::string_view command, const exp::Run& run, const std::string& dir);

/// Writes stats.csv, stats.json and best.json (in this order: best.json last); false after
/// reporting the error.
bool WriteRunOutputs(std::string_view command, const exp::Run& run, const std::string& dir);

/// Continues `run` from the newest file in `dir/snapshots`, or starts it afresh when there is
/// none (interrupted before the first snapshot); false after reporting a bad snapshot.
bool ResumeFromLastSnapshot(std::string_view command, exp::Run* run, const std::string& dir);

/// Runs the remaining generations, writing a snapshot and the outputs every
/// evolution.snapshot_every generations and the outputs at the end (once: not again when the
/// last generation wrote them). `onGeneration` (may be
/// empty) sees each generation's statistics. Returns an exit code (0, or 1 on a write error).
int EvolveInFolder(std::string_view command, exp::Run* run, const std::string& dir,
                   const std::function<void(const exp::Stats&)>& onGeneration);

}  // namespace kgp::cli

#endif
