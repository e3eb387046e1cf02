// kgp sensors: the 16 sensor values of a robot at a pose (a teaching and debugging aid).
#include <cstdio>

#include "core/base/det_math.h"
#include "core/base/json.h"
#include "core/sim/world.h"
#include "native/cli/cli_common.h"
#include "native/cli/commands.h"

namespace kgp::cli {
namespace {

const char kHelp[] =
    "usage: kgp sensors --world W.json [--robot I] [--pose x,y,heading] [--seed S]\n"
    "                   [--no-noise] [--json]\n\n"
    "Prints the 8 IR proximity values (0..1023, higher = nearer) and the 8 ambient light values\n"
    "(~500 dark .. ~50 facing a lamp) that robot I reads, where the world file puts it or at the\n"
    "given pose (mm, mm, degrees counter-clockwise from +x).\n\n"
    "  --robot I        which robot (default 0)\n"
    "  --pose X,Y,H     place the robot there first\n"
    "  --seed S         seed of the noise streams (default 1)\n"
    "  --no-noise       noise-free readings\n"
    "  --json           print {\"ir\": [...], \"light\": [...]}\n";

bool ParsePose(const std::string& text, double* x, double* y, double* h) {
  char tail = 0;
  return std::sscanf(text.c_str(), "%lf,%lf,%lf%c", x, y, h, &tail) == 3;
}

struct Options {
  std::string world;
  int robot = 0;
  bool posed = false;    // --pose given
  double x = 0, y = 0, heading = 0;
  std::uint64_t seed = 1;
  bool json = false, noNoise = false;
};

bool ParseArgs(const Args& argv, Options* o, int* rc) {
  ArgReader args("sensors", argv);
  std::string pose;
  *rc = kExitOk;
  while (args.Next()) {
    if (args.Help(kHelp)) return false;
    if (args.Flag("--json")) o->json = true;
    else if (args.Flag("--no-noise")) o->noNoise = true;
    else if (args.Value("--world", &o->world) || args.Value("--robot", &o->robot, 0, 1000000) ||
             args.Value("--pose", &pose) || args.Value("--seed", &o->seed)) {
    } else {
      *rc = args.Unknown();
      return false;
    }
  }
  o->posed = !pose.empty();
  if (args.Failed()) *rc = kExitBadInput;
  else if (o->world.empty()) *rc = args.Error("--world is required");
  else if (o->posed && !ParsePose(pose, &o->x, &o->y, &o->heading))
    *rc = args.Error("--pose: expected X,Y,HEADING, found '" + pose + "'");
  return *rc == kExitOk;
}

void PrintReadings(const Options& o, const sim::RobotState& r) {
  const sim::SensorReadings& s = r.sensors;
  if (o.json) {
    base::Json j = {{"ir", base::Json::array()}, {"light", base::Json::array()}};
    for (int i = 0; i < sim::kSensorCount; ++i) {
      j["ir"].push_back(s.ir[i]);
      j["light"].push_back(s.light[i]);
    }
    std::printf("%s\n", base::DumpJsonLine(j).c_str());
    return;
  }
  const sim::Pose& p = r.pose;
  std::printf("robot %d at (%.1f, %.1f) heading %.1f deg\n", o.robot, p.pos.x, p.pos.y, p.heading * base::kRadToDeg);
  std::printf("sensor  ir     light\n");
  for (int i = 0; i < sim::kSensorCount; ++i) std::printf("s%d/l%d   %-6d %d\n", i, i, s.ir[i], s.light[i]);
}

}  // namespace

int RunSensors(const Args& argv) {
  Options o;
  int rc = kExitOk;
  if (!ParseArgs(argv, &o, &rc)) return rc;
  sim::WorldDef def;
  if (!LoadWorldFile(o.world, &def)) return kExitBadInput;
  if (o.noNoise) def = sim::WithoutNoise(def);
  if (def.robots.empty()) def.robots.push_back({});
  if (o.robot >= static_cast<int>(def.robots.size())) {
    PrintError("sensors", "--robot " + std::to_string(o.robot) + ": the world has " +
                              std::to_string(def.robots.size()) + " robot(s)");
    return kExitBadInput;
  }
  sim::World world(def, o.seed);
  sim::RobotId id = world.RobotAt(static_cast<std::size_t>(o.robot));
  if (o.posed) world.SetRobotPose(id, {o.x, o.y}, o.heading);
  PrintReadings(o, world.Robot(id));
  return kExitOk;
}

}  // namespace kgp::cli
