#include "native/cli/run_folder.h"

#include <cstdio>

#include "native/cli/cli_common.h"
#include "native/cli/file_output.h"

namespace kgp::cli {

std::string SnapshotName(int generation) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "gen-%06d.json", generation);
  return buf;
}

bool WriteJsonFile(std::string_view command, const std::string& path, const base::Json& j) {
  std::string error;
  if (WriteFileAtomic(path, base::DumpJson(j), &error)) return true;
  PrintError(command, error);
  return false;
}

LoadedRun LoadRunQuietly(const std::string& file, const std::vector<std::string>& settings) {
  LoadedRun loaded;
  if (!ReadFile(file, &loaded.text, &loaded.readError)) return loaded;
  if (exp::LoadExperiment(loaded.text, file, ReadFileForCore, settings, &loaded.def, &loaded.diagnostics))
    loaded.run = exp::Run::Create(loaded.def, &loaded.diagnostics);
  return loaded;
}

void PrintLoadProblems(std::string_view command, const std::string& file, const LoadedRun& loaded,
                       std::set<std::string>* shown) {
  if (!loaded.readError.empty()) PrintError(command, loaded.readError);
  const std::string& script = loaded.def.task.fitnessFile;
  for (base::Diagnostic d : loaded.diagnostics) {
    std::string line;
    if (!script.empty() && d.file == script) {  // quote the script, not the experiment file
      d.file.clear();
      line = base::FormatDiagnostic(script, d, loaded.def.task.source);
    } else {
      line = base::FormatDiagnostic(file, d, loaded.text);
    }
    if (shown && !shown->insert(line).second) continue;
    std::fprintf(stderr, "%s\n", line.c_str());
  }
}

std::unique_ptr<exp::Run> LoadRun(std::string_view command, const std::string& file,
                                  const std::vector<std::string>& settings) {
  LoadedRun loaded = LoadRunQuietly(file, settings);
  if (!loaded.run) PrintLoadProblems(command, file, loaded);
  return std::move(loaded.run);
}

bool MakeRunFolder(std::string_view command, const std::string& dir) {
  std::string error;
  if (!MakeDirectories(dir + "/snapshots", &error)) {
    PrintError(command, error);
    return false;
  }
  RemoveRunTemporaries(dir);  // a run killed while writing its first file
  return true;
}

void RemoveRunTemporaries(const std::string& dir) {
  RemoveTemporaryFiles(dir);
  RemoveTemporaryFiles(dir + "/snapshots");
}

bool WriteExperimentFile(std::string_view command, const exp::Run& run, const std::string& dir) {
  return WriteJsonFile(command, dir + "/experiment.json", exp::ResolvedExperimentJson(run.Experiment()));
}

bool WriteRunOutputs(std::string_view command, const exp::Run& run, const std::string& dir) {
  std::string error;
  if (!WriteFileAtomic(dir + "/stats.csv", run.StatsCsv(), &error)) {
    PrintError(command, error);
    return false;
  }
  return WriteJsonFile(command, dir + "/stats.json", run.StatsJson()) &&
         WriteJsonFile(command, dir + "/best.json", run.BestController());
}

bool IsSnapshotName(const std::string& name) {
  int generation = -1;
  char tail = 0;
  return std::sscanf(name.c_str(), "gen-%d.json%c", &generation, &tail) == 1 && generation >= 0 &&
         name == SnapshotName(generation);
}

// The newest snapshot's file name ("" if there is none). Names sort by generation.
std::string NewestSnapshot(const std::string& dir) {
  std::string newest;
  for (const std::string& name : ListDirectory(dir + "/snapshots"))
    if (IsSnapshotName(name)) newest = name;
  return newest;
}

bool ResumeFromLastSnapshot(std::string_view command, exp::Run* run, const std::string& dir) {
  RemoveRunTemporaries(dir);
  const std::string newest = NewestSnapshot(dir);
  if (newest.empty()) {
    run->Start();  // interrupted before the first snapshot: start over
    return true;
  }
  std::string path = dir + "/snapshots/" + newest, text;
  base::Json snapshot;
  base::Diagnostics ds;
  if (!ReadInput(command, path, &text)) return false;
  if (!base::ParseJson(text, &snapshot, &ds) || !run->Resume(snapshot, &ds)) {
    PrintDiagnostics(path, ds, text);
    return false;
  }
  return true;
}

int EvolveInFolder(std::string_view command, exp::Run* run, const std::string& dir,
                   const std::function<void(const exp::Stats&)>& onGeneration) {
  const int every = run->Experiment().snapshotEvery;
  bool outputsWritten = false;  // by the last generation
  while (!run->Finished()) {
    const exp::Stats& s = run->RunGeneration();
    if (onGeneration) onGeneration(s);
    outputsWritten = every > 0 && run->Generation() % every == 0;
    if (outputsWritten &&
        (!WriteJsonFile(command, dir + "/snapshots/" + SnapshotName(run->Generation()), run->Snapshot()) ||
         !WriteRunOutputs(command, *run, dir)))
      return kExitFailure;
  }
  return outputsWritten || WriteRunOutputs(command, *run, dir) ? kExitOk : kExitFailure;
}

}  // namespace kgp::cli
