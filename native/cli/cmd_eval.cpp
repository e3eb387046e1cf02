// kgp eval: run a controller (an evolved program or a built-in) in a world and report what it
// did, with the task's mean fitness when a fitness script is given and the paper's behaviour
// type when a task kind is given.
#include <cstdio>

#include "core/base/json.h"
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

struct Options {
  std::string controller, world, task, motors = "commanded", classify;
  long long steps = 2000;
  std::uint64_t seed = 1;
  bool json = false;
  exp::TaskKind kind = exp::TaskKind::kNone;  ///< --classify's task
};

bool ParseArgs(const Args& argv, Options* o, int* rc) {
  ArgReader args("eval", argv);
  *rc = kExitOk;
  while (args.Next()) {
    if (args.Help(kHelp)) return false;
    if (args.Flag("--json")) o->json = true;
    else if (args.Value("--controller", &o->controller) || args.Value("--world", &o->world) ||
             args.Value("--task", &o->task) || args.Value("--motors", &o->motors) ||
             args.Value("--classify", &o->classify) || args.Value("--steps", &o->steps, 1, 1000000000LL) ||
             args.Value("--seed", &o->seed)) {
    } else {
      *rc = args.Unknown();
      return false;
    }
  }
  if (args.Failed()) *rc = kExitBadInput;
  else if (o->controller.empty() || o->world.empty()) *rc = args.Error("--controller and --world are required");
  else if (o->motors != "commanded" && o->motors != "measured")
    *rc = args.Error("--motors: expected commanded or measured");
  else if (!o->classify.empty() && !exp::ParseTaskKind(o->classify, &o->kind))
    *rc = args.Error("--classify: expected " + exp::TaskKindChoices() + ", found '" + o->classify + "'");
  return *rc == kExitOk;
}

void PrintReport(const Options& o, const exp::BehaviourReport& report, const FitnessMeter& meter) {
  const exp::Behaviour behaviour = exp::ClassifyBehaviour(o.kind, report.metrics);
  if (o.json) {
    base::Json j = sim::SummaryToJson(report.summary);
    if (!o.task.empty()) j["mean_fitness"] = meter.Mean();
    if (!o.classify.empty()) j["behaviour"] = exp::BehaviourToJson(o.kind, behaviour, report.metrics);
    std::printf("%s\n", base::DumpJsonLine(j).c_str());
    return;
  }
  std::fputs(sim::SummaryToText(report.summary).c_str(), stdout);
  if (!o.task.empty()) std::printf("mean fitness (%s): %.6g\n", o.task.c_str(), meter.Mean());
  if (!o.classify.empty()) std::fputs(exp::BehaviourToText(o.kind, behaviour, report.metrics).c_str(), stdout);
}

}  // namespace

int RunEval(const Args& argv) {
  Options o;
  int rc = kExitOk;
  if (!ParseArgs(argv, &o, &rc)) return rc;
  sim::WorldDef def;
  if (!LoadWorldFile(o.world, &def)) return kExitBadInput;
  if (def.robots.empty()) {
    PrintError("eval", "the world has no robot to drive");
    return kExitBadInput;
  }
  fitness::Program task;
  if (!o.task.empty() && !CompileTask(o.task, &task)) return kExitBadInput;
  std::vector<std::unique_ptr<sim::Controller>> controllers;
  controllers.push_back(LoadController(o.controller, def.khepera.maxCommand));
  if (!controllers.back()) return kExitBadInput;
  sim::World world(def, o.seed);
  for (std::size_t i = 1; i < world.RobotCount(); ++i) controllers.push_back(sim::MakeBraitenberg());
  FitnessMeter meter(o.task.empty() ? nullptr : &task, o.motors == "measured");
  exp::BehaviourReport report;
  if (o.classify.empty()) {
    report.summary = sim::RunSimulation(world, controllers, o.steps, &meter);
  } else {
    // A second instance to probe: the driving controller never sees a probe.
    std::unique_ptr<sim::Controller> probe = LoadController(o.controller, def.khepera.maxCommand);
    if (!probe) return kExitBadInput;
    report = exp::MeasureBehaviour(world, controllers, *probe, o.steps, &meter);
  }
  PrintReport(o, report, meter);
  return kExitOk;
}

}  // namespace kgp::cli
