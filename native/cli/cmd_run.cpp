// kgp run: evolve a controller from an experiment file and leave an analysable run folder.
#include <cstdio>

#include "core/exp/experiment.h"
#include "core/exp/run.h"
#include "core/fitness/fitness.h"
#include "native/cli/cli_common.h"
#include "native/cli/commands.h"
#include "native/cli/progress.h"
#include "native/cli/run_folder.h"

namespace kgp::cli {
namespace {

const char kHelp[] =
    "usage: kgp run EXP.json [--seed S] [--generations N] [--set key.path=value ...]\n"
    "               [--out DIR] [--quiet]\n"
    "       kgp run --resume DIR [--generations N] [--quiet]\n\n"
    "Evolves a controller on-line while the robot drives (the experiment's world, task and\n"
    "method) and writes a run folder:\n"
    "  DIR/experiment.json   the resolved, self-contained experiment (re-runs anywhere)\n"
    "  DIR/stats.csv         one row per generation: best/avg fitness, collisions, size, SC, EC,\n"
    "                        entropy and the per-method columns\n"
    "  DIR/stats.json        the same with each generation's best program\n"
    "  DIR/best.json         the last generation's best program (controller/1; see kgp eval)\n"
    "  DIR/snapshots/        population snapshots every evolution.snapshot_every generations\n"
    "The same experiment and seed give the same files, byte for byte.\n\n"
    "  --seed S            override the experiment's seed\n"
    "  --generations N     override evolution.generations\n"
    "  --set k.p=v         override any experiment value, e.g. --set evolution.population=50\n"
    "  --out DIR           run folder (default runs/<experiment file name>-seed<S>): new or\n"
    "                      empty (a folder holding a run continues with --resume)\n"
    "  --resume DIR        continue an interrupted run from its last snapshot; ends with the\n"
    "                      same files as an uninterrupted run\n"
    "  --quiet             no progress display\n";

struct Options {
  std::string experiment, out, resume;
  std::vector<std::string> settings;
  bool quiet = false;
};

std::string ProgressDetail(const exp::Stats& s) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "gen %d  best %.6g  avg %.6g  entropy %.2f  size %.1f", s.generation, s.bestFitness,
                s.avgFitness, s.entropy, s.avgSize);
  return buf;
}

// The first non-finite fitness value, as a warning naming where the script is: its file, or
// the experiment file's /task/source with the script's line quoted.
void ReportNonFinite(const exp::Run& run, const std::string& file, bool* reported) {
  if (*reported || run.NonFinite().count == 0) return;
  *reported = true;
  const exp::ExperimentDef& e = run.Experiment();
  base::Diagnostic d = run.NonFinite().first;
  d.severity = base::Severity::kWarning;
  d.message += " (counted as the worst fitness; reported once)";
  if (!e.task.fitnessFile.empty()) {
    PrintDiagnostics(e.task.fitnessFile, {d}, e.task.source);
    return;
  }
  base::Diagnostics addressed;
  base::AddressTextErrors({d}, exp::kTaskSourcePath, &addressed);
  std::fprintf(stderr, "%s%s\n", base::FormatDiagnostic(file, addressed[0]).c_str(),
               base::SourceExcerpt(e.task.source, d.line, d.column).c_str());
}

int Evolve(exp::Run* run, const std::string& file, const std::string& dir, bool quiet) {
  Progress progress(run->Experiment().generations, quiet);
  bool reported = run->NonFinite().count > 0;
  int rc = EvolveInFolder("run", run, dir, [&](const exp::Stats& s) {
    ReportNonFinite(*run, file, &reported);
    progress.Update(run->Generation(), ProgressDetail(s));
  });
  if (rc != kExitOk) return rc;
  progress.Finish();
  if (!quiet && !run->History().empty())
    std::printf("%s: %d generations, last best fitness %.6g -> %s/best.json\n", run->Experiment().name.c_str(),
                run->Generation(), run->History().back().bestFitness, dir.c_str());
  return kExitOk;
}

// A new run's folder: absent, empty, or left by a run that stopped before writing
// experiment.json (an empty snapshots/); never a folder holding a run or anything else.
bool CheckNewRunFolder(const std::string& dir) {
  if (PathExists(dir + "/experiment.json")) {
    PrintError("run", "'" + dir + "' already holds a run: continue it with --resume " + dir + " or choose --out");
    return false;
  }
  if (!PathExists(dir)) return true;
  std::vector<std::string> entries = ListDirectory(dir);
  bool leftover = entries.size() == 1 && entries[0] == "snapshots" && ListDirectory(dir + "/snapshots").empty();
  if (entries.empty() || leftover) return true;
  PrintError("run", "'" + dir + "' is not empty and holds no run (no experiment.json): choose another --out");
  return false;
}

// --seed and --generations become settings, after the --set ones.
bool ParseArgs(const Args& argv, Options* o, int* rc) {
  ArgReader args("run", argv);
  long long seed = -1, generations = -1;
  *rc = kExitOk;
  while (args.Next()) {
    if (args.Help(kHelp)) return false;
    if (args.Flag("--quiet")) o->quiet = true;
    else if (args.Setting(&o->settings) || args.Value("--seed", &seed, 0, (1LL << 53)) ||
             args.Value("--generations", &generations, 1, 10000000) || args.Value("--out", &o->out) ||
             args.Value("--resume", &o->resume)) {
    } else if (o->experiment.empty() && args.Positional(&o->experiment)) {
    } else {
      *rc = args.Unknown();
      return false;
    }
  }
  if (args.Failed()) *rc = kExitBadInput;
  else if (o->resume.empty() == o->experiment.empty()) *rc = args.Error("expected EXP.json or --resume DIR (see --help)");
  if (seed >= 0) o->settings.push_back("seed=" + std::to_string(seed));
  if (generations > 0) o->settings.push_back("evolution.generations=" + std::to_string(generations));
  return *rc == kExitOk;
}

}  // namespace

int RunRun(const Args& argv) {
  Options o;
  int rc = kExitOk;
  if (!ParseArgs(argv, &o, &rc)) return rc;
  const bool resuming = !o.resume.empty();
  std::string dir = resuming ? o.resume : o.out;
  std::string file = resuming ? o.resume + "/experiment.json" : o.experiment;
  std::unique_ptr<exp::Run> run = LoadRun("run", file, o.settings);
  if (!run) return kExitBadInput;
  if (dir.empty()) dir = "runs/" + exp::FileStem(o.experiment) + "-seed" + std::to_string(run->Experiment().seed);
  if (resuming) {
    if (!ResumeFromLastSnapshot("run", run.get(), dir)) return kExitBadInput;
  } else {
    if (!CheckNewRunFolder(dir)) return kExitBadInput;
    if (!MakeRunFolder("run", dir)) return kExitFailure;
    run->Start();
  }
  if (!WriteExperimentFile("run", *run, dir)) return kExitFailure;
  return Evolve(run.get(), file, dir, o.quiet);
}

}  // namespace kgp::cli
