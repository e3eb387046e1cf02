// Batches: many runs of experiments — methods × tasks × seeds — described by a study plan
// ("study/1", docs/batch.md) and expanded here into a fixed, numbered list of runs.
//
// Everything that decides what a run computes lives here and depends only on the plan: each
// run's key, folder and seed come from stable names (task, method, seed index), never from how
// the runs are split into shards or spread over threads. The shell (kgp batch) reads the
// files, runs the list with any number of workers and writes one folder per run.
//
//   StudyPlan plan;
//   ParseStudyPlan(text, "paper.json", &plan, &errors);
//   std::vector<BatchRun> runs = ExpandPlan(plan);
//   for (int i : ShardIndices(runs.size(), shard)) ... run runs[i] ...
#ifndef KGP_EXP_BATCH_H
#define KGP_EXP_BATCH_H

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/diagnostic.h"
#include "core/base/json.h"

namespace kgp::exp {

inline constexpr const char* kStudyKind = "study/1";
inline constexpr const char* kBatchKind = "batch/1";

/// A study plan. Either `experiments` (paths) or `tasks` (with `methods`, naming the files
/// `<experimentFolder>/<task>_<method>.json`) lists what to run.
struct StudyPlan {
  std::string name;                       ///< shown in progress and in batch.json
  std::string file;                       ///< where the plan came from ("" for an implicit plan)
  std::vector<std::string> experiments;   ///< experiment files, resolved against the plan's folder
  std::vector<std::string> tasks;         ///< task names, e.g. "obstacle"
  std::vector<std::string> methods;       ///< method names; with experiments: each is run with each
  std::string experimentFolder = "../experiments";  ///< where tasks' files are, relative to the plan
  int seeds = 10;                         ///< replicates per (experiment, method), 1 … 100000
  std::uint64_t seed = 1;                 ///< base of the per-run seeds (change it for a fresh set)
  std::vector<std::string> settings;      ///< `key.path=value` overrides applied to every run
  std::size_t ownSettings = 0;            ///< how many of `settings` (the first) the plan file holds
};

/// One run of a batch.
struct BatchRun {
  int index = 0;                  ///< position in the expanded plan, 0-based (Slurm-style lists)
  std::string key;                ///< e.g. "obstacle_tree"; unique per (experiment, method)
  std::string folder;             ///< "<key>/seed-<k>", relative to the batch folder
  std::string experimentFile;     ///< the experiment file to load
  std::string planPath;           ///< the plan entry it comes from ("/tasks/0"), for messages
  std::string method;             ///< method override ("" = the file's own method)
  std::string seedGroup;          ///< the task the seed is drawn for (shared by all methods)
  int seedIndex = 0;              ///< k, 0-based
  std::uint64_t seed = 0;         ///< the run's seed, < 2^53 (exact in JSON and JavaScript)
  std::vector<std::string> settings;  ///< overrides for LoadExperiment, the seed last
};

/// Parses a study/1 plan; `file` is its path (experiment paths resolve against its folder).
/// False with errors located by JSON path.
bool ParseStudyPlan(std::string_view text, const std::string& file, StudyPlan* out, base::Diagnostics* errors);

/// Checks a plan built in code (or after command-line overrides): names, counts, unique keys.
/// Errors have `path` set to the offending plan key.
bool ValidatePlan(const StudyPlan& plan, base::Diagnostics* errors);

/// The runs of a (valid) plan in canonical order: experiments (or tasks) in plan order, then
/// methods in plan order, then seed indices 0 … seeds-1.
std::vector<BatchRun> ExpandPlan(const StudyPlan& plan);

/// Re-addresses the diagnostics of loading `run`'s experiment that one of the plan file's own
/// settings caused (the error's JSON path at or below the path the last setting writing there
/// wrote) to the plan: file plan.file, path "/settings/N", and the experiment's path in the
/// message when it lies deeper than the setting's ("plan.json: /settings/1: unknown key 'a'").
void AddressSettingErrors(const StudyPlan& plan, const BatchRun& run, base::Diagnostics* diagnostics);

/// The seed of replicate `seedIndex` of `seedGroup` under a plan's base seed: a stable hash,
/// below 2^53. Every method of a task gets the same seed for a given replicate (common random
/// numbers: the same start positions and world noise streams).
std::uint64_t RunSeed(std::uint64_t baseSeed, std::string_view seedGroup, int seedIndex);

/// The task a key belongs to: the key without a trailing "_<method>" or "-<method>"
/// ("obstacle_tree" -> "obstacle"); the key itself otherwise.
std::string SeedGroupOf(const std::string& key);

/// Which shard of how many (1-based index): "2/4".
struct Shard {
  int index = 1, count = 1;
};
/// Parses "I/N" with 1 <= I <= N; false with `error` set otherwise.
bool ParseShard(std::string_view text, Shard* out, std::string* error);
/// The shard from Slurm array variables (SLURM_ARRAY_TASK_ID, _MIN, _COUNT as given, any may
/// be empty): index = ID - MIN + 1 (MIN defaults to 0), count = COUNT.
bool ShardFromSlurm(std::string_view taskId, std::string_view taskMin, std::string_view taskCount, Shard* out,
                    std::string* error);
/// The run indices of a shard, round robin (index % count == shard.index - 1), so each shard
/// gets a mix of tasks and methods. The shards of one count partition 0 … total-1.
std::vector<int> ShardIndices(int total, Shard shard);

/// Sorted distinct indices in Slurm array syntax: {3, 5, 6, 7} -> "3,5-7"; {} -> "".
std::string FormatIndexList(std::vector<int> indices);
/// Parses "3,5-7" into sorted distinct indices, each in [0, limit); false with `error` set.
bool ParseIndexList(std::string_view text, int limit, std::vector<int>* out, std::string* error);

/// batch.json: the batch's name and every run (index, key, folder, experiment, method, seed,
/// generations), so `kgp batch --status` can check a folder without the plan.
base::Json BatchJson(const StudyPlan& plan, const std::vector<BatchRun>& runs, const std::vector<int>& generations);

/// What --status needs of one run listed in batch.json.
struct BatchEntry {
  int index = 0;
  std::string folder;
  int generations = 0;
};
/// Reads batch.json back; false with located errors.
bool ParseBatchJson(const base::Json& doc, std::vector<BatchEntry>* out, base::Diagnostics* errors);

/// True when a run folder's best.json text (its controller/1 document) is the one written
/// after the last of `generations` generations: the run is finished.
bool BestIsFinal(std::string_view bestJsonText, int generations);

}  // namespace kgp::exp

#endif
