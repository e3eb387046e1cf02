// Behaviour analysis (docs/behaviour.md): what a controller does on a test world, measured, and
// the paper's behaviour types 1/2/3 for the obstacle, wall and light tasks read off the metrics.
//
//   exp::BehaviourReport rep = exp::MeasureBehaviour(world, controllers, *probe, 2000);
//   exp::Behaviour b = exp::ClassifyBehaviour(exp::TaskKind::kObstacle, rep.metrics);
//
// The probe is a second instance of the measured controller. Before every 4th step the probe
// is given the driver's state (SaveState/RestoreState) and fed copies of the observed sensors with
// the IR or light part replaced by fixed patterns ("obstacle left", "bright ahead", ...); if its
// commands differ from those for free space / darkness, the controller uses those sensors. The
// driver itself never sees a probe, so the run is exactly the plain `kgp eval` run.
#ifndef KGP_EXP_BEHAVIOUR_H
#define KGP_EXP_BEHAVIOUR_H

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/diagnostic.h"
#include "core/base/json.h"
#include "core/exp/task.h"
#include "core/sim/controller.h"
#include "core/sim/sim_run.h"
#include "core/sim/world.h"

namespace kgp::exp {

struct ExperimentDef;

/// How a controller reacts to one sensor modality, from the probes (see the file comment).
struct Sensitivity {
  double changedFraction = 0;  ///< probed steps where some pattern changed a wheel by >= 0.5 unit
  double meanResponse = 0;     ///< mean over probed steps of the largest change, units (0..20)
  double steerAwayFraction = 0;  ///< probed steps turning further right for "left" than for "right"
};

/// What the measured robot did, per step of the run (definitions in docs/behaviour.md).
struct BehaviourMetrics {
  std::int64_t steps = 0;
  double distance = 0;           ///< mm travelled
  double meanSpeed = 0;          ///< mm/s, distance over simulated time
  double collisionFraction = 0;  ///< steps touching anything
  double coverage = 0;           ///< fraction of the arena's 50 mm cells visited
  double meanAbsTurnRate = 0;    ///< deg/s, mean |heading change| per second
  double netTurns = 0;           ///< signed net heading change, revolutions (+ counter-clockwise)
  double turnConsistency = 0;    ///< |net heading change| / total |heading change|, 0..1
  double hardTurnFraction = 0;   ///< steps turning faster than kHardTurnDegPerS
  double forwardFraction = 0;    ///< steps moving forward along the heading
  double backwardFraction = 0;   ///< steps moving backward
  double stillFraction = 0;      ///< steps moving less than kMoveEpsMm either way
  double reversalsPerMinute = 0;  ///< forward <-> backward switches per simulated minute
  double meanIrSum = 0;          ///< mean of s0+...+s7 (0..8184)
  double litFraction = 0;        ///< steps with l0+...+l7 below kLitSum (in the light)
  double meanClearance = 0;      ///< mm from the body to the nearest surface, capped at kClearanceHorizonMm
  double wallBandFraction = 0;   ///< steps not touching, within kWallBandMm of a surface
  Sensitivity ir;                ///< response to IR patterns (light as observed)
  Sensitivity light;             ///< response to light patterns (IR as observed)
};

inline constexpr double kHardTurnDegPerS = 90;   ///< "turning hard" (spinning: 173 deg/s at ±10)
inline constexpr double kMoveEpsMm = 0.5;        ///< per-step motion below this is "still"
inline constexpr int kLitSum = 3800;             ///< light sum below this is "in the light" (dark: 4000)
inline constexpr double kClearanceHorizonMm = 200;
inline constexpr double kWallBandMm = 40;        ///< within IR reach of a surface

/// A run's summary (as `kgp sim` reports it) and the behaviour metrics of its first robot.
struct BehaviourReport {
  sim::SimSummary summary;
  BehaviourMetrics metrics;
};

/// Runs `steps` steps like sim::RunSimulation (controllers[i] drives robot i; robot 0 is
/// measured) and measures robot 0; `probe` is a second instance of controllers[0] (see the
/// file comment). `also`, if given, observes every step too.
BehaviourReport MeasureBehaviour(sim::World& world, std::vector<std::unique_ptr<sim::Controller>>& controllers,
                                 sim::Controller& probe, std::int64_t steps, sim::StepObserver* also = nullptr);

/// The rules' thresholds (docs/behaviour.md explains each value).
struct BehaviourThresholds {
  double sensitive = 0.05;          ///< Sensitivity::changedFraction at least this: uses the sensors
  double moving = 10;               ///< mm/s mean speed below this: stays in place
  double backAndForth = 30;         ///< reversals per minute: "back and forth" (reasons only)
  double circling = 0.8;            ///< turn consistency: "circles" (reasons only)
  // Obstacle avoidance.
  double obstacleBlindCollisions = 0.5;  ///< a sensing robot pinned this often is no better than blind
  double obstacleCoverage = 0.12;   ///< coverage below this: in place
  double obstacleFewCollisions = 0.05;
  double obstacleForward = 0.6;
  // Wall following.
  double wallCoverage = 0.08;       ///< coverage below this: in place
  double wallBandCrude = 0.2;       ///< beside a wall less often than this: wanders
  double wallCrudeCollisions = 0.2; ///< touching more often than this: bounces
  double wallBand = 0.6;            ///< Type 3: at least this share of steps beside a wall
  double wallFewCollisions = 0.05;
  double wallForward = 0.7;
  // Light avoidance.
  double lightCoverage = 0.15;      ///< coverage below this: in place
  double lightDark = 0.1;           ///< Type 3: lit at most this share of steps
  double lightForward = 0.6;
};

/// A behaviour type with the rule that decided it.
struct Behaviour {
  int type = 0;        ///< 1, 2 or 3; 0 when not classified (TaskKind::kNone)
  std::string reason;  ///< the deciding rule in words, e.g. "blind: ignores IR"
};

/// A behaviour type in a few plain words for `task`, e.g. "purposeful: avoids obstacles and
/// explores" for Type 3 of obstacle avoidance; "" for type 0 or TaskKind::kNone.
const char* BehaviourTypeWords(TaskKind task, int type);

/// Classifies measured metrics for a task (rules in docs/behaviour.md).
Behaviour ClassifyBehaviour(TaskKind task, const BehaviourMetrics& m, const BehaviourThresholds& t = {});

/// One test world's result in ClassifyChampion().
struct WorldBehaviour {
  std::string world;  ///< the world's name
  BehaviourMetrics metrics;
  Behaviour behaviour;
};

struct ChampionBehaviour {
  int type = 0;  ///< the lowest type over the worlds (0 for TaskKind::kNone)
  std::vector<WorldBehaviour> worlds;
};

/// Control steps of a classification (the thresholds below assume it).
inline constexpr std::int64_t kClassifySteps = 2000;

/// Watches ClassifyChampion's run on each test world (TestChampion records fitness and path
/// this way): called with each world, in order, before its first step; returns
/// the observer of that world's steps (null: none), which the caller owns and keeps alive
/// until ClassifyChampion returns. Observing does not change the run.
using TestWorldObserver = std::function<sim::StepObserver*(const sim::World& world)>;

/// Classifies a program of the experiment's method (with its parameters and motor divisor) on
/// each of the experiment's test worlds (the training world if there are none) for `steps`
/// steps (the thresholds assume 2000) with noise seed `seed`; other robots run the experiment's
/// `others` controller. The overall type is the worst over the worlds. False with errors if
/// the program is invalid or a world has no robot. `observe`, if given, watches each world.
bool ClassifyChampion(const ExperimentDef& def, const std::string& programText, std::int64_t steps,
                      std::uint64_t seed, ChampionBehaviour* out, base::Diagnostics* errors,
                      const TestWorldObserver& observe = nullptr);

/// The metrics as JSON (keys in docs/behaviour.md).
base::Json MetricsToJson(const BehaviourMetrics& m);
/// {"task", "type", "reason", "metrics"}.
base::Json BehaviourToJson(TaskKind task, const Behaviour& b, const BehaviourMetrics& m);
/// A few readable lines: the type and the metrics behind it.
std::string BehaviourToText(TaskKind task, const Behaviour& b, const BehaviourMetrics& m);

}  // namespace kgp::exp

#endif
