// kgp bench: speed measurements (wall clock; never part of any result).
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <vector>

#include "core/sim/sim_run.h"
#include "core/sim/world.h"
#include "native/cli/cli_common.h"
#include "native/cli/commands.h"

namespace kgp::cli {
namespace {

const char kHelp[] =
    "usage: kgp bench [sim|fitness|gp|study|all] [--repeats N] [--seeds N] [--generations N]\n\n"
    "  sim       robot-steps per second of the simulator (Braitenberg controllers, noise on,\n"
    "            100 ms steps, 1 m walled arena): (a) one robot, (b) one robot and six static\n"
    "            100 x 100 mm boxes, (c) ten robots, (d) one robot at constant:10,9, which\n"
    "            ends pressed into a wall (the contact model); per scene the nanoseconds per\n"
    "            robot-step, sensing alone, and the shares moved by contacts and by Box2D\n"
    "  fitness   evaluations per second of the three paper fitness scripts\n"
    "  gp        tournaments per second of each method on obstacle avoidance, and ns per\n"
    "            control step of the evolved programs: reference interpreter and compiled\n"
    "  study     the paper's study (assets/studies/paper.json: 3 tasks x 5 methods) at a\n"
    "            few seeds and generations, end to end with files, with 1 and with 2 jobs:\n"
    "            runs per second, the scaling, and the projected time of 30 seeds; then the\n"
    "            baseline workload (assets/bench/: three fixed experiments, 15 generations\n"
    "            each, 1 job), the minimum of 3 runs\n"
    "  all       all of them (default)\n\n"
    "  --repeats N       runs per measurement (default 5); min and median are reported\n"
    "  --seeds N         study: seeds per task and method (default 1)\n"
    "  --generations N   study: generations per run (default 5)\n";

sim::WorldDef Arena() {
  sim::WorldDef w;
  w.name = "bench";
  w.size = {1000, 1000};
  return w;
}

sim::WorldDef SceneOneRobot() {
  sim::WorldDef w = Arena();
  w.robots.push_back({{500, 500}, 30});
  return w;
}

sim::WorldDef SceneBoxes() {
  sim::WorldDef w = SceneOneRobot();
  const sim::Vec2 centers[6] = {{250, 250}, {750, 250}, {250, 750}, {750, 750}, {500, 200}, {500, 800}};
  for (const sim::Vec2& c : centers) {
    sim::ObjectDef o;
    o.type = sim::ObjectType::kBrick;
    o.pos = c;
    o.size = {100, 100};
    w.objects.push_back(o);
  }
  return w;
}

sim::WorldDef SceneTenRobots() {
  sim::WorldDef w = Arena();
  for (int i = 0; i < 10; ++i) w.robots.push_back({{150.0 + 175.0 * (i % 5), 300.0 + 400.0 * (i / 5)}, 36.0 * i});
  return w;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Records robot 0's pose every `every` steps, for timing its sensing alone afterwards.
class PoseSampler : public sim::StepObserver {
 public:
  explicit PoseSampler(std::int64_t every) : every_(every) {}
  void AfterStep(std::int64_t step, std::size_t robot, const sim::RobotState& state) override {
    if (robot == 0 && step % every_ == 0) poses.push_back(state.pose);
  }
  std::vector<sim::Pose> poses;

 private:
  std::int64_t every_;
};

// Nanoseconds per sensing of robot 0 at the recorded poses (gathering the shapes around it,
// IR and light, without noise), the other robots standing where the run left them: about the
// sensing part of a robot-step.
double SensingNanoseconds(const sim::World& world, const std::vector<sim::Pose>& poses) {
  const sim::RobotId robot = world.RobotAt(0);
  std::int64_t checksum = 0;
  double start = WallSeconds();
  for (const sim::Pose& p : poses) checksum += world.SenseAt(robot, p).ir[2];
  double seconds = WallSeconds() - start;
  if (checksum < 0) std::printf(" ");  // keeps the calls from being optimised away
  return seconds * 1e9 / static_cast<double>(poses.size());
}

struct SceneTiming {
  double rate = 0;        ///< robot-steps per second
  double sensingNs = 0;   ///< per robot-step
  double physicsShare = 0, contactShare = 0;  ///< of robot-steps
};

SceneTiming TimeScene(const sim::WorldDef& def, const char* controller, std::uint64_t seed, std::int64_t steps) {
  sim::World world(def, seed);
  std::vector<std::unique_ptr<sim::Controller>> controllers;
  std::string error;
  for (std::size_t i = 0; i < world.RobotCount(); ++i)
    controllers.push_back(sim::MakeBuiltinController(controller, &error));
  PoseSampler sampler(4);
  double start = WallSeconds();
  sim::SimSummary s = sim::RunSimulation(world, controllers, steps, &sampler);
  double seconds = WallSeconds() - start;
  const double robotSteps = static_cast<double>(steps) * world.RobotCount();
  SceneTiming t;
  t.rate = robotSteps / seconds;
  t.sensingNs = SensingNanoseconds(world, sampler.poses);
  t.physicsShare = s.physicsRobotSteps / robotSteps;
  t.contactShare = s.contactRobotSteps / robotSteps;
  return t;
}

void MeasureScene(const char* label, const sim::WorldDef& def, std::int64_t steps, int repeats,
                  const char* controller = "braitenberg") {
  std::vector<double> rates, sensing;
  SceneTiming last;
  for (int r = 0; r < repeats; ++r) {
    last = TimeScene(def, controller, static_cast<std::uint64_t>(r + 1), steps);
    rates.push_back(last.rate);
    sensing.push_back(last.sensingNs);
  }
  const double stepNs = 1e9 / Median(rates);
  std::printf("  %-34s min %6.2f M  median %6.2f M robot-steps/s\n", label,
              *std::min_element(rates.begin(), rates.end()) * 1e-6, Median(rates) * 1e-6);
  std::printf("  %-34s %4.0f ns per robot-step; sensing alone %3.0f ns; moved by the contact model"
              " %4.1f%%, by Box2D %4.1f%%\n", "", stepNs, Median(sensing), 100 * last.contactShare,
              100 * last.physicsShare);
}

}  // namespace

int BenchSim(int repeats) {
  std::printf("simulator (%d runs each):\n", repeats);
  MeasureScene("(a) 1 robot, walled 1 m arena", SceneOneRobot(), 400000, repeats);
  MeasureScene("(b) 1 robot + 6 static boxes", SceneBoxes(), 400000, repeats);
  MeasureScene("(c) 10 robots", SceneTenRobots(), 40000, repeats);
  MeasureScene("(d) 1 robot pushing into a wall", SceneOneRobot(), 400000, repeats, "constant:10,9");
  std::printf("  anchor (Enki, IR only, same scenes): 1.6 M, 0.57 M, 0.98 M robot-steps/s\n");
  return kExitOk;
}

int RunBench(const Args& argv) {
  ArgReader args("bench", argv);
  std::string which = "all";
  int repeats = 5, seeds = 1, generations = 5;
  while (args.Next()) {
    if (args.Help(kHelp)) return kExitOk;
    if (args.Value("--repeats", &repeats, 1, 1000) || args.Value("--seeds", &seeds, 1, 1000) ||
        args.Value("--generations", &generations, 1, 100000)) {
    } else if (args.Positional(&which)) {
    } else {
      return args.Unknown();
    }
  }
  if (args.Failed()) return kExitBadInput;
  if (which != "sim" && which != "fitness" && which != "gp" && which != "study" && which != "all")
    return args.Error("unknown benchmark '" + which + "' (expected sim, fitness, gp, study or all)");
  int rc = kExitOk;
  if (which == "sim" || which == "all") rc = BenchSim(repeats);
  if (rc == kExitOk && (which == "fitness" || which == "all")) rc = BenchFitness(repeats);
  if (rc == kExitOk && (which == "gp" || which == "all")) rc = BenchGp(repeats);
  if (rc == kExitOk && (which == "study" || which == "all")) rc = BenchStudy(seeds, generations);
  return rc;
}

}  // namespace kgp::cli
