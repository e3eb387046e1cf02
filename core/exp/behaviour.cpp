#include "core/exp/behaviour.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/base/assert.h"
#include "core/base/det_math.h"
#include "core/exp/controller_file.h"
#include "core/exp/experiment.h"

// [SECTION] probes
// [SECTION] measuring
// [SECTION] rules
// [SECTION] champions
// [SECTION] output

namespace kgp::exp {
namespace {

// [SECTION] probes --------------------------------------------------------------------------------

struct Reading {
  int sensor;
  std::int32_t value;
};

// One sensor pattern: the listed sensors set, the others at the baseline (IR 0, light 500);
// a pattern of fewer than four readings repeats one to fill the array.
struct Pattern {
  Reading readings[4];
};

// Near obstacles (IR) and a near lamp (light) ahead, on the left, on the right, behind. The
// values are what the sensors read about 20 mm from a wall / 50 mm from a lamp.
// ORDER: ahead, left, right, behind (kLeft and kRight index the steering comparison).
constexpr int kLeft = 1, kRight = 2, kPatternCount = 4;
constexpr Pattern kIrPatterns[kPatternCount] = {
    {{{1, 400}, {2, 900}, {3, 900}, {4, 400}}},
    {{{0, 900}, {1, 700}, {2, 300}, {0, 900}}},
    {{{5, 900}, {4, 700}, {3, 300}, {5, 900}}},
    {{{6, 900}, {7, 900}, {6, 900}, {7, 900}}},
};
constexpr Pattern kLightPatterns[kPatternCount] = {
    {{{1, 250}, {2, 100}, {3, 100}, {4, 250}}},
    {{{0, 100}, {1, 150}, {2, 300}, {0, 100}}},
    {{{5, 100}, {4, 150}, {3, 300}, {5, 100}}},
    {{{6, 100}, {7, 100}, {6, 100}, {7, 100}}},
};
constexpr double kChangedUnits = 0.5;  // smaller command differences are not a response
// The probes ask 10 questions per probed step, most of a measurement's cost: every 4th step is
// probed (500 of the default 2000), which samples the same fractions at a third of the cost.
constexpr std::int64_t kProbeEverySteps = 4;

// The IR or the light readings of a sensor vector.
std::int32_t* Channel(sim::SensorReadings& s, bool ir) { return ir ? s.ir : s.light; }

// Accumulates a Sensitivity over probed steps.
class SensitivityMeter {
 public:
  // `ask` answers the command for one sensor vector; `ir` selects the modality the patterns
  // replace in the observed vector (the other one stays as observed).
  template <class Ask>
  void Probe(const Ask& ask, const sim::SensorReadings& observed, bool ir) {
    sim::SensorReadings base = observed;
    for (int i = 0; i < sim::kSensorCount; ++i) Channel(base, ir)[i] = ir ? 0 : sim::kLightDark;
    const sim::MotorCommand free = ask(base);
    double largest = 0, turn[kPatternCount] = {};
    for (int p = 0; p < kPatternCount; ++p) {
      sim::SensorReadings s = base;
      for (const Reading& r : (ir ? kIrPatterns : kLightPatterns)[p].readings) Channel(s, ir)[r.sensor] = r.value;
      const sim::MotorCommand c = ask(s);
      largest = std::fmax(largest, std::fmax(std::fabs(c.left - free.left), std::fabs(c.right - free.right)));
      turn[p] = c.right - c.left;  // > 0 turns left (counter-clockwise)
    }
    ++probes_;
    changed_ += largest >= kChangedUnits;
    response_ += largest;
    away_ += turn[kLeft] < turn[kRight] - kChangedUnits;
  }

  Sensitivity Result() const {
    if (probes_ == 0) return {};
    const double n = static_cast<double>(probes_);
    return {changed_ / n, response_ / n, away_ / n};
  }

