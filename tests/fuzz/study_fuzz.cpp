// libFuzzer target over study/1 plans (exp::ParseStudyPlan and ExpandPlan, as kgp batch reads
// them) and over batch.json (exp::ParseBatchJson and ParseBatchSource, as kgp batch --status and
// kgp report read it): any bytes are tried as both. Besides crashes, hangs and sanitizer reports
// it catches broken invariants (each traps):
//   - a rejected plan or batch.json says where and why;
//   - an accepted plan validates (ValidatePlan) and expands into runs numbered 0, 1, ... with
//     distinct folders and seeds below 2^53 that depend only on the task and seed index;
//   - the batch.json written for them reads back with the same folders, name, seeds and
//     settings, and every shard count partitions the runs.
// Built by the optional study_fuzz target (clang, -DKGP_BUILD_FUZZERS=ON); the normal build
// replays the seed corpus through the same function (study_fuzz_replay, a ctest test).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "core/exp/batch.h"
#include "core/exp/report.h"
#include "tests/fuzz/fuzz_common.h"
#include "tests/fuzz/json_mutator.h"

namespace {

using kgp::base::Diagnostics;
using kgp::exp::BatchRun;
using kgp::exp::StudyPlan;
using kgp::fuzz::Located;
using kgp::fuzz::Require;

// The same bytes as a batch folder's batch.json.
void ReadAsBatchJson(std::string_view text) {
  kgp::base::Json doc;
  Diagnostics ds;
  if (!kgp::base::ParseJson(text, &doc, &ds)) return;
  std::vector<kgp::exp::BatchEntry> entries;
  kgp::exp::ReportSource source;
  // Read in kgp report's order: the run list first, then the plan's name, seeds and settings.
  if (!kgp::exp::ParseBatchJson(doc, &entries, &ds) || !kgp::exp::ParseBatchSource(doc, &source, &ds))
    Require(Located(ds));
}

void CheckRuns(const StudyPlan& plan, const std::vector<BatchRun>& runs) {
  std::set<std::string> folders;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const BatchRun& r = runs[i];
    Require(r.index == static_cast<int>(i));
    Require(folders.insert(r.folder).second);
    Require(r.seedIndex >= 0 && r.seedIndex < plan.seeds);
    Require(r.seed < (std::uint64_t{1} << 53));
    Require(r.seed == kgp::exp::RunSeed(plan.seed, r.seedGroup, r.seedIndex));
    Require(!r.settings.empty() && r.settings.back() == "seed=" + std::to_string(r.seed));
  }
}

// batch.json as kgp batch writes it reads back (kgp batch --status, kgp report).
void CheckBatchJson(const StudyPlan& plan, const std::vector<BatchRun>& runs) {
  const std::vector<int> generations(runs.size(), 3);
  kgp::base::Json doc;
  Diagnostics ds;
  Require(kgp::base::ParseJson(kgp::base::DumpJson(kgp::exp::BatchJson(plan, runs, generations)), &doc, &ds));
  std::vector<kgp::exp::BatchEntry> entries;
  Require(kgp::exp::ParseBatchJson(doc, &entries, &ds));
  Require(entries.size() == runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i)
    Require(entries[i].folder == runs[i].folder && entries[i].generations == generations[i]);
  kgp::exp::ReportSource source;
  Require(kgp::exp::ParseBatchSource(doc, &source, &ds));
  Require(source.planName == plan.name && source.seeds == plan.seeds && source.settings == plan.settings);
}

void CheckShards(int total) {
  for (int count : {1, 2, 7}) {
    std::vector<int> all;
    for (int index = 1; index <= count; ++index)
      for (int i : kgp::exp::ShardIndices(total, {index, count})) all.push_back(i);
    std::vector<int> parsed;
    std::string error;
    Require(static_cast<int>(all.size()) == total);
    Require(total == 0 || kgp::exp::ParseIndexList(kgp::exp::FormatIndexList(all), total, &parsed, &error));
    Require(static_cast<int>(parsed.size()) == total);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = kgp::fuzz::InputText(data, size);
  ReadAsBatchJson(text);
  StudyPlan plan;
  Diagnostics ds;
  if (!kgp::exp::ParseStudyPlan(text, "studies/fuzz.json", &plan, &ds)) {
    Require(Located(ds));
    return 0;
  }
  Require(kgp::exp::ValidatePlan(plan, &ds));
  const std::vector<BatchRun> runs = kgp::exp::ExpandPlan(plan);
  Require(!runs.empty());
  CheckRuns(plan, runs);
  // batch.json of the first runs only: a plan may expand to 100,000, whose round trip takes
  // seconds under the sanitizers (and a few milliseconds natively).
  CheckBatchJson(plan, std::vector<BatchRun>(runs.begin(), runs.begin() + std::min<std::size_t>(runs.size(), 2000)));
  CheckShards(static_cast<int>(runs.size()));
  return 0;
}
