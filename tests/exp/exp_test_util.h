// Helpers shared by the tests that load asset experiments and run them (tests/exp, and the
// golden runs of the GP methods in tests/gp).
#ifndef KGP_TESTS_EXP_EXP_TEST_UTIL_H
#define KGP_TESTS_EXP_EXP_TEST_UTIL_H

#include <catch2/catch.hpp>

#include <memory>
#include <string>
#include <vector>

#include "core/base/diagnostic.h"
#include "core/base/hash.h"
#include "core/base/json.h"
#include "core/exp/experiment.h"
#include "core/exp/run.h"
#include "tests/sim/sim_test_util.h"

namespace kgp::exp::testing {

/// A FileReader over the source tree: `path` is relative to the repository root.
inline bool ReadFromRepo(const std::string& path, std::string* text, std::string* error) {
  *text = sim::testing::ReadText(sim::testing::SourcePath(path));
  if (text->empty()) *error = "cannot open '" + path + "'";
  return !text->empty();
}

/// assets/experiments/<name>.json with the --set style `settings` applied; REQUIREs that it loads.
inline ExperimentDef LoadAsset(const std::string& name, const std::vector<std::string>& settings = {}) {
  std::string file = "assets/experiments/" + name + ".json", text, error;
  REQUIRE(ReadFromRepo(file, &text, &error));
  ExperimentDef def;
  base::Diagnostics ds;
  REQUIRE(LoadExperiment(text, file, ReadFromRepo, settings, &def, &ds));
  return def;
}

/// A run of `def` from its start to its last generation; REQUIREs that it can be created.
inline std::unique_ptr<Run> RunToEnd(const ExperimentDef& def) {
  base::Diagnostics ds;
  std::unique_ptr<Run> run = Run::Create(def, &ds);
  REQUIRE(run);
  run->Start();
  while (!run->Finished()) run->RunGeneration();
  return run;
}

/// The golden-hash recipe of a finished run: its statistics, its champion's controller and its
/// final world. Must be the same in the native and the WebAssembly test binaries.
inline std::string RunHash(Run& run) {
  base::Hasher h;
  h.Add(run.StatsCsv());
  h.Add(run.BestController().dump());
  h.Add(run.World().StateHash());
  return h.HexDigest();
}

/// RunHash of a whole run of `def`.
inline std::string StatsHash(const ExperimentDef& def) { return RunHash(*RunToEnd(def)); }

/// Checks that a run of `def` resumed from the snapshot taken after generation `generation`
/// (through its JSON text) ends exactly like the uninterrupted run.
inline void CheckResumedRunMatches(const ExperimentDef& def, int generation) {
  base::Diagnostics ds;
  std::unique_ptr<Run> whole = Run::Create(def, &ds);
  REQUIRE(whole);
  whole->Start();
  base::Json snapshot;
  while (!whole->Finished()) {
    whole->RunGeneration();
    if (whole->Generation() == generation) snapshot = base::Json::parse(whole->Snapshot().dump());
  }
  std::unique_ptr<Run> resumed = Run::Create(def, &ds);
  REQUIRE(resumed);
  REQUIRE(resumed->Resume(snapshot, &ds));
  while (!resumed->Finished()) resumed->RunGeneration();
  CHECK(resumed->StatsCsv() == whole->StatsCsv());
  CHECK(resumed->BestController() == whole->BestController());
  CHECK(resumed->Snapshot() == whole->Snapshot());
}

}  // namespace kgp::exp::testing

#endif
