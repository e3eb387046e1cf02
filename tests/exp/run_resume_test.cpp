// Run::Resume on malformed snapshots: every failure is located, changes nothing, and the run
// then continues exactly like one that was never given the bad snapshot.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/base/json.h"
#include "core/exp/run.h"
#include "tests/exp/small_run.h"

using namespace kgp;
using exp::testing::LoadSmallExperiment;
using exp::testing::RunFingerprint;
using exp::testing::SmallMethods;

namespace {

std::unique_ptr<exp::Run> SmallRun(const std::string& method, const std::vector<std::string>& settings = {}) {
  exp::ExperimentDef def;
  base::Diagnostics ds;
  REQUIRE(LoadSmallExperiment(method, settings, &def, &ds));
  std::unique_ptr<exp::Run> run = exp::Run::Create(def, &ds);
  REQUIRE(run);
  run->Start();
  return run;
}

// A snapshot after `generations` generations, through its text as a snapshot file carries it.
base::Json SnapshotAfter(exp::Run& run, int generations) {
  while (run.Generation() < generations) run.RunGeneration();
  base::Json snapshot;
  base::Diagnostics ds;
  REQUIRE(base::ParseJson(base::DumpJson(run.Snapshot()), &snapshot, &ds));
  return snapshot;
}

struct Mutation {
  std::string what;
  base::Json doc;
};

// `root` with the value at `path` replaced by `value` (or removed, when `value` is discarded).
Mutation Edit(const base::Json& root, const std::string& path, const std::string& what, const base::Json* value) {
  Mutation m{path + ": " + what, root};
  base::Json::json_pointer at(path);
  if (value) {
    m.doc[at] = *value;
  } else {
    m.doc[at.parent_pointer()].erase(at.back());
  }
  return m;
}

// Every way of breaking one value of `root`: each value replaced by one of every other JSON type
// (an integer also by a fraction), each array cut short and lengthened, each key of each object
// removed, and an unknown key added to each object.
void AddMutations(const base::Json& root, const base::Json& node, const std::string& path, std::vector<Mutation>* out) {
  const base::Json others[] = {5, nullptr, true, base::Json::array(), base::Json::object(), "text"};
  for (const base::Json& other : others)
    if (other.type() != node.type() && !(other.is_number() && node.is_number()))
      out->push_back(Edit(root, path, "replaced by " + other.dump(), &other));
  const base::Json fraction = 0.5;
  if (node.is_number_integer()) out->push_back(Edit(root, path, "replaced by 0.5", &fraction));
  if (node.is_array() && !node.empty()) {
    base::Json shorter = node, longer = node;
    shorter.erase(shorter.size() - 1);
    longer.push_back(node.back());
    out->push_back(Edit(root, path, "cut short", &shorter));
    out->push_back(Edit(root, path, "lengthened", &longer));
    for (std::size_t i = 0; i < node.size(); ++i) AddMutations(root, node[i], base::JoinPath(path, i), out);
  }
  if (node.is_object()) {
    base::Json extended = node;
    extended["unknown_key"] = 1;
    out->push_back(Edit(root, path, "with an unknown key", &extended));
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string child = base::JoinPath(path, it.key());
      out->push_back(Edit(root, child, "removed", nullptr));
      AddMutations(root, it.value(), child, out);
    }
  }
}

// Resume must fail with located errors and leave `run` (whose RunFingerprint is `before`) as it was.
void CheckRejected(exp::Run& run, const std::string& before, const base::Json& snapshot, const std::string& what) {
  base::Diagnostics ds;
  INFO(what);
  CHECK_FALSE(run.Resume(snapshot, &ds));
  REQUIRE_FALSE(ds.empty());
  CHECK_FALSE(ds[0].path.empty());
  CHECK_FALSE(ds[0].message.empty());
  CHECK(RunFingerprint(run) == before);
}

// The first error of resuming a fresh run of `method` from `snapshot`, as "path: message".
std::string ResumeError(const std::string& method, const base::Json& snapshot) {
  std::unique_ptr<exp::Run> run = SmallRun(method);
  const std::string before = RunFingerprint(*run);
  base::Diagnostics ds;
  if (run->Resume(snapshot, &ds)) return "(resumed)";
  CHECK(RunFingerprint(*run) == before);
  return ds.empty() ? "(no error)" : ds[0].path + ": " + ds[0].message;
}

void FinishBoth(exp::Run& a, exp::Run& b) {
  while (!a.Finished()) a.RunGeneration();
  while (!b.Finished()) b.RunGeneration();
  CHECK(a.StatsCsv() == b.StatsCsv());
  CHECK(a.BestController() == b.BestController());
  CHECK(a.Snapshot() == b.Snapshot());
  CHECK(a.World().StateHash() == b.World().StateHash());
}

}  // namespace

