// kgp sim: run a world headless with fixed controllers and summarise what the robots did.
#include <cstdio>

#include "core/base/json.h"
#include "core/base/rng.h"
#include "core/sim/sim_run.h"
#include "core/sim/world.h"
#include "native/cli/cli_common.h"
#include "native/cli/file_output.h"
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

struct Options {
  std::string world, controller = "braitenberg", trace;
  long long steps = 20000;
  std::uint64_t seed = 1;
  bool json = false;
};

bool ParseArgs(const Args& argv, Options* o, int* rc) {
  ArgReader args("sim", argv);
  *rc = kExitOk;
  while (args.Next()) {
    if (args.Help(kHelp)) return false;
    if (args.Flag("--json")) o->json = true;
    else if (args.Value("--world", &o->world) || args.Value("--controller", &o->controller) ||
             args.Value("--steps", &o->steps, 0, 1000000000LL) || args.Value("--seed", &o->seed) ||
             args.Value("--trace", &o->trace)) {
    } else {
      *rc = args.Unknown();
      return false;
    }
  }
  if (args.Failed()) *rc = kExitBadInput;
  else if (o->world.empty() && (o->world = FindAsset("worlds/default.json")).empty())
    *rc = args.Error("no --world given and assets/worlds/default.json not found");
  return *rc == kExitOk;
}

// One built-in controller per robot; false (reported) for a bad spec.
bool MakeControllers(const Options& o, std::size_t robots, std::vector<std::unique_ptr<sim::Controller>>* out) {
  for (std::size_t i = 0; i < robots; ++i) {
    std::string error;
    out->push_back(sim::MakeBuiltinController(o.controller, &error));
    if (out->back()) continue;
    PrintError("sim", error);
    return false;
  }
  return true;
}

}  // namespace

int RunSim(const Args& argv) {
  Options o;
  int rc = kExitOk;
  if (!ParseArgs(argv, &o, &rc)) return rc;
  sim::WorldDef def;
  if (!LoadWorldFile(o.world, &def)) return kExitBadInput;
  sim::World world(def, o.seed);
  std::vector<std::unique_ptr<sim::Controller>> controllers;
  if (!MakeControllers(o, world.RobotCount(), &controllers)) return kExitBadInput;
  TraceWriter trace;
  sim::SimSummary summary = sim::RunSimulation(world, controllers, o.steps, o.trace.empty() ? nullptr : &trace);
  std::string error;
  if (!o.trace.empty() && !WriteFileAtomic(o.trace, trace.Text(), &error)) {
    PrintError("sim", error);
    return kExitFailure;
  }
  if (o.json) std::printf("%s\n", base::DumpJsonLine(sim::SummaryToJson(summary)).c_str());
  else std::fputs(sim::SummaryToText(summary).c_str(), stdout);
  return kExitOk;
}

}  // namespace kgp::cli
