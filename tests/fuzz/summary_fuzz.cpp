// libFuzzer target over a report's summary.json (exp::ParseReportSummary, as the viewer reads
// it to browse a study). Besides crashes, hangs and sanitizer reports it catches broken
// invariants (each traps):
//   - a rejected file says where (a line, or a JSON path unless the document is not an object)
//     and why;
//   - what parses is written (ReportSummaryJson) as a file that reads back to the same file,
//     with bands the viewer can plot (fuzz_common.h CheckSummaryReadsBack).
// Built by the optional summary_fuzz target (clang, -DKGP_BUILD_FUZZERS=ON); the normal build
// replays the seed corpus through the same function (summary_fuzz_replay, a ctest test).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/exp/report.h"
#include "tests/fuzz/fuzz_common.h"
#include "tests/fuzz/json_mutator.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = kgp::fuzz::InputText(data, size);
  kgp::exp::Report report;
  std::string version;
  kgp::base::Diagnostics ds;
  if (!kgp::exp::ParseReportSummary(text, &report, &version, &ds)) {
    // A document that is not an object is refused as a whole: its JSON pointer is "".
    kgp::base::Json doc;
    kgp::fuzz::Require(kgp::fuzz::Located(ds) || (kgp::base::ParseJson(text, &doc, &ds) && !doc.is_object()));
    return 0;
  }
  kgp::fuzz::CheckSummaryReadsBack(report, version);
  return 0;
}
