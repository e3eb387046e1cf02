// Running a world with fixed controllers for a number of steps, and summarising what the
// robots did: the engine behind `kgp sim` and the simulator benchmarks.
#ifndef KGP_SIM_SIM_RUN_H
#define KGP_SIM_SIM_RUN_H

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/base/json.h"
#include "core/sim/controller.h"
#include "core/sim/world.h"

namespace kgp::sim {

inline constexpr double kCoverageCellMm = 50;

struct RobotSummary {
  std::string controller;
  double distance = 0;          ///< mm travelled
  std::int64_t collisions = 0;  ///< steps in contact
  Pose finalPose;               ///< mm, radians
  double coverage = 0;          ///< fraction of the arena's 50 mm cells its centre visited
};

struct SimSummary {
  std::int64_t steps = 0;
  double seconds = 0;               ///< simulated time
  std::int64_t physicsSteps = 0;    ///< steps that needed Box2D
  std::int64_t physicsRobotSteps = 0;  ///< robot-steps Box2D integrated
  std::int64_t contactRobotSteps = 0;  ///< robot-steps moved with the analytic contact model
  std::vector<RobotSummary> robots;
  std::uint64_t stateHash = 0;      ///< World::StateHash() at the end
};

/// Receives every robot's state after every step (e.g. to write a trace).
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void AfterStep(std::int64_t step, std::size_t robot, const RobotState& state) = 0;
};

/// One control step with a controller per robot: each reads its robot's sensors and sets its
/// motors (controllers[i] drives robot i; one per robot), then the world steps.
void StepWithControllers(World& world, std::vector<std::unique_ptr<Controller>>& controllers);

/// Runs `steps` control steps; controllers[i] drives robot i (there must be one per robot).
SimSummary RunSimulation(World& world, std::vector<std::unique_ptr<Controller>>& controllers, std::int64_t steps,
                         StepObserver* observer = nullptr);

/// The summary as JSON (the `kgp sim --json` output).
base::Json SummaryToJson(const SimSummary& summary);
/// The summary as readable text.
std::string SummaryToText(const SimSummary& summary);

/// CSV trace: header line, and one line per robot and step.
std::string TraceCsvHeader();
void AppendTraceCsv(std::string* out, std::int64_t step, std::size_t robot, const RobotState& state);

}  // namespace kgp::sim

#endif