 private:
  std::int64_t probes_ = 0, changed_ = 0, away_ = 0;
  double response_ = 0;
};

// [SECTION] measuring -----------------------------------------------------------------------------

// Watches robot 0 step by step: motion, turning, sensors, clearance, and the probes.
class BehaviourObserver final : public sim::StepObserver {
 public:
  BehaviourObserver(sim::World& world, sim::Controller& driver, sim::Controller& probe, std::int64_t steps,
                    sim::StepObserver* also)
      : world_(world), driver_(driver), probe_(probe), steps_(steps), also_(also) {
    const sim::RobotState& r = world.Robot(world.RobotAt(0));
    last_ = r.pose;
    ProbeAll(r.sensors);
  }

  void AfterStep(std::int64_t step, std::size_t robot, const sim::RobotState& state) override {
    if (also_) also_->AfterStep(step, robot, state);
    if (robot != 0) return;
    Motion(state);
    Senses(state);
    if (step < steps_ && step % kProbeEverySteps == 0) ProbeAll(state.sensors);  // what it reads next
  }

  BehaviourMetrics Result(const sim::RobotSummary& summary, double stepSeconds) const;

 private:
  void Motion(const sim::RobotState& r) {
    double sin = 0, cos = 0;
    base::SinCos(last_.heading, &sin, &cos);
    const double along = (r.pose.pos.x - last_.pos.x) * cos + (r.pose.pos.y - last_.pos.y) * sin;
    const double turn = base::WrapAngle(r.pose.heading - last_.heading);
    last_ = r.pose;
    absTurn_ += std::fabs(turn);
    netTurn_ += turn;
    hardTurns_ += std::fabs(turn) * base::kRadToDeg > kHardTurnDegPerS * world_.StepSeconds();
    const int dir = along > kMoveEpsMm ? 1 : along < -kMoveEpsMm ? -1 : 0;
    forward_ += dir > 0;
    backward_ += dir < 0;
    if (dir != 0 && lastDir_ != 0 && dir != lastDir_) ++reversals_;
    if (dir != 0) lastDir_ = dir;
  }

  void Senses(const sim::RobotState& r) {
    std::int64_t ir = 0, light = 0;
    for (int i = 0; i < sim::kSensorCount; ++i) {
      ir += r.sensors.ir[i];
      light += r.sensors.light[i];
    }
    irSum_ += static_cast<double>(ir);
    lit_ += light < kLitSum;
    const double clearance = world_.ClearanceAt(world_.RobotAt(0), r.pose.pos, kClearanceHorizonMm);
    clearance_ += std::fmax(clearance, 0.0);
    wallBand_ += !r.collided && clearance <= kWallBandMm;
    ++count_;
  }

  void ProbeAll(const sim::SensorReadings& observed) {
    const std::vector<double> state = driver_.SaveState();
    auto ask = [&](const sim::SensorReadings& s) {
      probe_.RestoreState(state);
      return probe_.Step(s);
    };
    ir_.Probe(ask, observed, true);
    light_.Probe(ask, observed, false);
  }

