#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "core/base/rng.h"
#include "core/exp/experiment.h"
#include "core/exp/run.h"
#include "tests/sim/sim_test_util.h"

using namespace kgp;

namespace {

bool ReadFromRepo(const std::string& path, std::string* text, std::string* error) {
  *text = sim::testing::ReadText(sim::testing::SourcePath(path));
  if (text->empty()) *error = "cannot open '" + path + "'";
  return !text->empty();
}

exp::ExperimentDef SmallExperiment(const std::string& name, const std::string& method) {
  std::string file = "assets/experiments/" + name + ".json", text, error;
  REQUIRE(ReadFromRepo(file, &text, &error));
  exp::ExperimentDef def;
  base::Diagnostics ds;
  REQUIRE(exp::LoadExperiment(text, file, ReadFromRepo,
                              {"evolution.population=20", "evolution.generations=4", "evolution.steps_per_eval=3",
                               "method.name=" + method},
                              &def, &ds));
  return def;
}

std::unique_ptr<exp::Run> Started(const exp::ExperimentDef& def) {
  base::Diagnostics ds;
  std::unique_ptr<exp::Run> run = exp::Run::Create(def, &ds);
  REQUIRE(run);
  run->Start();
  return run;
}

std::string ByGenerations(const exp::ExperimentDef& def) {
  std::unique_ptr<exp::Run> run = Started(def);
  while (!run->Finished()) run->RunGeneration();
  return run->StatsCsv() + run->BestController().dump() + std::to_string(run->World().StateHash());
}

// Slices of pseudo-random lengths 1..maxSlice.
std::string BySlices(const exp::ExperimentDef& def, std::uint32_t maxSlice, std::uint64_t seed) {
  std::unique_ptr<exp::Run> run = Started(def);
  base::Rng rng = base::MakeRng(seed, "slices");
  int generations = 0;
  while (!run->Finished()) {
    int taken = 0;
    int budget = 1 + static_cast<int>(base::UniformInt(rng, maxSlice));
    bool finished = run->RunSteps(budget, &taken);
    CHECK(taken >= 0);
    CHECK(taken <= budget);
    if (!finished) CHECK(taken == budget);
    if (finished) ++generations;
    CHECK(run->GenerationProgress() >= 0);
    CHECK(run->GenerationProgress() <= 1);
  }
  CHECK(generations == def.generations);
  CHECK(static_cast<int>(run->History().size()) == def.generations);
  return run->StatsCsv() + run->BestController().dump() + std::to_string(run->World().StateHash());
}

}  // namespace

TEST_CASE("stepping a run in arbitrary slices equals running it by generations", "[exp]") {
  for (const char* method : {"tree", "linear"}) {
    exp::ExperimentDef def = SmallExperiment("obstacle_tree", method);
    std::string whole = ByGenerations(def);
    CHECK(BySlices(def, 1, 1) == whole);
    CHECK(BySlices(def, 7, 2) == whole);
    CHECK(BySlices(def, 200, 3) == whole);
  }
}

TEST_CASE("RunGeneration finishes a generation begun by RunSteps", "[exp]") {
  exp::ExperimentDef def = SmallExperiment("wall_tree", "tree");
  std::string whole = ByGenerations(def);
  std::unique_ptr<exp::Run> run = Started(def);
  REQUIRE_FALSE(run->RunSteps(5));
  run->RunGeneration();
  CHECK(run->Generation() == 1);
  while (!run->Finished()) run->RunGeneration();
  CHECK(run->StatsCsv() + run->BestController().dump() + std::to_string(run->World().StateHash()) == whole);
}

TEST_CASE("replacing the fitness script changes the running evolution", "[exp]") {
  exp::ExperimentDef def = SmallExperiment("obstacle_tree", "tree");
  std::unique_ptr<exp::Run> run = Started(def);
  run->RunGeneration();
  base::Diagnostics ds;
  CHECK_FALSE(run->SetFitnessSource("1 +", &ds));  // a compile error keeps the old script
  CHECK(base::HasErrors(ds));
  CHECK(run->Experiment().task.source == def.task.source);
  ds.clear();
  REQUIRE(run->SetFitnessSource("42", &ds));
  CHECK(run->Experiment().task.source == "42");
  run->RunGeneration();
  CHECK(run->History().back().bestFitness == 42);
  CHECK(run->History().back().avgFitness == 42);
}

TEST_CASE("the world can be edited between slices", "[exp]") {
  exp::ExperimentDef def = SmallExperiment("obstacle_tree", "tree");
  std::unique_ptr<exp::Run> run = Started(def);
  run->RunSteps(10);
  sim::ObjectDef brick;
  brick.pos = {200, 200};
  sim::ObjectId id = run->World().AddObject(brick);
  run->RunSteps(10);
  REQUIRE(run->World().MoveObject(id, {300, 300}, 45));
  run->RunSteps(10);
  REQUIRE(run->World().RemoveObject(id));
  while (!run->Finished()) run->RunSteps(50);
  CHECK(static_cast<int>(run->History().size()) == def.generations);
}
