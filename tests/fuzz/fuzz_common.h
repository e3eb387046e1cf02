// What the fuzz targets (tests/fuzz/*_fuzz.cpp) share: the trap every broken invariant ends in,
// the check that a rejected input was told where and why, a short simulation of an accepted
// world, and the asset files an experiment may name. Header only: each target is its own
// binary (a libFuzzer one and a corpus replay, see tests/fuzz/CMakeLists.txt).
#ifndef KGP_TESTS_FUZZ_FUZZ_COMMON_H
#define KGP_TESTS_FUZZ_FUZZ_COMMON_H

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <string_view>

#include "core/base/diagnostic.h"
#include "core/base/json.h"
#include "core/exp/experiment.h"
#include "core/exp/report.h"
#include "core/sim/world.h"
#include "core/sim/world_file.h"

namespace kgp::fuzz {

/// Traps (a crash the fuzzer reports, with the input) when `condition` is false.
inline void Require(bool condition) {
  if (!condition) __builtin_trap();
}

/// The fuzz input as text (any bytes).
inline std::string_view InputText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// True if `ds` holds an error and says where and why: every diagnostic has a message and a
/// place (a line or a JSON path), but for a last one after placed ones (the fitness compiler's
/// "too many errors" note has no place).
inline bool Located(const base::Diagnostics& ds) {
  if (!base::HasErrors(ds)) return false;
  for (std::size_t i = 0; i < ds.size(); ++i) {
    const bool placed = !ds[i].path.empty() || ds[i].line > 0;
    if (ds[i].message.empty() || (!placed && (i == 0 || i + 1 != ds.size()))) return false;
  }
  return true;
}

/// Sensor readings a program may see: dark and empty, everything at the maximum, ramps.
inline constexpr int kSampleCount = 4;
inline sim::SensorReadings SampleReadings(int which) {
  sim::SensorReadings r;
  for (int i = 0; i < sim::kSensorCount; ++i) {
    const int ramp = (i * 146 + which * 97) % (sim::kIrMax + 1);
    r.ir[i] = which == 0 ? 0 : which == 1 ? sim::kIrMax : ramp;
    r.light[i] = which == 0 ? sim::kLightDark : which == 1 ? sim::kLightBrightest : sim::kIrMax - ramp;
  }
  return r;
}

/// A world file accepted once is accepted again as its program writes it, unchanged.
inline void CheckWorldRoundTrip(const sim::WorldDef& def) {
  const std::string text = sim::SerializeWorld(def);
  sim::WorldDef again;
  base::Diagnostics ds;
  Require(sim::ParseWorld(text, &again, &ds));
  Require(sim::SerializeWorld(again) == text);
}

/// What a few steps of any accepted world must give: finite poses, sensor values in range.
inline void CheckRobots(const sim::World& world) {
  for (std::size_t i = 0; i < world.RobotCount(); ++i) {
    const sim::RobotState& r = world.Robot(world.RobotAt(i));
    Require(std::isfinite(r.pose.pos.x) && std::isfinite(r.pose.pos.y) && std::isfinite(r.pose.heading));
    Require(std::isfinite(r.distance) && r.distance >= 0);
    for (int s = 0; s < sim::kSensorCount; ++s) {
      Require(r.sensors.ir[s] >= 0 && r.sensors.ir[s] <= sim::kIrMax);
      Require(r.sensors.light[s] >= 0 && r.sensors.light[s] <= sim::kIrMax);
    }
  }
}

/// Control steps SimulateBriefly makes: three changes of the motor commands.
inline constexpr int kSimulatedSteps = 12;

/// Simulates an accepted world for `steps` control steps with every robot driving (a few
/// motor commands, the largest ones too), checking CheckRobots after each step, that a
/// world restored from SaveState() continues bit for bit, and that the run is deterministic.
inline void SimulateBriefly(const sim::WorldDef& def, int steps = kSimulatedSteps) {
  const sim::MotorCommand commands[] = {{10, 10}, {-127, 127}, {3, -5}, {0, 0}};
  sim::World world(def, 7), twin(def, 7);
  for (int step = 0; step < steps; ++step) {
    for (std::size_t i = 0; i < world.RobotCount(); ++i) {
      sim::MotorCommand c = commands[(step / 4 + i) % std::size(commands)];
      world.SetMotors(world.RobotAt(i), c);
      twin.SetMotors(twin.RobotAt(i), c);
    }
    world.Step();
    twin.Step();
    CheckRobots(world);
  }
  Require(world.StateHash() == twin.StateHash());
  sim::World restored(def, 1);
  base::Diagnostics ds;
  world.ResetPhysics();
  Require(restored.RestoreState(world.SaveState(), "/state", &ds));
  Require(restored.StateHash() == world.StateHash());
  world.Step();
  restored.Step();
  Require(restored.StateHash() == world.StateHash());
}

/// The summary.json written for `report` reads back (what the viewer browses), and what it
/// reads is written as a file that reads back to the same file (the first reading drops what
/// the viewer does not show: run folders, sources' settings); every band has one quartile of
/// each kind per median (the viewer's plots read them side by side).
inline void CheckSummaryReadsBack(const exp::Report& report, const std::string& version) {
  std::string text = base::DumpJson(exp::ReportSummaryJson(report, version)), previous;
  for (int reading = 0; reading < 2; ++reading) {
    exp::Report again;
    std::string writer;
    base::Diagnostics ds;
    Require(exp::ParseReportSummary(text, &again, &writer, &ds));
    Require(writer == version);
    for (const exp::GroupSummary& g : again.groups)
      for (const exp::Band& b : g.bands) Require(b.q1.size() == b.median.size() && b.q3.size() == b.median.size());
    previous = std::move(text);
    text = base::DumpJson(exp::ReportSummaryJson(again, writer));
  }
  Require(text == previous);
}

/// The shipped world and fitness files (assets/worlds, assets/fitness), read once, by file
/// name ("obstacle_arena.json", "wall_following.fit").
inline const std::map<std::string, std::string>& AssetFiles() {
  static const std::map<std::string, std::string> files = [] {
    std::map<std::string, std::string> out;
    for (const char* folder : {"/assets/worlds", "/assets/fitness"}) {
      for (const auto& entry : std::filesystem::directory_iterator(std::string(KGP_SOURCE_DIR) + folder)) {
        std::ifstream in(entry.path(), std::ios::binary);
        out[entry.path().filename().string()] =
            std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      }
    }
    Require(!out.empty());
    return out;
  }();
  return files;
}

/// A FileReader serving AssetFiles() by the last component of the path asked for, whatever
/// the folders before it ("../worlds/default.json" is default.json); other names fail.
inline exp::FileReader AssetReader() {
  return [](const std::string& path, std::string* text, std::string* error) {
    auto it = AssetFiles().find(path.substr(path.find_last_of('/') + 1));
    if (it == AssetFiles().end()) {
      *error = "cannot open '" + path + "'";
      return false;
    }
    *text = it->second;
    return true;
  };
}

}  // namespace kgp::fuzz

#endif