  sim::World& world_;
  sim::Controller& driver_;
  sim::Controller& probe_;
  std::int64_t steps_;
  sim::StepObserver* also_;
  sim::Pose last_;
  int lastDir_ = 0;
  double absTurn_ = 0, netTurn_ = 0, irSum_ = 0, clearance_ = 0;
  std::int64_t count_ = 0, hardTurns_ = 0, forward_ = 0, backward_ = 0, reversals_ = 0, lit_ = 0, wallBand_ = 0;
  SensitivityMeter ir_, light_;
};

BehaviourMetrics BehaviourObserver::Result(const sim::RobotSummary& summary, double stepSeconds) const {
  BehaviourMetrics m;
  m.steps = count_;
  m.distance = summary.distance;
  m.coverage = summary.coverage;
  m.ir = ir_.Result();
  m.light = light_.Result();
  if (count_ == 0) return m;
  const double n = static_cast<double>(count_), seconds = n * stepSeconds;
  m.meanSpeed = summary.distance / seconds;
  m.collisionFraction = static_cast<double>(summary.collisions) / n;
  m.meanAbsTurnRate = absTurn_ * base::kRadToDeg / seconds;
  m.netTurns = netTurn_ / (2 * base::kPi);
  m.turnConsistency = absTurn_ > 0 ? std::fabs(netTurn_) / absTurn_ : 0;
  m.hardTurnFraction = hardTurns_ / n;
  m.forwardFraction = forward_ / n;
  m.backwardFraction = backward_ / n;
  m.stillFraction = (n - forward_ - backward_) / n;
  m.reversalsPerMinute = reversals_ * 60.0 / seconds;
  m.meanIrSum = irSum_ / n;
  m.litFraction = lit_ / n;
  m.meanClearance = clearance_ / n;
  m.wallBandFraction = wallBand_ / n;
  return m;
}

}  // namespace

BehaviourReport MeasureBehaviour(sim::World& world, std::vector<std::unique_ptr<sim::Controller>>& controllers,
                                 sim::Controller& probe, std::int64_t steps, sim::StepObserver* also) {
  KGP_ASSERT(world.RobotCount() > 0 && controllers.size() == world.RobotCount());
  KGP_ASSERT(&probe != controllers[0].get());  // probing the driver would change the run
  BehaviourObserver observer(world, *controllers[0], probe, steps, also);
  BehaviourReport report;
  report.summary = sim::RunSimulation(world, controllers, steps, &observer);
  report.metrics = observer.Result(report.summary.robots[0], world.StepSeconds());
  return report;
}

// [SECTION] rules ---------------------------------------------------------------------------------

namespace {

std::string Percent(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f%%", 100 * fraction);
  return buf;
}

Behaviour Blind(const char* sensors, const Sensitivity& s) {
  return {1, std::string("blind: ") + sensors + " changes the command in " + Percent(s.changedFraction) +
                 " of steps"};
}

// A robot that does not travel: too slow, or staying within a small part of the arena.
bool InPlace(const BehaviourMetrics& m, const BehaviourThresholds& t, double coverage) {
  return m.meanSpeed < t.moving || m.coverage < coverage;
}

// How a robot that does not travel moves.
std::string InPlaceKind(const BehaviourMetrics& m, const BehaviourThresholds& t) {
  std::string kind = m.reversalsPerMinute >= t.backAndForth ? "moves back and forth in place"
                     : m.turnConsistency >= t.circling      ? "circles in place"
                                                            : "stays in place";
  return kind + " (coverage " + Percent(m.coverage) + ")";
}

Behaviour ClassifyObstacle(const BehaviourMetrics& m, const BehaviourThresholds& t) {
  if (m.ir.changedFraction < t.sensitive) return Blind("IR", m.ir);
  if (m.collisionFraction >= t.obstacleBlindCollisions)
    return {1, "pinned: touching in " + Percent(m.collisionFraction) + " of steps although it senses IR"};
  if (InPlace(m, t, t.obstacleCoverage)) return {2, "crude: senses IR but " + InPlaceKind(m, t)};
  if (m.collisionFraction > t.obstacleFewCollisions)
    return {2, "crude: bounces off obstacles, touching in " + Percent(m.collisionFraction) + " of steps"};
  if (m.forwardFraction < t.obstacleForward)
    return {2, "crude: forward in only " + Percent(m.forwardFraction) + " of steps (forward-backup)"};
  return {3, "avoids: touching in " + Percent(m.collisionFraction) + " of steps, coverage " + Percent(m.coverage) +
                 ", forward " + Percent(m.forwardFraction)};
}

Behaviour ClassifyWall(const BehaviourMetrics& m, const BehaviourThresholds& t) {
  if (m.ir.changedFraction < t.sensitive) return Blind("IR", m.ir);
  const std::string band = "beside a wall in " + Percent(m.wallBandFraction) + " of steps";
  const std::string touching = ", touching in " + Percent(m.collisionFraction);
  if (InPlace(m, t, t.wallCoverage)) return {1, "poor: " + InPlaceKind(m, t)};
  if (m.wallBandFraction < t.wallBandCrude) return {1, "poor: " + band + " (wanders)"};
  if (m.collisionFraction > t.wallCrudeCollisions) return {1, "poor: bounces off walls" + touching + " of steps"};
  if (m.wallBandFraction >= t.wallBand && m.collisionFraction <= t.wallFewCollisions &&
      m.forwardFraction >= t.wallForward)
    return {3, "follows: " + band + touching};
  return {2, "imperfect: " + band + touching + ", forward " + Percent(m.forwardFraction)};
}

Behaviour ClassifyLight(const BehaviourMetrics& m, const BehaviourThresholds& t) {
  if (m.light.changedFraction < t.sensitive) return Blind("light", m.light);
  const std::string lit = "in the light in " + Percent(m.litFraction) + " of steps";
  if (InPlace(m, t, t.lightCoverage)) return {2, "crude: senses light but " + InPlaceKind(m, t) + ", " + lit};
  if (m.litFraction > t.lightDark || m.forwardFraction < t.lightForward)
    return {2, "crude: " + lit + ", forward " + Percent(m.forwardFraction)};
  return {3, "avoids light: " + lit + ", coverage " + Percent(m.coverage)};
}

}  // namespace

const char* BehaviourTypeWords(TaskKind task, int type) {
  static const char* const kWords[kTaskKindCount][3] = {
      {"", "", ""},
      {"blind: drives without using its sensors", "reactive: uses its sensors, but crudely (bounces, dithers)",
       "purposeful: avoids obstacles and explores"},
      {"blind: no wall to follow (wanders, circles or bounces)", "reactive: follows walls, unevenly",
       "purposeful: follows walls without touching them"},
      {"blind: does not use its light sensors", "reactive: avoids light unevenly, or circles",
       "purposeful: finds the dark and travels in it"},
  };  // ORDER: TaskKind
  if (type < 1 || type > 3) return "";
  return kWords[static_cast<int>(task)][type - 1];
}

Behaviour ClassifyBehaviour(TaskKind task, const BehaviourMetrics& m, const BehaviourThresholds& t) {
  switch (task) {
    case TaskKind::kObstacle: return ClassifyObstacle(m, t);
    case TaskKind::kWall: return ClassifyWall(m, t);
    case TaskKind::kLight: return ClassifyLight(m, t);
    case TaskKind::kNone:
    case TaskKind::kCount: break;
  }
  return {0, "no behaviour types for this task"};
}

// [SECTION] champions -----------------------------------------------------------------------------

bool ClassifyChampion(const ExperimentDef& def, const std::string& programText, std::int64_t steps,
                      std::uint64_t seed, ChampionBehaviour* out, base::Diagnostics* errors,
                      const TestWorldObserver& observe) {
  ControllerDef program;
  program.method = def.method;
  program.params = def.methodParams;
  program.motorDivisor = def.evolution.motorDivisor;
  program.program = programText;
  ChampionBehaviour result;
  std::vector<const sim::WorldDef*> worlds;
  for (const sim::WorldDef& w : def.testWorlds) worlds.push_back(&w);
  if (worlds.empty()) worlds.push_back(&def.world);
  for (const sim::WorldDef* w : worlds) {
    if (w->robots.empty()) {
      errors->push_back(base::PathError("/test_worlds", "world '" + w->name + "' has no robot to drive"));
      return false;
    }
    std::vector<std::unique_ptr<sim::Controller>> controllers;
    controllers.push_back(MakeProgramController(program, w->khepera.maxCommand, errors));
    std::unique_ptr<sim::Controller> probe = MakeProgramController(program, w->khepera.maxCommand, errors);
    if (!controllers[0] || !probe) return false;
    sim::World world(*w, seed);
    while (controllers.size() < world.RobotCount()) controllers.push_back(MakeOtherController(def.others));
    sim::StepObserver* also = observe ? observe(world) : nullptr;
    const BehaviourMetrics m = MeasureBehaviour(world, controllers, *probe, steps, also).metrics;
    result.worlds.push_back({w->name, m, ClassifyBehaviour(def.task.behaviour, m)});
    const int type = result.worlds.back().behaviour.type;
    result.type = result.worlds.size() == 1 ? type : std::min(result.type, type);
  }
  *out = std::move(result);
  return true;
}

// [SECTION] output --------------------------------------------------------------------------------

namespace {

base::Json SensitivityToJson(const Sensitivity& s) {
  return {{"changed_fraction", s.changedFraction},
          {"mean_response", s.meanResponse},
          {"steer_away_fraction", s.steerAwayFraction}};
}

}  // namespace

base::Json MetricsToJson(const BehaviourMetrics& m) {
  return {{"steps", m.steps},
          {"distance_mm", m.distance},
          {"mean_speed_mm_s", m.meanSpeed},
          {"collision_fraction", m.collisionFraction},
          {"coverage", m.coverage},
          {"mean_abs_turn_deg_s", m.meanAbsTurnRate},
          {"net_turns", m.netTurns},
          {"turn_consistency", m.turnConsistency},
          {"hard_turn_fraction", m.hardTurnFraction},
          {"forward_fraction", m.forwardFraction},
          {"backward_fraction", m.backwardFraction},
          {"still_fraction", m.stillFraction},
          {"reversals_per_min", m.reversalsPerMinute},
          {"mean_ir_sum", m.meanIrSum},
          {"lit_fraction", m.litFraction},
          {"mean_clearance_mm", m.meanClearance},
          {"wall_band_fraction", m.wallBandFraction},
          {"ir_sensitivity", SensitivityToJson(m.ir)},
          {"light_sensitivity", SensitivityToJson(m.light)}};
}

base::Json BehaviourToJson(TaskKind task, const Behaviour& b, const BehaviourMetrics& m) {
  return {{"task", TaskKindName(task)}, {"type", b.type}, {"reason", b.reason}, {"metrics", MetricsToJson(m)}};
}

std::string BehaviourToText(TaskKind task, const Behaviour& b, const BehaviourMetrics& m) {
  char buf[512];
  std::string out;
  if (b.type > 0) std::snprintf(buf, sizeof buf, "behaviour (%s): Type %d, %s\n", TaskKindName(task), b.type, b.reason.c_str());
  else std::snprintf(buf, sizeof buf, "behaviour (%s): not classified\n", TaskKindName(task));
  out += buf;
  std::snprintf(buf, sizeof buf,
                "  motion: speed %.1f mm/s, forward %.0f%%, backward %.0f%%, still %.0f%%, %.1f reversals/min\n"
                "  turning: %.1f deg/s mean, net %.2f turns, consistency %.2f, hard turns %.0f%%\n"
                "  space: touching %.1f%%, coverage %.1f%%, clearance %.0f mm, beside a wall %.0f%%, lit %.0f%%, "
                "IR sum %.0f\n",
                m.meanSpeed, 100 * m.forwardFraction, 100 * m.backwardFraction, 100 * m.stillFraction,
                m.reversalsPerMinute, m.meanAbsTurnRate, m.netTurns, m.turnConsistency, 100 * m.hardTurnFraction,
                100 * m.collisionFraction, 100 * m.coverage, m.meanClearance, 100 * m.wallBandFraction,
                100 * m.litFraction, m.meanIrSum);
  out += buf;
  std::snprintf(buf, sizeof buf,
                "  sensing: IR changes the command in %.0f%% of steps (mean %.1f units, steers away %.0f%%), "
                "light in %.0f%% (mean %.1f units, steers away %.0f%%)\n",
                100 * m.ir.changedFraction, m.ir.meanResponse, 100 * m.ir.steerAwayFraction,
                100 * m.light.changedFraction, m.light.meanResponse, 100 * m.light.steerAwayFraction);
  return out + buf;
}

}  // namespace kgp::exp
