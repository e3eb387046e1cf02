// libFuzzer target over classic Khepera Simulator 2.0 .world files (sim::ParseClassicWorld, as
// kgp import-world reads them). Besides crashes, hangs and sanitizer reports it catches broken
// invariants (each traps):
//   - a rejected file says where and why;
//   - an imported world is written (SerializeWorld, what kgp import-world writes) as a world/1
//     file that loads to the same world;
//   - it simulates as every accepted world must (fuzz_common.h SimulateBriefly).
// Built by the optional classic_world_fuzz target (clang, -DKGP_BUILD_FUZZERS=ON); the normal
// build replays the seed corpus through the same function (classic_world_fuzz_replay, a ctest
// test).
#include <cstddef>
#include <cstdint>

#include "core/sim/world_file.h"
#include "tests/fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  kgp::sim::WorldDef def;
  kgp::base::Diagnostics ds;
  if (!kgp::sim::ParseClassicWorld(kgp::fuzz::InputText(data, size), &def, &ds)) {
    kgp::fuzz::Require(kgp::fuzz::Located(ds));
    return 0;
  }
  kgp::fuzz::CheckWorldRoundTrip(def);
  kgp::fuzz::SimulateBriefly(def);
  return 0;
}
