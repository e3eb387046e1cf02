// libFuzzer target over snapshots: parse any bytes as JSON and resume a small run of each of the
// five methods from it (exp::Run::Resume, as `kgp run --resume` does), and of the two with
// state of their own beside the programs (linear GP's registers, MA's adaptive rates). Besides crashes, hangs
// and sanitizer reports it catches broken invariants (each traps):
//   - a failed parse or resume says where and why (a line, or a JSON path, and a message);
//   - a failed resume changes nothing: the run's snapshot, world, history and progress through
//     the current generation are as before;
//   - a resumed run writes a snapshot that resumes a fresh run to the same snapshot, and it can
//     run on for a generation.
// Built by the optional snapshot_fuzz target (clang, -DKGP_BUILD_FUZZERS=ON); the normal build
// replays the seed corpus through the same function (snapshot_fuzz_replay, a ctest test).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/json.h"
#include "core/exp/run.h"
#include "tests/exp/small_run.h"
#include "tests/fuzz/fuzz_common.h"

namespace {

using kgp::base::Diagnostics;
using kgp::base::Json;
using kgp::exp::Run;
using kgp::fuzz::Located;
using kgp::fuzz::Require;

struct Config {
  std::string method;
  std::vector<std::string> settings;
};

std::vector<Config> Configs() {
  std::vector<Config> configs;
  for (const std::string& method : kgp::exp::testing::SmallMethods()) configs.push_back({method, {}});
  configs.push_back({"linear", {"method.memory=true"}});
  configs.push_back({"ma", {"method.adaptive_rates=true"}});
  return configs;
}

// A run of the small experiment one generation and a few steps in (a failed resume must keep
// the generation in progress too).
std::unique_ptr<Run> MakeRun(const Config& config) {
  kgp::exp::ExperimentDef def;
  Diagnostics ds;
  Require(kgp::exp::testing::LoadSmallExperiment(config.method, config.settings, &def, &ds));
  std::unique_ptr<Run> run = Run::Create(def, &ds);
  Require(run != nullptr);
  run->Start();
  run->RunGeneration();
  run->RunSteps(5);
  return run;
}

struct Subject {
  Config config;
  std::unique_ptr<Run> run;
  std::string fingerprint;  // RunFingerprint of the untouched run
};

std::vector<Subject>& Subjects() {
  static std::vector<Subject> subjects = [] {
    std::vector<Subject> s;
    for (const Config& config : Configs()) {
      std::unique_ptr<Run> run = MakeRun(config);
      std::string fingerprint = kgp::exp::testing::RunFingerprint(*run);
      s.push_back({config, std::move(run), std::move(fingerprint)});
    }
    return s;
  }();
  return subjects;
}

// What a successful resume must allow: writing a snapshot that resumes again to itself, and
// running on.
void CheckResumed(Run& run, const Config& config) {
  Json again;
  Diagnostics ds;
  Require(kgp::base::ParseJson(kgp::base::DumpJson(run.Snapshot()), &again, &ds));
  std::unique_ptr<Run> fresh = MakeRun(config);
  Require(fresh->Resume(again, &ds));
  Require(fresh->Snapshot() == run.Snapshot());
  run.RunGeneration();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  Json snapshot;
  Diagnostics parseErrors;
  if (!kgp::base::ParseJson(text, &snapshot, &parseErrors)) {
    Require(Located(parseErrors));
    return 0;
  }
  for (Subject& s : Subjects()) {
    Diagnostics ds;
    if (!s.run->Resume(snapshot, &ds)) {
      Require(Located(ds));
      Require(kgp::exp::testing::RunFingerprint(*s.run) == s.fingerprint);
      continue;
    }
    CheckResumed(*s.run, s.config);
    s.run = MakeRun(s.config);  // the next input starts from the untouched run again
  }
  return 0;
}
