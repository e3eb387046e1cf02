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

}  // namespace

int RunSensors(const Args& argv) {
  ArgReader args("sensors", argv);
  std::string worldPath, pose;
  int robot = 0;
  std::uint64_t seed = 1;
  bool json = false, noNoise = false;
  while (args.Next()) {
    if (args.Help(kHelp)) return kExitOk;
    if (args.Flag("--json")) json = true;
    else if (args.Flag("--no-noise")) noNoise = true;
    else if (args.Value("--world", &worldPath) || args.Value("--robot", &robot, 0, 1000000) ||
             args.Value("--pose", &pose) || args.Value("--seed", &seed)) {
    } else {
      return args.Unknown();
    }
  }
  if (args.Failed()) return kExitBadInput;
  if (worldPath.empty()) return args.Error("--world is required");
  sim::WorldDef def;
  if (!LoadWorldFile(worldPath, &def)) return kExitBadInput;
  if (noNoise) def = sim::WithoutNoise(def);
  if (def.robots.empty()) def.robots.push_back({});
  if (robot >= static_cast<int>(def.robots.size()))
    return args.Error("--robot " + std::to_string(robot) + ": the world has " + std::to_string(def.robots.size()) +
                      " robot(s)");
  sim::World world(def, seed);
  sim::RobotId id = world.RobotAt(static_cast<std::size_t>(robot));
  if (!pose.empty()) {
    double x, y, h;
    if (!ParsePose(pose, &x, &y, &h)) return args.Error("--pose: expected X,Y,HEADING, found '" + pose + "'");
    world.SetRobotPose(id, {x, y}, h);
  }
  const sim::SensorReadings& s = world.Robot(id).sensors;
  if (json) {
    base::Json j = {{"ir", base::Json::array()}, {"light", base::Json::array()}};
    for (int i = 0; i < sim::kSensorCount; ++i) {
      j["ir"].push_back(s.ir[i]);
      j["light"].push_back(s.light[i]);
    }
    std::printf("%s\n", j.dump().c_str());
    return kExitOk;
  }
  const sim::Pose& p = world.Robot(id).pose;
  std::printf("robot %d at (%.1f, %.1f) heading %.1f deg\n", robot, p.pos.x, p.pos.y, p.heading * base::kRadToDeg);
  std::printf("sensor  ir     light\n");
  for (int i = 0; i < sim::kSensorCount; ++i) std::printf("s%d/l%d   %-6d %d\n", i, i, s.ir[i], s.light[i]);
  return kExitOk;
}

}  // namespace kgp::cli
