// kgp batch: run methods × tasks × seeds — on all cores of a laptop, or one shard of a Slurm
// job array — into one folder per run; and report which runs of a batch folder are missing.
#include <cstdio>
#include <cstdlib>

#include "core/base/json.h"
#include "core/exp/batch.h"
#include "core/exp/experiment.h"
#include "native/cli/batch_runner.h"
#include "native/cli/cli_common.h"
#include "native/cli/commands.h"
#include "native/cli/progress.h"

namespace kgp::cli {
namespace {

const char kHelp[] =
    "usage: kgp batch PLAN.json|EXP.json... [--methods M,...] [--seeds N] [--generations N]\n"
    "                 [--set key.path=value ...] [--jobs J] [--shard I/N|slurm] [--only LIST]\n"
    "                 [--out DIR] [--list] [--quiet]\n"
    "       kgp batch --status DIR\n\n"
    "Runs every combination of a study plan (study/1, see docs/batch.md) or of the given\n"
    "experiment files: each (experiment or task, method) with seeds 0 .. N-1, into\n"
    "  DIR/batch.json               the expanded plan: every run's index, folder and seed\n"
    "  DIR/<task>_<method>/seed-<k>/ one run folder each (as kgp run writes it)\n"
    "A run's seed comes from its task and seed index only (every method of a task sees the\n"
    "same seeds), so the files are the same byte for byte for any --jobs and any sharding.\n"
    "Finished runs are skipped and interrupted ones resume from their last snapshot: run the\n"
    "same command again to continue an interrupted batch.\n\n"
    "  --methods M,...     run each experiment with each of these methods (tree, linear, adf,\n"
    "                      ma, arl); for a plan, replaces its methods\n"
    "  --seeds N           seeds per experiment and method (default: the plan's, else 10)\n"
    "  --generations N     override evolution.generations of every run\n"
    "  --set k.p=v         override any experiment value in every run (after the plan's)\n"
    "  --jobs J            worker threads (default: all cores)\n"
    "  --shard I/N         run only shard I of N (runs I-1, I-1+N, ...)\n"
    "  --shard slurm       the shard of this Slurm array task (SLURM_ARRAY_TASK_ID - _MIN + 1\n"
    "                      of SLURM_ARRAY_TASK_COUNT)\n"
    "  --only LIST         run only these run indices, e.g. 3,5-9 (what --status prints)\n"
    "  --out DIR           batch folder (default runs/<plan or first experiment name>)\n"
    "  --list              print the runs (index, folder, seed) and exit; with --shard or\n"
    "                      --only, the selected ones\n"
    "  --status DIR        print how many runs of DIR are finished and the missing ones'\n"
    "                      indices in Slurm array syntax (sbatch --array=LIST)\n"
    "  --quiet             no progress display\n\n"
    "exit codes: 0 all selected runs finished, 1 some run failed (listed on stderr), 2 bad\n"
    "arguments, plan or experiment (nothing is run)\n";

struct Options {
  std::vector<std::string> files, settings;
  std::string methods, shard, only, out, status;
  int seeds = 0, generations = 0, jobs = 0;
  bool list = false, quiet = false;
};

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t comma = text.find(',', start);
    if (comma == std::string::npos) comma = text.size();
    if (comma > start) out.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

// The plan from the positional files: one study/1 plan, or experiment/1 files.
bool BuildPlan(const Options& o, exp::StudyPlan* plan) {
  exp::StudyPlan implicit;
  bool havePlan = false;
  for (const std::string& file : o.files) {
    std::string text;
    base::Json doc;
    base::Diagnostics ds;
    if (!ReadInput("batch", file, &text)) return false;
    if (!base::ParseJson(text, &doc, &ds)) {
      PrintDiagnostics(file, ds, text);
      return false;
    }
    std::string kind = doc.is_object() && doc.contains("kgp") && doc["kgp"].is_string() ? doc["kgp"].get<std::string>() : "";
    if (kind == exp::kStudyKind) {
      if (havePlan || !implicit.experiments.empty()) {
        PrintError("batch", "'" + file + "': give one study plan, or experiment files, not both");
        return false;
      }
      if (!exp::ParseStudyPlan(text, file, plan, &ds)) {
        PrintDiagnostics(file, ds, text);
        return false;
      }
      havePlan = true;
    } else if (kind == "experiment/1") {
      if (havePlan) {
        PrintError("batch", "'" + file + "': give one study plan, or experiment files, not both");
        return false;
      }
      implicit.experiments.push_back(file);
    } else {
      PrintDiagnostics(file, {base::PathError("/kgp", "expected a study/1 plan or an experiment/1 file")}, text);
      return false;
    }
  }
  if (!havePlan) {
    *plan = implicit;
    plan->name = exp::FileStem(o.files.front());
  }
  if (plan->name.empty()) plan->name = exp::FileStem(o.files.front());
  return true;
}

// Command-line overrides, then the plan's checks (reported against the plan file).
bool ApplyOverrides(const Options& o, exp::StudyPlan* plan) {
  if (!o.methods.empty()) plan->methods = SplitList(o.methods);
  if (o.seeds > 0) plan->seeds = o.seeds;
  for (const std::string& s : o.settings) plan->settings.push_back(s);
  if (o.generations > 0) plan->settings.push_back("evolution.generations=" + std::to_string(o.generations));
  base::Diagnostics ds;
  if (exp::ValidatePlan(*plan, &ds)) return true;
  PrintDiagnostics(plan->file.empty() ? "(command line)" : plan->file, ds);
  return false;
}

// Which run indices this invocation runs: all, a shard, or a list.
bool SelectRuns(const Options& o, int total, std::vector<int>* selected, std::string* tag) {
  std::string error;
  *tag = "all";
  if (!o.only.empty()) {
    if (!exp::ParseIndexList(o.only, total, selected, &error)) {
      PrintError("batch", "--only: " + error);
      return false;
    }
    return true;
  }
  exp::Shard shard;
  if (o.shard == "slurm") {
    auto env = [](const char* name) { const char* v = std::getenv(name); return std::string(v ? v : ""); };
    if (!exp::ShardFromSlurm(env("SLURM_ARRAY_TASK_ID"), env("SLURM_ARRAY_TASK_MIN"), env("SLURM_ARRAY_TASK_COUNT"),
                             &shard, &error)) {
      PrintError("batch", error);
      return false;
    }
  } else if (!o.shard.empty() && !exp::ParseShard(o.shard, &shard, &error)) {
    PrintError("batch", "--shard: " + error);
    return false;
  }
  *selected = exp::ShardIndices(total, shard);
  *tag = std::to_string(shard.index) + "of" + std::to_string(shard.count);
  return true;
}

int Status(const std::string& dir) {
  std::string path = dir + "/batch.json", text;
  if (!ReadInput("batch", path, &text)) return kExitBadInput;
  base::Json doc;
  base::Diagnostics ds;
  std::vector<exp::BatchEntry> entries;
  if (!base::ParseJson(text, &doc, &ds) || !exp::ParseBatchJson(doc, &entries, &ds)) {
    PrintDiagnostics(path, ds, text);
    return kExitBadInput;
  }
  std::vector<int> missing;
  for (const exp::BatchEntry& e : entries)
    if (!RunFolderFinished(dir + "/" + e.folder, e.generations)) missing.push_back(e.index);
  std::printf("%s: %zu runs, %zu finished, %zu missing\n", dir.c_str(), entries.size(),
              entries.size() - missing.size(), missing.size());
  std::printf("missing: %s\n", missing.empty() ? "none" : exp::FormatIndexList(missing).c_str());
  return kExitOk;
}

// The selected runs (all of them without --shard or --only).
int ListRuns(const std::vector<exp::BatchRun>& runs, const std::vector<int>& selected) {
  for (int i : selected) {
    const exp::BatchRun& r = runs[static_cast<std::size_t>(i)];
    std::printf("%d %s %llu\n", r.index, r.folder.c_str(), static_cast<unsigned long long>(r.seed));
  }
  if (selected.size() == runs.size()) std::printf("%zu runs\n", runs.size());
  else std::printf("%zu of %zu runs selected\n", selected.size(), runs.size());
  return kExitOk;
}

bool ParseArgs(const Args& argv, Options* o, int* rc) {
  ArgReader args("batch", argv);
  std::string value;
  *rc = kExitOk;
  while (args.Next()) {
    if (args.Help(kHelp)) return false;
    if (args.Flag("--quiet")) o->quiet = true;
    else if (args.Flag("--list")) o->list = true;
    else if (args.Setting(&o->settings) || args.Value("--methods", &o->methods) ||
             args.Value("--seeds", &o->seeds, 1, 100000) ||
             args.Value("--generations", &o->generations, 1, 10000000) || args.Value("--jobs", &o->jobs, 1, 4096) ||
             args.Value("--shard", &o->shard) || args.Value("--only", &o->only) || args.Value("--out", &o->out) ||
             args.Value("--status", &o->status)) {
    } else if (args.Positional(&value)) {
      o->files.push_back(value);
    } else {
      *rc = args.Unknown();
      return false;
    }
  }
  if (args.Failed()) *rc = kExitBadInput;
  else if (!o->status.empty() && !o->files.empty()) *rc = args.Error("--status DIR takes no plan or experiment files");
  else if (o->status.empty() && o->files.empty()) *rc = args.Error("expected PLAN.json or EXP.json files (see --help)");
  else if (!o->shard.empty() && !o->only.empty()) *rc = args.Error("--shard and --only exclude each other");
  return *rc == kExitOk;
}

}  // namespace

int RunBatch(const Args& argv) {
  Options o;
  int rc = kExitOk;
  if (!ParseArgs(argv, &o, &rc)) return rc;
  if (!o.status.empty()) return Status(o.status);

  exp::StudyPlan plan;
  if (!BuildPlan(o, &plan) || !ApplyOverrides(o, &plan)) return kExitBadInput;
  std::vector<exp::BatchRun> runs = exp::ExpandPlan(plan);
  std::vector<int> generations, selected;
  std::vector<double> costs;
  std::string tag;
  if (!SelectRuns(o, static_cast<int>(runs.size()), &selected, &tag)) return kExitBadInput;
  if (o.list) return ListRuns(runs, selected);
  if (!CheckBatchExperiments(plan, runs, &generations, &costs)) return kExitBadInput;

  BatchOptions opts;
  opts.outDir = o.out.empty() ? "runs/" + exp::FileStem(o.files.front()) : o.out;
  opts.jobs = o.jobs > 0 ? o.jobs : DefaultJobs();
  opts.quiet = o.quiet;
  opts.label = plan.name;
  opts.costs = costs;
  if (!WriteBatchFile(opts.outDir, base::DumpJson(exp::BatchJson(plan, runs, generations)), tag)) return kExitFailure;
  BatchOutcome out = ExecuteBatch(runs, generations, selected, opts);
  if (!out.failed.empty())
    PrintError("batch", std::to_string(out.failed.size()) + " run(s) failed: " + exp::FormatIndexList(out.failed) +
                            " (run the same command again to retry)");
  if (!o.quiet)
    std::printf("%s: %zu of %zu runs selected: %d run now, %d already finished, %zu failed -> %s (%s)\n",
                plan.name.c_str(), selected.size(), runs.size(), out.ran, out.skipped, out.failed.size(),
                opts.outDir.c_str(), FormatDuration(out.seconds).c_str());
  return out.failed.empty() ? kExitOk : kExitFailure;
}

}  // namespace kgp::cli
