// A small, fast experiment shared by the snapshot tests (tests/exp/snapshot_test.cpp) and the
// snapshot fuzz target (tests/fuzz/snapshot_fuzz.cpp): an inline world with a box and a second
// robot, so its snapshots hold box motion and a controller state; 8 individuals, 4 steps per
// evaluation. No Catch2 here: the fuzz target includes it too.
#ifndef KGP_TESTS_EXP_SMALL_RUN_H
#define KGP_TESTS_EXP_SMALL_RUN_H

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/base/diagnostic.h"
#include "core/base/hash.h"
#include "core/exp/experiment.h"
#include "core/exp/run.h"

namespace kgp::exp::testing {

inline constexpr const char* kSmallExperiment = R"json({
  "kgp": "experiment/1",
  "name": "small",
  "world": {"size": [500, 500],
            "objects": [{"type": "brick", "pos": [150, 150], "size": [80, 20], "angle": 30},
                        {"type": "box", "pos": [330, 300], "size": [40, 40]},
                        {"type": "cork", "pos": [120, 380]},
                        {"type": "lamp", "pos": [400, 100]}],
            "robots": [{"pos": [250, 250]}, {"pos": [380, 420], "heading": 90}]},
  "task": {"source": "abs(m1) + abs(m2) - abs(m1 - m2) - sum(s) / 100"},
  "evolution": {"population": 8, "tournament": 4, "steps_per_eval": 4, "generations": 4, "snapshot_every": 1},
  "seed": 7
})json";

/// The five methods, in the registry's order.
inline const std::vector<std::string>& SmallMethods() {
  static const std::vector<std::string> methods = {"tree", "linear", "adf", "ma", "arl"};
  return methods;
}

/// kSmallExperiment run by `method`, with --set style `settings`; false with errors otherwise.
inline bool LoadSmallExperiment(const std::string& method, const std::vector<std::string>& settings,
                                ExperimentDef* def, base::Diagnostics* errors) {
  std::vector<std::string> all = settings;
  all.push_back("method.name=" + method);
  auto noFiles = [](const std::string& path, std::string*, std::string* error) {
    *error = "no file '" + path + "' here";
    return false;
  };
  return LoadExperiment(kSmallExperiment, "small.json", noFiles, all, def, errors);
}

/// What a failed Resume must leave alone: the snapshot of the run, its world's state, how far
/// the current generation is and the history.
inline std::string RunFingerprint(Run& run) {
  base::Hasher h;
  h.Add(run.Snapshot().dump());
  h.Add(run.World().StateHash());
  h.Add(run.GenerationProgress());
  h.Add(run.StatsCsv());
  return h.HexDigest();
}

}  // namespace kgp::exp::testing

#endif
