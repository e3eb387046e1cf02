// libFuzzer target over world/1 files (sim::ParseWorld: kgp sim, experiment files, the viewer's
// share links): parse any bytes as a file (unknown keys are errors) and as a share link
// (unknown keys are warnings), then simulate what loads. Besides crashes, hangs and sanitizer
// reports it catches broken invariants (each traps):
//   - a rejected world says where and why;
//   - a world accepted as a file is accepted as a share link too;
//   - an accepted world is written (SerializeWorld) as a file that loads to the same world;
//   - it simulates: finite poses, sensors in range, the same steps from the same seed, and a
//     world restored from its saved state continues bit for bit (fuzz_common.h).
// Built by the optional world_fuzz target (clang, -DKGP_BUILD_FUZZERS=ON); the normal build
// replays the seed corpus through the same function (world_fuzz_replay, a ctest test).
#include <cstddef>
#include <cstdint>

#include "core/sim/world_file.h"
#include "tests/fuzz/fuzz_common.h"
#include "tests/fuzz/json_mutator.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using kgp::fuzz::Require;
  const std::string_view text = kgp::fuzz::InputText(data, size);
  kgp::sim::WorldDef file, link;
  kgp::base::Diagnostics fileErrors, linkErrors;
  const bool fileOk = kgp::sim::ParseWorld(text, &file, &fileErrors);
  const bool linkOk = kgp::sim::ParseWorld(text, &link, &linkErrors, kgp::base::UnknownKeys::kWarning);
  Require(fileOk || kgp::fuzz::Located(fileErrors));
  Require(linkOk || kgp::fuzz::Located(linkErrors));
  Require(!fileOk || linkOk);
  if (!linkOk) return 0;
  kgp::fuzz::CheckWorldRoundTrip(link);
  kgp::fuzz::SimulateBriefly(link);
  return 0;
}
