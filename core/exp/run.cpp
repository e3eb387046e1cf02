#include "core/exp/run.h"

#include <algorithm>

#include "core/base/assert.h"
#include "core/gp/registry.h"

namespace kgp::exp {
std::unique_ptr<Run> Run::Create(const ExperimentDef& def, base::Diagnostics* errors) {
  std::unique_ptr<Run> run(new Run());
  run->def_ = def;
  base::Diagnostics scriptErrors;
  if (!fitness::Compile(def.task.source, def.task.params, &run->fitness_, &scriptErrors)) {
    // Errors without a line are about the params the experiment overrides (the script itself
    // compiled): they are at /task/params.
    const bool inScript = std::any_of(scriptErrors.begin(), scriptErrors.end(),
                                      [](const base::Diagnostic& d) { return d.line > 0; });
    if (!inScript) {
      base::AddressTextErrors(scriptErrors, "/task/params", errors);
      return nullptr;
    }
    for (base::Diagnostic& d : scriptErrors) d.file = def.task.fitnessFile;
    if (def.task.fitnessFile.empty()) base::AddressTextErrors(scriptErrors, kTaskSourcePath, errors);  // inline
    else errors->insert(errors->end(), scriptErrors.begin(), scriptErrors.end());
    return nullptr;
  }
  run->method_ = gp::CreateMethod(def.method, def.methodParams, "/method", errors);
  if (!run->method_) return nullptr;
  run->def_.methodParams = run->method_->Params();  // every default filled in, for experiment.json
  run->world_ = std::make_unique<sim::World>(def.world, base::DeriveSeed(def.seed, "world"));
  std::vector<sim::Controller*> others;
  for (std::size_t i = 1; i < run->world_->RobotCount(); ++i) {
    run->others_.push_back(MakeOtherController(def.others));
    others.push_back(run->others_.back().get());
  }
  run->evolution_ = std::make_unique<exp::Evolution>(def.evolution, run->method_.get(), run->world_.get(),
                                                    &run->fitness_, def.task.cases, others, def.seed);
  return run;
}

void Run::Start() {
  evolution_->Initialize();
  history_.clear();
}

const exp::Stats& Run::RunGeneration() {
  history_.push_back(evolution_->RunGeneration());
  RecordBehaviour(&history_.back());
  return history_.back();
}

void Run::RecordBehaviour(exp::Stats* stats) {
  if (def_.task.behaviour == TaskKind::kNone || def_.classifyEvery <= 0) return;
  if ((stats->generation + 1) % def_.classifyEvery != 0) return;
  auto known = std::find_if(classified_.begin(), classified_.end(),
                            [&](const Classified& c) { return c.program == stats->bestProgram; });
  if (known == classified_.end()) {
    ChampionBehaviour behaviour;
    base::Diagnostics ignored;  // the champion's text comes from the method: always valid
    if (!ClassifyChampion(def_, stats->bestProgram, kClassifySteps, def_.seed, &behaviour, &ignored)) return;
    if (classified_.size() == kClassifiedKept) classified_.pop_back();
    known = classified_.insert(classified_.begin(), {stats->bestProgram, behaviour.type});
  }
  stats->behaviour = known->type;
}

bool Run::RunSteps(int maxSteps, int* stepsTaken) {
  exp::Stats stats;
  if (!evolution_->RunSteps(maxSteps, &stats, stepsTaken)) return false;
  RecordBehaviour(&stats);
  history_.push_back(std::move(stats));
  return true;
}

double Run::GenerationProgress() const {
  return static_cast<double>(evolution_->TournamentsDone()) / evolution_->TournamentsPerGeneration();
}

void Run::ExtendGenerations(int more) {
  KGP_ASSERT(more > 0);
  def_.generations = static_cast<int>(std::min<long long>(kMaxGenerations, static_cast<long long>(def_.generations) + more));
}

bool Run::SetFitnessSource(const std::string& source, base::Diagnostics* diagnostics) {
  fitness::Program program;
  if (!fitness::Compile(source, def_.task.params, &program, diagnostics)) return false;
  fitness_ = std::move(program);  // the evolution keeps pointing at fitness_
  def_.task.source = source;
  def_.task.fitnessFile.clear();
  return true;
}

std::string Run::StatsCsv() const {
  std::string csv = exp::StatsCsvHeader();
  for (const exp::Stats& s : history_) csv += exp::StatsCsvRow(s);
  return csv;
}

base::Json Run::StatsJson() const {
  base::Json rows = base::Json::array();
  for (const exp::Stats& s : history_) rows.push_back(exp::StatsToJson(s));
  return {{"kgp", "stats/1"}, {"experiment", def_.name}, {"method", def_.method}, {"rows", rows}};
}

base::Json Run::BestController() const {
  ControllerDef c;
  c.method = def_.method;
  c.params = method_->Params();
  c.motorDivisor = def_.evolution.motorDivisor;
  c.experiment = def_.name;
  if (!history_.empty()) {
    c.program = history_.back().bestProgram;
    c.generation = history_.back().generation;
    c.fitness = history_.back().bestFitness;
  }
  return ControllerToJson(c);
}

base::Json Run::Snapshot() const {
  base::Json history = base::Json::array();
  for (const exp::Stats& s : history_) history.push_back(exp::StatsToJson(s));
  return {{"kgp", kSnapshotKind}, {"generation", Generation()}, {"evolution", evolution_->SaveState()},
          {"history", history}};
}

namespace {

// "history": the statistics rows of generations 0 .. generation - 1, in order, into *rows.
void ReadHistory(base::ObjectReader* r, int generation, std::vector<exp::Stats>* rows) {
  const base::Json* history = r->Get("history");
  if (!history) return;
  if (!history->is_array()) {
    r->Error("history", "expected an array of statistics rows, found " + std::string(base::JsonTypeName(*history)));
    return;
  }
  if (history->size() != static_cast<std::size_t>(generation)) {
    r->Error("history",
             "holds " + std::to_string(history->size()) + " rows for generation " + std::to_string(generation));
    return;
  }
  for (std::size_t i = 0; i < history->size(); ++i) {
    exp::Stats s;
    const std::string path = base::JoinPath(r->PathOf("history"), i);
    if (!exp::StatsFromJson((*history)[i], path, &s, r->Errors())) continue;
    if (s.generation != static_cast<int>(i))
      r->Errors()->push_back(base::PathError(path + "/generation", "expected " + std::to_string(i) +
                                                                       " (rows are in order), found " +
                                                                       std::to_string(s.generation)));
    rows->push_back(std::move(s));
  }
}

// The snapshot's own keys: its kind, its generation and the history (into *rows); *evolution
// points at the evolution state. Changes nothing.
bool ReadSnapshot(const base::Json& snapshot, std::vector<exp::Stats>* rows, int* generation,
                  const base::Json** evolution, base::Diagnostics* errors) {
  const std::size_t before = errors->size();
  base::ObjectReader r(snapshot, "", errors);
  if (!r.Ok()) return false;
  for (const char* key : {"kgp", "generation", "evolution", "history"}) r.Require(key);
  std::string kind = kSnapshotKind;
  if (r.String("kgp", &kind) && kind != kSnapshotKind)
    r.Error("kgp", "expected \"" + std::string(kSnapshotKind) + "\", found \"" + kind + "\"");
  if (r.Int("generation", generation, 0) && r.Has("generation")) ReadHistory(&r, *generation, rows);
  else r.Get("history");  // not also reported as unknown
  *evolution = r.Get("evolution");
  r.Finish();
  return !base::HasErrorsSince(*errors, before);
}

}  // namespace

// All or nothing: the snapshot's own keys are read into temporaries, and Evolution::RestoreState
// (all or nothing itself: it restores the evolution, the method's population, the world and the
// controllers, or none of them) is the last step that can fail. Only then does the history change.
bool Run::Resume(const base::Json& snapshot, base::Diagnostics* errors) {
  std::vector<exp::Stats> rows;
  int generation = 0;
  const base::Json* evolution = nullptr;
  if (!ReadSnapshot(snapshot, &rows, &generation, &evolution, errors)) return false;
  if (!evolution_->RestoreState(*evolution, "/evolution", generation, errors)) return false;
  history_ = std::move(rows);
  return true;
}

}  // namespace kgp::exp