TEST_CASE("a resume from any malformed snapshot fails with a located error and changes nothing", "[exp][snapshot]") {
  std::unique_ptr<exp::Run> source = SmallRun("tree");
  const base::Json snapshot = SnapshotAfter(*source, 2);
  // The subject is in the middle of a generation: a failed resume must not drop that either.
  std::unique_ptr<exp::Run> subject = SmallRun("tree"), twin = SmallRun("tree");
  for (exp::Run* run : {subject.get(), twin.get()}) {
    run->RunGeneration();
    run->RunSteps(7);
  }
  std::vector<Mutation> mutations;
  AddMutations(snapshot, snapshot, "", &mutations);
  REQUIRE(mutations.size() > 1000);
  const std::string before = RunFingerprint(*subject);
  for (const Mutation& m : mutations) CheckRejected(*subject, before, m.doc, m.what);
  FinishBoth(*subject, *twin);
}

// The methods' own saved state (core/gp) has optional parts: linear GP's registers, MA's
// rates, ARL's pending children and functions' "used" flags. Leaving one out, or a function no
// program calls, is a valid snapshot; every other broken value must be refused.
bool MayResume(const std::string& what) {
  auto endsWith = [&](const std::string& tail) {
    return what.size() >= tail.size() && what.compare(what.size() - tail.size(), tail.size(), tail) == 0;
  };
  for (const char* key : {"/registers", "/rates", "/children", "/used"})
    if (endsWith(std::string(key) + ": removed")) return true;
  return endsWith("/children: cut short") || endsWith("/functions: cut short");
}

TEST_CASE("a resume from a malformed method state fails cleanly for the methods with state of their own",
          "[exp][snapshot]") {
  const std::vector<std::pair<std::string, std::vector<std::string>>> configs = {
      {"linear", {"method.memory=true"}}, {"ma", {"method.adaptive_rates=true"}}, {"arl", {}}};
  for (const auto& [method, settings] : configs) {
    INFO(method);
    std::unique_ptr<exp::Run> source = SmallRun(method, settings);
    const base::Json snapshot = SnapshotAfter(*source, 3);
    std::vector<Mutation> mutations;
    AddMutations(snapshot, snapshot["evolution"]["method"], "/evolution/method", &mutations);
    std::unique_ptr<exp::Run> subject = SmallRun(method, settings);
    std::string before = RunFingerprint(*subject);
    for (const Mutation& m : mutations) {
      base::Diagnostics ds;
      if (!MayResume(m.what)) {
        CheckRejected(*subject, before, m.doc, m.what);
      } else if (subject->Resume(m.doc, &ds)) {
        subject = SmallRun(method, settings);
        before = RunFingerprint(*subject);
      }
    }
  }
}

TEST_CASE("a truncated snapshot text is rejected and changes nothing", "[exp][snapshot]") {
  std::unique_ptr<exp::Run> source = SmallRun("linear");
  const std::string text = base::DumpJson(SnapshotAfter(*source, 1));
  std::unique_ptr<exp::Run> subject = SmallRun("linear"), twin = SmallRun("linear");
  const std::string before = RunFingerprint(*subject);
  for (std::size_t cut = 1; cut + 2 < text.size(); cut += text.size() / 97) {
    base::Json snapshot;
    base::Diagnostics ds;
    INFO("cut at " << cut);
    CHECK_FALSE((base::ParseJson(text.substr(0, cut), &snapshot, &ds) && subject->Resume(snapshot, &ds)));
    REQUIRE_FALSE(ds.empty());
    CHECK(ds[0].line > 0);
  }
  CHECK(RunFingerprint(*subject) == before);
  FinishBoth(*subject, *twin);
}

TEST_CASE("a snapshot's kgp field must be the string snapshot/1", "[exp][snapshot]") {
  std::unique_ptr<exp::Run> source = SmallRun("tree");
  base::Json snapshot = SnapshotAfter(*source, 1);
  for (const char* kind : {"5", "null", "true", "[]", "{}", "0.5"}) {
    snapshot["kgp"] = base::Json::parse(kind);
    CHECK(ResumeError("tree", snapshot).rfind("/kgp: expected a string, found ", 0) == 0);
  }
  snapshot["kgp"] = "experiment/1";
  CHECK(ResumeError("tree", snapshot) == "/kgp: expected \"snapshot/1\", found \"experiment/1\"");
}

