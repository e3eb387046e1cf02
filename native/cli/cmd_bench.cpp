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
    "            100 x 100 mm boxes, (c) ten robots\n"
    "  fitness   evaluations per second of the three paper fitness scripts\n"
    "  gp        tournaments per second of each method on obstacle avoidance, and ns per\n"
    "            control step of the evolved programs: reference interpreter and compiled\n"
    "  study     the paper's study (assets/studies/paper.json: 3 tasks x 5 methods) at a\n"
    "            few seeds and generations, end to end with files, with 1 and with 2 jobs:\n"
    "            runs per second, the scaling, and the projected time of 30 seeds\n"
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

void MeasureScene(const char* label, const sim::WorldDef& def, std::int64_t steps, int repeats) {
  std::vector<double> rates;
  double physicsShare = 0;
  for (int r = 0; r < repeats; ++r) {
    sim::World world(def, static_cast<std::uint64_t>(r + 1));
    std::vector<std::unique_ptr<sim::Controller>> controllers;
    for (std::size_t i = 0; i < world.RobotCount(); ++i) controllers.push_back(sim::MakeBraitenberg());
    double start = WallSeconds();
    sim::SimSummary s = sim::RunSimulation(world, controllers, steps);
    double seconds = WallSeconds() - start;
    rates.push_back(static_cast<double>(steps) * world.RobotCount() / seconds);
    physicsShare = static_cast<double>(s.physicsRobotSteps) / (steps * world.RobotCount());
  }
  std::printf("  %-34s min %6.2f M  median %6.2f M robot-steps/s   (Box2D: %4.1f%% of robot-steps)\n", label,
              *std::min_element(rates.begin(), rates.end()) * 1e-6, Median(rates) * 1e-6, 100 * physicsShare);
}

}  // namespace

int BenchSim(int repeats) {
  std::printf("simulator (%d runs each):\n", repeats);
  MeasureScene("(a) 1 robot, walled 1 m arena", SceneOneRobot(), 400000, repeats);
  MeasureScene("(b) 1 robot + 6 static boxes", SceneBoxes(), 400000, repeats);
  MeasureScene("(c) 10 robots", SceneTenRobots(), 40000, repeats);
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
