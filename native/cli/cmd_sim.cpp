// kgp sim: run a world headless with fixed controllers and summarise what the robots did.
#include <cstdio>

#include "core/base/rng.h"
#include "core/sim/sim_run.h"
#include "core/sim/world.h"
#include "native/cli/cli_common.h"
#include "native/cli/commands.h"

namespace kgp::cli {
namespace {

const char kHelp[] =
    "usage: kgp sim [--world W.json] [--controller braitenberg|constant:L,R] [--steps N]\n"
    "               [--seed S] [--trace F.csv] [--json]\n\n"
    "Simulates a world headless and prints, per robot: distance travelled (mm), collisions\n"
    "(steps in contact), final pose, and the fraction of the arena's 50 mm cells visited.\n\n"
    "  --world W.json     world/1 file (default: assets/worlds/default.json)\n"
    "  --controller C     controller of every robot: braitenberg (default), or\n"
    "                     constant:L,R for fixed motor commands in units (1 unit = 8 mm/s)\n"
    "  --steps N          control steps of 100 ms (default 20000)\n"
    "  --seed S           seed of the noise streams (default 1)\n"
    "  --trace F.csv      write every robot's pose, motors and sensors after every step\n"
    "  --json             print the summary as one JSON object\n";

class TraceWriter final : public sim::StepObserver {
 public:
  TraceWriter() { text_ = sim::TraceCsvHeader(); }
  void AfterStep(std::int64_t step, std::size_t robot, const sim::RobotState& state) override {
    sim::AppendTraceCsv(&text_, step, robot, state);
  }
  const std::string& Text() const { return text_; }

 private:
  std::string text_;
};

}  // namespace

int RunSim(const Args& argv) {
  ArgReader args("sim", argv);
  std::string worldPath, controllerSpec = "braitenberg", tracePath;
  long long steps = 20000;
  std::uint64_t seed = 1;
  bool json = false;
  while (args.Next()) {
    if (args.Help(kHelp)) return kExitOk;
    if (args.Flag("--json")) json = true;
    else if (args.Value("--world", &worldPath) || args.Value("--controller", &controllerSpec) ||
             args.Value("--steps", &steps, 0, 1000000000LL) || args.Value("--seed", &seed) ||
             args.Value("--trace", &tracePath)) {
    } else {
      return args.Unknown();
    }
  }
  if (args.Failed()) return kExitBadInput;
  if (worldPath.empty()) worldPath = FindAsset("worlds/default.json");
  if (worldPath.empty()) return args.Error("no --world given and assets/worlds/default.json not found");

  sim::WorldDef def;
  if (!LoadWorldFile(worldPath, &def)) return kExitBadInput;
  sim::World world(def, seed);
  std::vector<std::unique_ptr<sim::Controller>> controllers;
  for (std::size_t i = 0; i < world.RobotCount(); ++i) {
    std::string error;
    controllers.push_back(sim::MakeBuiltinController(controllerSpec, &error));
    if (!controllers.back()) return args.Error(error);
  }
  TraceWriter trace;
  sim::SimSummary summary = sim::RunSimulation(world, controllers, steps, tracePath.empty() ? nullptr : &trace);
  if (!tracePath.empty()) {
    std::string error;
    if (!WriteFileAtomic(tracePath, trace.Text(), &error)) {
      PrintError("sim", error);
      return kExitFailure;
    }
  }
  if (json) std::printf("%s\n", sim::SummaryToJson(summary).dump().c_str());
  else std::fputs(sim::SummaryToText(summary).c_str(), stdout);
  return kExitOk;
}

}  // namespace kgp::cli