TEST_CASE("a saved population of the wrong size is a located error for every method", "[exp][snapshot]") {
  for (const std::string& method : SmallMethods()) {
    INFO(method);
    std::unique_ptr<exp::Run> source = SmallRun(method);
    const base::Json snapshot = SnapshotAfter(*source, 1);
    base::Json shorter = snapshot, longer = snapshot;
    base::Json& texts = shorter["evolution"]["method"]["population"];
    texts.erase(texts.begin() + 4, texts.end());
    for (const base::Json& text : snapshot["evolution"]["method"]["population"])
      longer["evolution"]["method"]["population"].push_back(text);
    CHECK(ResumeError(method, shorter) ==
          "/evolution/method/population: expected 8 program texts (evolution.population), found 4");
    CHECK(ResumeError(method, longer) ==
          "/evolution/method/population: expected 8 program texts (evolution.population), found 16");
    base::Json records = snapshot;
    records["evolution"]["records"]["counts"].erase(0);
    CHECK(ResumeError(method, records) == "/evolution/records/counts: expected 8 evaluation counts (one per "
                                          "individual: evolution.population), found an array of 7");
    // The untouched snapshot resumes, and the run goes on like the one that wrote it.
    std::unique_ptr<exp::Run> resumed = SmallRun(method);
    base::Diagnostics ds;
    REQUIRE(resumed->Resume(snapshot, &ds));
    FinishBoth(*resumed, *source);
  }
}

TEST_CASE("a linear population with memory has one register row per individual", "[exp][snapshot]") {
  std::unique_ptr<exp::Run> source = SmallRun("linear", {"method.memory=true"});
  base::Json snapshot = SnapshotAfter(*source, 1);
  snapshot["evolution"]["method"]["registers"].erase(0);
  std::unique_ptr<exp::Run> run = SmallRun("linear", {"method.memory=true"});
  const std::string before = RunFingerprint(*run);
  base::Diagnostics ds;
  CHECK_FALSE(run->Resume(snapshot, &ds));
  REQUIRE_FALSE(ds.empty());
  CHECK(ds[0].path == "/evolution/method/registers");
  CHECK(RunFingerprint(*run) == before);
}

TEST_CASE("integers in snapshots are range-checked, never wrapped", "[exp][snapshot]") {
  std::unique_ptr<exp::Run> source = SmallRun("tree");
  const base::Json snapshot = SnapshotAfter(*source, 1);
  const std::uint64_t wraps = (std::uint64_t{1} << 32) + 1;  // get<int>() would read 1
  auto with = [&](const char* path, const base::Json& value) {
    base::Json j = snapshot;
    j[base::Json::json_pointer(path)] = value;
    return ResumeError("tree", j);
  };
  CHECK(with("/evolution/records/counts/0", wraps) ==
        "/evolution/records/counts/0: value 4294967297 is out of range [0, 1073741824]");
  CHECK(with("/evolution/world/robots/0/ir/0", wraps) ==
        "/evolution/world/robots/0/ir/0: value 4294967297 is out of range [0, 1023]");
  CHECK(with("/generation", wraps) == "/generation: value 4294967297 is out of range [0, 2147483647]");
  CHECK(with("/history/0/collisions", 1e300) == "/history/0/collisions: value 1e+300 is out of range [0, 9007199254740992]");
  CHECK(with("/history/0/collisions", 2.5) == "/history/0/collisions: expected an integer, found a fraction");
  CHECK(with("/evolution/world/robots/1/pose", base::Json::array({1, 2})) ==
        "/evolution/world/robots/1/pose: expected an array of 3 numbers, found an array of 2");
  CHECK(with("/evolution/world/robots/0/pose/0", 1e300) ==
        "/evolution/world/robots/0/pose/0: value 1e+300 is out of range [-1000000, 1000000]");
  CHECK(with("/evolution/generation", 0) ==
        "/evolution/generation: expected 1 (the generation of the enclosing document), found 0");
  CHECK(with("/evolution/controllers/0", base::Json::array({0.5})) ==
        "/evolution/controllers/0: expected the state of a braitenberg controller, found one it does not accept");
  CHECK(with("/evolution/selection_rng/1", "2") ==
        "/evolution/selection_rng: expected a generator state: [state, increment] as hex strings of 1 to 16 "
        "digits, the increment odd");
}

// A fitness that is never finite counts as the worst fitness, -DBL_MAX; the sums over a
// generation then overflow, and are clamped, so statistics and snapshots stay finite and resume.
TEST_CASE("runs whose fitness is never finite, or huge, snapshot and resume exactly", "[exp][snapshot]") {
  for (const char* script : {"sqrt(-1 - s0)", "1e308 + s0"}) {
    INFO(script);
    const std::vector<std::string> settings = {std::string("task.source=") + script};
    std::unique_ptr<exp::Run> whole = SmallRun("tree", settings);
    const base::Json snapshot = SnapshotAfter(*whole, 2);
    for (const exp::Stats& s : whole->History()) {
      CHECK(std::isfinite(s.avgFitness));
      CHECK(std::abs(s.bestFitness) == std::numeric_limits<double>::max());
    }
    CHECK(whole->StatsJson().dump().find("null") == std::string::npos);
    std::unique_ptr<exp::Run> resumed = SmallRun("tree", settings);
    base::Diagnostics ds;
    REQUIRE(resumed->Resume(snapshot, &ds));
    FinishBoth(*resumed, *whole);
  }
}
