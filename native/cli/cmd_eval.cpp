// kgp eval: run a controller (an evolved program or a built-in) in a world and report what it
// did, with the task's mean fitness when a fitness script is given and the paper's behaviour
// type when a task kind is given.
#include <cstdio>

#include "core/exp/behaviour.h"
#include "core/exp/controller_file.h"
#include "core/fitness/fitness.h"
#include "core/exp/evolution.h"
#include "core/sim/sim_run.h"
#include "core/sim/world.h"
#include "native/cli/cli_common.h"
#include "native/cli/commands.h"

namespace kgp::cli {
namespace {

const char kHelp[] =
    "usage: kgp eval --controller C.json|braitenberg|constant:L,R --world W.json [--steps N]\n"
    "                [--seed S] [--task T.fit [--motors commanded|measured]]\n"
    "                [--classify obstacle|wall|light|none] [--json]\n\n"
    "Runs the controller on the world's first robot (other robots run the Braitenberg avoider)\n"
    "and prints the kgp sim metrics: distance, collisions, final pose, arena coverage; with\n"
    "--task also the mean of the fitness script over the steps; with --classify the behaviour\n"
    "metrics (motion, turning, clearance, light, how the commands respond to IR and light\n"
    "patterns) and the paper's behaviour type 1, 2 or 3 for that task (docs/behaviour.md).\n\n"
    "  --controller C   a controller/1 file (e.g. a run's best.json) or a built-in\n"
    "  --world W.json   world/1 file\n"
    "  --steps N        control steps (default 2000)\n"
    "  --seed S         seed of the noise streams (default 1)\n"
    "  --task T.fit     a fitness script to average over the steps\n"
    "  --motors M       what the script's m1, m2 are: the commands (default, as in the paper)\n"
    "                   or the wheel speeds the robot's actual motion implies (measured)\n"
    "  --classify K     the task whose behaviour types apply: obstacle (obstacle avoidance),\n"
    "                   wall (wall following), light (light avoidance) or none (metrics only)\n"
    "  --json           print the summary as one JSON object (with --classify: \"behaviour\":\n"
    "                   {task, type, reason, metrics})\n";

// Averages a fitness script over the first robot's steps.
class FitnessMeter final : public sim::StepObserver {
 public:
  FitnessMeter(const fitness::Program* program, bool measured) : program_(program), measured_(measured) {}
  void AfterStep(std::int64_t, std::size_t robot, const sim::RobotState& state) override {
    if (robot != 0 || !program_) return;
    sum_ += fitness::EvaluateFitness(*program_, exp::FitnessInputsFor(state, measured_), &report_);
    ++count_;
  }
  double Mean() const { return count_ > 0 ? sum_ / count_ : 0; }
  const fitness::NonFiniteReport& Report() const { return report_; }

 private:
  const fitness::Program* program_;
  bool measured_;
  double sum_ = 0;
  std::int64_t count_ = 0;
  fitness::NonFiniteReport report_;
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

bool CompileTask(const std::string& path, fitness::Program* program) {
  std::string text;
  if (!ReadInput("eval", path, &text)) return false;
  base::Diagnostics ds;
  if (!fitness::Compile(text, program, &ds)) {
    PrintDiagnostics(path, ds, text);
    return false;
  }
  return true;
}

// What to print after the run.
struct EvalOutput {
  bool json = false;
  std::string taskPath;  ///< "" without --task
  bool classify = false;
  exp::TaskKind kind = exp::TaskKind::kNone;
};

void PrintReport(const EvalOutput& o, const exp::BehaviourReport& report, const FitnessMeter& meter) {
  const exp::Behaviour behaviour = exp::ClassifyBehaviour(o.kind, report.metrics);
  if (o.json) {
    base::Json j = sim::SummaryToJson(report.summary);
    if (!o.taskPath.empty()) j["mean_fitness"] = meter.Mean();
    if (o.classify) j["behaviour"] = exp::BehaviourToJson(o.kind, behaviour, report.metrics);
    std::printf("%s\n", j.dump().c_str());
    return;
  }
  std::fputs(sim::SummaryToText(report.summary).c_str(), stdout);
  if (!o.taskPath.empty()) std::printf("mean fitness (%s): %.6g\n", o.taskPath.c_str(), meter.Mean());
  if (o.classify) std::fputs(exp::BehaviourToText(o.kind, behaviour, report.metrics).c_str(), stdout);
}

}  // namespace

int RunEval(const Args& argv) {
  ArgReader args("eval", argv);
  std::string controllerSpec, worldPath, taskPath, motors = "commanded", classify;
  long long steps = 2000;
  std::uint64_t seed = 1;
  bool json = false;
  while (args.Next()) {
    if (args.Help(kHelp)) return kExitOk;
    if (args.Flag("--json")) json = true;
    else if (args.Value("--controller", &controllerSpec) || args.Value("--world", &worldPath) ||
             args.Value("--task", &taskPath) || args.Value("--motors", &motors) ||
             args.Value("--classify", &classify) ||
             args.Value("--steps", &steps, 1, 1000000000LL) ||
             args.Value("--seed", &seed)) {
    } else {
      return args.Unknown();
    }
  }
  if (args.Failed()) return kExitBadInput;
  if (controllerSpec.empty() || worldPath.empty()) return args.Error("--controller and --world are required");
  if (motors != "commanded" && motors != "measured") return args.Error("--motors: expected commanded or measured");
  exp::TaskKind kind = exp::TaskKind::kNone;
  if (!classify.empty() && !exp::ParseTaskKind(classify, &kind))
    return args.Error("--classify: expected " + std::string(exp::TaskKindChoices()) + ", found '" + classify + "'");
  sim::WorldDef def;
  if (!LoadWorldFile(worldPath, &def)) return kExitBadInput;
  if (def.robots.empty()) return args.Error("the world has no robot to drive");
  fitness::Program task;
  if (!taskPath.empty() && !CompileTask(taskPath, &task)) return kExitBadInput;
  std::vector<std::unique_ptr<sim::Controller>> controllers;
  controllers.push_back(LoadController(controllerSpec, def.khepera.maxCommand));
  if (!controllers.back()) return kExitBadInput;
  sim::World world(def, seed);
  for (std::size_t i = 1; i < world.RobotCount(); ++i) controllers.push_back(sim::MakeBraitenberg());
  FitnessMeter meter(taskPath.empty() ? nullptr : &task, motors == "measured");
  exp::BehaviourReport report;
  if (classify.empty()) {
    report.summary = sim::RunSimulation(world, controllers, steps, &meter);
  } else {
    // A second instance to probe: the driving controller never sees a probe.
    std::unique_ptr<sim::Controller> probe = LoadController(controllerSpec, def.khepera.maxCommand);
    if (!probe) return kExitBadInput;
    report = exp::MeasureBehaviour(world, controllers, *probe, steps, &meter);
  }
  PrintReport({json, taskPath, !classify.empty(), kind}, report, meter);
  return kExitOk;
}

}  // namespace kgp::cli
