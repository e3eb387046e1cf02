// kgp eval: run a controller (an evolved program or a built-in) in a world and report what it
// did, with the task's mean fitness when a fitness script is given.
#include <cstdio>

#include "core/exp/controller_file.h"
#include "core/expr/fitness.h"
#include "core/gp/evolution.h"
#include "core/sim/sim_run.h"
#include "core/sim/world.h"
#include "native/cli/cli_common.h"
#include "native/cli/commands.h"

namespace kgp::cli {
namespace {

const char kHelp[] =
    "usage: kgp eval --controller C.json|braitenberg|constant:L,R --world W.json [--steps N]\n"
    "                [--seed S] [--task T.fit [--motors commanded|measured]] [--json]\n\n"
    "Runs the controller on the world's first robot (other robots run the Braitenberg avoider)\n"
    "and prints the kgp sim metrics: distance, collisions, final pose, arena coverage; with\n"
    "--task also the mean of the fitness script over the steps.\n\n"
    "  --controller C   a controller/1 file (e.g. a run's best.json) or a built-in\n"
    "  --world W.json   world/1 file\n"
    "  --steps N        control steps (default 2000)\n"
    "  --seed S         seed of the noise streams (default 1)\n"
    "  --task T.fit     a fitness script to average over the steps\n"
    "  --motors M       what the script's m1, m2 are: the commands (default, as in the paper)\n"
    "                   or the wheel speeds the robot's actual motion implies (measured)\n"
    "  --json           print the summary as one JSON object\n";

// Averages a fitness script over the first robot's steps.
class FitnessMeter final : public sim::StepObserver {
 public:
  FitnessMeter(const expr::Program* program, bool measured) : program_(program), measured_(measured) {}
  void AfterStep(std::int64_t, std::size_t robot, const sim::RobotState& state) override {
    if (robot != 0 || !program_) return;
    sum_ += expr::EvaluateFitness(*program_, gp::FitnessInputsFor(state, measured_), &report_);
    ++count_;
  }
  double Mean() const { return count_ > 0 ? sum_ / count_ : 0; }
  const expr::NonFiniteReport& Report() const { return report_; }

 private:
  const expr::Program* program_;
  bool measured_;
  double sum_ = 0;
  std::int64_t count_ = 0;
  expr::NonFiniteReport report_;
};

std::unique_ptr<sim::Controller> LoadController(const std::string& spec, double maxCommand) {
  std::string error;
  if (spec.size() < 5 || spec.compare(spec.size() - 5, 5, ".json") != 0) {
    std::unique_ptr<sim::Controller> builtin = sim::MakeBuiltinController(spec, &error);
    if (!builtin) PrintError("eval", error);
    return builtin;
  }
  std::string text;
  if (!ReadInput("eval", spec, &text)) return nullptr;
  exp::ControllerDef def;
  base::Diagnostics ds;
  if (!exp::ParseController(text, &def, &ds)) {
    PrintDiagnostics(spec, ds, text);
    return nullptr;
  }
  return exp::MakeProgramController(def, maxCommand, &ds);
}

bool CompileTask(const std::string& path, expr::Program* program) {
  std::string text;
  if (!ReadInput("eval", path, &text)) return false;
  base::Diagnostics ds;
  if (!expr::Compile(text, program, &ds)) {
    PrintDiagnostics(path, ds, text);
    return false;
  }
  return true;
}

}  // namespace

int RunEval(const Args& argv) {
  ArgReader args("eval", argv);
  std::string controllerSpec, worldPath, taskPath, motors = "commanded";
  long long steps = 2000;
  std::uint64_t seed = 1;
  bool json = false;
  while (args.Next()) {
    if (args.Help(kHelp)) return kExitOk;
    if (args.Flag("--json")) json = true;
    else if (args.Value("--controller", &controllerSpec) || args.Value("--world", &worldPath) ||
             args.Value("--task", &taskPath) || args.Value("--motors", &motors) ||
             args.Value("--steps", &steps, 1, 1000000000LL) ||
             args.Value("--seed", &seed)) {
    } else {
      return args.Unknown();
    }
  }
  if (args.Failed()) return kExitBadInput;
  if (controllerSpec.empty() || worldPath.empty()) return args.Error("--controller and --world are required");
  if (motors != "commanded" && motors != "measured") return args.Error("--motors: expected commanded or measured");
  sim::WorldDef def;
  if (!LoadWorldFile(worldPath, &def)) return kExitBadInput;
  if (def.robots.empty()) return args.Error("the world has no robot to drive");
  expr::Program task;
  if (!taskPath.empty() && !CompileTask(taskPath, &task)) return kExitBadInput;
  std::vector<std::unique_ptr<sim::Controller>> controllers;
  controllers.push_back(LoadController(controllerSpec, def.khepera.maxCommand));
  if (!controllers.back()) return kExitBadInput;
  sim::World world(def, seed);
  for (std::size_t i = 1; i < world.RobotCount(); ++i) controllers.push_back(sim::MakeBraitenberg());
  FitnessMeter meter(taskPath.empty() ? nullptr : &task, motors == "measured");
  sim::SimSummary summary = sim::RunSimulation(world, controllers, steps, &meter);
  if (json) {
    base::Json j = sim::SummaryToJson(summary);
    if (!taskPath.empty()) j["mean_fitness"] = meter.Mean();
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::fputs(sim::SummaryToText(summary).c_str(), stdout);
    if (!taskPath.empty()) std::printf("mean fitness (%s): %.6g\n", taskPath.c_str(), meter.Mean());
  }
  return kExitOk;
}

}  // namespace kgp::cli
