// libFuzzer target over controller/1 files (best.json; exp::ParseController, as kgp eval reads
// them): parse any bytes, then drive a robot with what loads (MakeProgramController). Besides
// crashes, hangs and sanitizer reports it catches broken invariants (each traps):
//   - a rejected file says where and why;
//   - an accepted one makes a controller, and is written (ControllerToJson) as a file that
//     loads to the same controller;
//   - its commands are finite, within ±maxCommand, and the same for the same readings.
// Built by the optional controller_fuzz target (clang, -DKGP_BUILD_FUZZERS=ON); the normal
// build replays the seed corpus through the same function (controller_fuzz_replay, a ctest test).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "core/exp/controller_file.h"
#include "tests/fuzz/fuzz_common.h"
#include "tests/fuzz/json_mutator.h"

namespace {

using kgp::base::Diagnostics;
using kgp::fuzz::Require;

constexpr double kMaxCommand = 10;
constexpr int kRounds = 3;  // every sample reading this many times, in turn

void Drive(kgp::sim::Controller& a, kgp::sim::Controller& b) {
  for (int round = 0; round < kRounds; ++round) {
    for (int which = 0; which < kgp::fuzz::kSampleCount; ++which) {
      const kgp::sim::SensorReadings readings = kgp::fuzz::SampleReadings(which);
      const kgp::sim::MotorCommand c = a.Step(readings), d = b.Step(readings);
      Require(std::isfinite(c.left) && std::isfinite(c.right));
      Require(std::fabs(c.left) <= kMaxCommand && std::fabs(c.right) <= kMaxCommand);
      Require(c.left == d.left && c.right == d.right);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  kgp::exp::ControllerDef def;
  Diagnostics ds;
  if (!kgp::exp::ParseController(kgp::fuzz::InputText(data, size), &def, &ds)) {
    Require(kgp::fuzz::Located(ds));
    return 0;
  }
  const std::string text = kgp::base::DumpJson(kgp::exp::ControllerToJson(def));
  kgp::exp::ControllerDef again;
  Require(kgp::exp::ParseController(text, &again, &ds));
  Require(kgp::base::DumpJson(kgp::exp::ControllerToJson(again)) == text);
  std::unique_ptr<kgp::sim::Controller> a = kgp::exp::MakeProgramController(def, kMaxCommand, &ds);
  std::unique_ptr<kgp::sim::Controller> b = kgp::exp::MakeProgramController(again, kMaxCommand, &ds);
  Require(a != nullptr && b != nullptr);
  Drive(*a, *b);
  return 0;
}
