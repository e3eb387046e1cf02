#include "core/sim/sim_run.h"

#include <cmath>
#include <cstdio>

#include "core/base/assert.h"
#include "core/base/det_math.h"
#include "core/base/rng.h"

namespace kgp::sim {
namespace {

class CoverageGrid {
 public:
  explicit CoverageGrid(Vec2 size)
      : nx_(static_cast<int>(std::ceil(size.x / kCoverageCellMm))),
        ny_(static_cast<int>(std::ceil(size.y / kCoverageCellMm))),
        visited_(static_cast<std::size_t>(nx_) * ny_, 0) {}

  void Visit(Vec2 p) {
    int x = static_cast<int>(std::floor(p.x / kCoverageCellMm));
    int y = static_cast<int>(std::floor(p.y / kCoverageCellMm));
    if (x < 0 || y < 0 || x >= nx_ || y >= ny_) return;
    char& v = visited_[static_cast<std::size_t>(y) * nx_ + x];
    count_ += v == 0;
    v = 1;
  }

  double Fraction() const { return visited_.empty() ? 0 : static_cast<double>(count_) / visited_.size(); }

 private:
  int nx_, ny_;
  std::vector<char> visited_;
  std::size_t count_ = 0;
};

}  // namespace

void StepWithControllers(World& world, std::vector<std::unique_ptr<Controller>>& controllers) {
  KGP_ASSERT(controllers.size() == world.RobotCount());
  for (std::size_t i = 0; i < controllers.size(); ++i) {
    RobotId id = world.RobotAt(i);
    world.SetMotors(id, controllers[i]->Step(world.Robot(id).sensors));
  }
  world.Step();
}

SimSummary RunSimulation(World& world, std::vector<std::unique_ptr<Controller>>& controllers, std::int64_t steps,
                         StepObserver* observer) {
  const std::size_t n = world.RobotCount();
  KGP_ASSERT(controllers.size() == n);
  std::vector<CoverageGrid> coverage(n, CoverageGrid(world.Size()));
  for (std::size_t i = 0; i < n; ++i) coverage[i].Visit(world.Robot(world.RobotAt(i)).pose.pos);
  for (std::int64_t step = 0; step < steps; ++step) {
    StepWithControllers(world, controllers);
    for (std::size_t i = 0; i < n; ++i) {
      const RobotState& r = world.Robot(world.RobotAt(i));
      coverage[i].Visit(r.pose.pos);
      if (observer) observer->AfterStep(step + 1, i, r);
    }
  }
  SimSummary s;
  s.steps = steps;
  s.seconds = steps * world.StepSeconds();
  s.physicsSteps = world.Counters().physicsSteps;
  s.physicsRobotSteps = world.Counters().physicsRobotSteps;
  s.contactRobotSteps = world.Counters().contactRobotSteps;
  for (std::size_t i = 0; i < n; ++i) {
    const RobotState& r = world.Robot(world.RobotAt(i));
    s.robots.push_back({controllers[i]->Name(), r.distance, r.collisions, r.pose, coverage[i].Fraction()});
  }
  s.stateHash = world.StateHash();
  return s;
}

base::Json SummaryToJson(const SimSummary& s) {
  base::Json robots = base::Json::array();
  for (const RobotSummary& r : s.robots) {
    robots.push_back({{"controller", r.controller},
                      {"distance_mm", r.distance},
                      {"collisions", r.collisions},
                      {"collision_fraction", s.steps > 0 ? static_cast<double>(r.collisions) / s.steps : 0.0},
                      {"final_pose", {r.finalPose.pos.x, r.finalPose.pos.y, r.finalPose.heading * base::kRadToDeg}},
                      {"coverage", r.coverage}});
  }
  return {{"steps", s.steps},
          {"seconds", s.seconds},
          {"physics_steps", s.physicsSteps},
          {"contact_robot_steps", s.contactRobotSteps},
          {"state_hash", base::ToHex64(s.stateHash)},
          {"robots", robots}};
}

std::string SummaryToText(const SimSummary& s) {
  char line[256];
  std::string out;
  std::snprintf(line, sizeof line, "%lld steps (%.1f s simulated), state hash %s\n", static_cast<long long>(s.steps),
                s.seconds, base::ToHex64(s.stateHash).c_str());
  out += line;
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const RobotSummary& r = s.robots[i];
    double pct = s.steps > 0 ? 100.0 * r.collisions / s.steps : 0.0;
    std::snprintf(line, sizeof line,
                  "robot %zu (%s): distance %.0f mm, collisions %lld (%.2f%% of steps), final pose (%.1f, %.1f) "
                  "heading %.1f deg, visited %.1f%% of 50 mm cells\n",
                  i, r.controller.c_str(), r.distance, static_cast<long long>(r.collisions), pct, r.finalPose.pos.x,
                  r.finalPose.pos.y, r.finalPose.heading * base::kRadToDeg, 100.0 * r.coverage);
    out += line;
  }
  return out;
}

std::string TraceCsvHeader() {
  std::string h = "step,robot,x,y,heading,m1,m2,collided";
  for (int i = 0; i < kSensorCount; ++i) h += ",s" + std::to_string(i);
  for (int i = 0; i < kSensorCount; ++i) h += ",l" + std::to_string(i);
  return h + "\n";
}

void AppendTraceCsv(std::string* out, std::int64_t step, std::size_t robot, const RobotState& r) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%lld,%zu,%.3f,%.3f,%.3f,%g,%g,%d", static_cast<long long>(step), robot,
                r.pose.pos.x, r.pose.pos.y, r.pose.heading * base::kRadToDeg, r.command.left, r.command.right,
                r.collided ? 1 : 0);
  *out += buf;
  for (int i = 0; i < kSensorCount; ++i) *out += "," + std::to_string(r.sensors.ir[i]);
  for (int i = 0; i < kSensorCount; ++i) *out += "," + std::to_string(r.sensors.light[i]);
  *out += '\n';
}

}  // namespace kgp::sim
