// The on-line steady-state tournament of the paper (docs/evolution.md): there are no separate
// fitness cases and no resets; the robot learns while it travels.
//
// Per tournament: draw `tournament` distinct individuals; each in turn drives the world's first
// robot from where it is for `stepsPerEval` control steps (read sensors -> run program -> motors
// -> step the world) and scores the task's fitness script on each step's motors and the
// sensors read after it (averaged); the two best are copied over the two worst and varied.
// One generation = population / 2 tournaments. Other robots run fixed controllers.
#ifndef KGP_EXP_EVOLUTION_H
#define KGP_EXP_EVOLUTION_H

#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "core/base/json.h"
#include "core/base/rng.h"
#include "core/fitness/fitness.h"
#include "core/gp/method.h"
#include "core/exp/stats.h"
#include "core/sim/controller.h"
#include "core/sim/world.h"

namespace kgp::exp {

struct EvolutionParams {
  int population = 100;
  int tournament = 4;        ///< individuals per tournament (>= 4: two winners, two losers)
  int stepsPerEval = 1;      ///< control steps each contestant drives
  int motorDivisor = 1;      ///< motor command = clamp(output / divisor, ±max command)
  bool rescue = false;       ///< relocate a robot that makes no progress
  int rescueSteps = 300;     ///< ... for this many control steps
  double rescueDistanceMm = 30;  ///< "no progress": it stayed within this distance
  /// What the fitness script's m1, m2 are: the commands (the paper) or, when true, the wheel
  /// speeds the body's actual motion implies (a robot pressed against a wall earns nothing).
  bool measuredMotors = false;
  /// The champion (see Evolution::Champion) never loses a tournament: if it ranks among the
  /// two worst, it takes the second winner's place and that contestant is replaced instead.
  bool elitism = false;
};

/// Where the on-line loop is, for displays: the tournament under way, the contestant driving
/// and how far its evaluation has got. Between tournaments (and before the first step of a
/// generation) contestant and step are 0 and individual is -1.
struct EvolutionMoment {
  int tournament = 0, tournaments = 0;  ///< tournaments finished in this generation, per generation
  int contestant = 0, contestants = 0;  ///< the one driving (0-based) of the tournament's
  int individual = -1;                  ///< its index in the population
  int step = 0, steps = 0;              ///< its control steps done, of steps_per_eval
  double fitnessSoFar = 0;              ///< the mean of its step fitness so far (0 before a step)
};

/// A tournament contestant and the fitness of its evaluation.
struct Contestant {
  int index;
  double fitness;
};
/// Elitism: if `champion` ranks among the two worst of `ranked` (best first), it moves to
/// second place, so the two contestants below it are the ones replaced.
void SpareChampion(int champion, std::vector<Contestant>* ranked);

/// The fixed sensor vectors on which standardised fitness is measured (one per case).
struct StandardCase {
  gp::ProgramInputs sensors;
};

/// What the fitness script sees after a step of a robot in state `r` (m1, m2: the commands,
/// or the measured wheel speeds when `measuredMotors`).
fitness::FitnessInputs FitnessInputsFor(const sim::RobotState& r, bool measuredMotors = false);
/// Fitness figures stay finite: a sum or mean of (finite) fitness values that overflows is
/// clamped to ±DBL_MAX and NaN (inf − inf) reads as the worst fitness, so statistics, records
/// and snapshots never hold inf or NaN (JSON cannot carry them, and a snapshot holding them
/// could not be resumed). Values that never overflow pass unchanged, bit for bit.
double SaturateFitness(double x);
/// What a program reads from a robot's sensors.
gp::ProgramInputs ProgramInputsFor(const sim::SensorReadings& r);
static_assert(std::extent_v<decltype(gp::ProgramInputs::s)> == sim::kSensorCount &&
                  std::extent_v<decltype(gp::ProgramInputs::l)> == sim::kSensorCount,
              "a program reads every IR and every light sensor of the robot: one input each");

/// Turns a program's raw outputs into a motor command (units).
sim::MotorCommand ScaleOutputs(const gp::ProgramOutputs& out, int divisor, double maxCommand);

class Evolution {
 public:
  /// `method`, `world`, `fitness` and the controllers of robots 1.. must outlive this object.
  /// `seed` drives selection and rescue (the world has its own streams).
  Evolution(const EvolutionParams& params, gp::Method* method, sim::World* world, const fitness::Program* fitness,
            std::vector<StandardCase> standardCases, std::vector<sim::Controller*> others, std::uint64_t seed);

  /// A fresh random population (call once before the first generation).
  void Initialize();
  /// Runs one generation (the rest of the current one, if RunSteps began it) and returns its
  /// statistics row.
  Stats RunGeneration();
  /// Advances by at most `maxSteps` control steps of the evolved robot (>= 1), stopping early
  /// at the end of a generation. Returns true when a generation finished, with its statistics
  /// in *finished. Any slicing gives the same run as RunGeneration; the world may be edited
  /// between calls. `stepsTaken` (may be null) receives the control steps made.
  bool RunSteps(int maxSteps, Stats* finished, int* stepsTaken = nullptr);
  /// Tournaments completed in the current generation, and per generation.
  int TournamentsDone() const { return pending_.tournament; }
  int TournamentsPerGeneration() const { return params_.population / 2; }
  /// Generations completed so far.
  int Generation() const { return generation_; }
  /// Where the loop is now (read-only; displays only).
  EvolutionMoment Moment() const;

  /// Standardised fitness of individual i: the fitness script's mean over the standard cases.
  double StandardizedFitness(int index);
  /// The current champion: the individual with the best mean fitness over its own
  /// evaluations, among those evaluated at least kChampionEvaluations times (or, failing
  /// that, at least once). Single on-line evaluations are too noisy to crown a champion.
  int Champion() const;
  static constexpr int kChampionEvaluations = 3;
  /// Non-finite fitness values met so far, with the first one explained.
  const fitness::NonFiniteReport& NonFinite() const { return nonFinite_; }

  /// Everything needed to continue the run exactly (taken between generations): the loop's
  /// own state, the world's, the population (Method::Save) and the other robots' controllers.
  base::Json SaveState() const;
  /// Restores SaveState() output (the object at JSON path `path`), which must be at generation
  /// `generation` (the caller's records say so) and hold evolution.population individuals.
  /// All or nothing: false, with errors naming JSON paths under `path` and saying what was
  /// expected, and this object, its method, its world and its controllers unchanged, if any
  /// part of it is wrong. A generation that RunSteps had begun is dropped on success.
  bool RestoreState(const base::Json& state, const std::string& path, int generation, base::Diagnostics* errors);

 private:
  // The generation in progress, so that RunSteps can stop after any control step.
  struct Pending {
    bool active = false;
    Stats stats;
    double fitnessSum = 0;
    int evaluations = 0;
    int tournament = 0;                   // tournaments finished
    std::vector<Contestant> contestants;  // drawn for the current tournament (empty: none yet)
    std::size_t contestant = 0;           // the one driving now
    int step = 0;                         // its steps done
    double stepSum = 0;                   // its fitness summed over those steps
  };

  double EvaluateStep(int index, Stats* stats);
  void DrawContestants();
  void ScoreContestant(Contestant* c);
  void BreedTournament();
  void StepOthers();
  void MaybeRescue(Stats* stats);
  void FinishGeneration(Stats* stats);
  base::Json RecordsJson() const;
  struct StagedState;  // a checked SaveState() document (evolution.cpp)
  bool StageState(const base::Json& state, const std::string& path, int generation, base::Diagnostics* errors,
                  StagedState* out);
  void ReadRecords(base::ObjectReader* parent, StagedState* out) const;
  void ReadControllers(base::ObjectReader* parent, StagedState* out);
  bool CheckPopulationSize(const base::Json& method, const std::string& path, base::Diagnostics* errors) const;
  void ApplyState(StagedState&& staged);

  EvolutionParams params_;
  gp::Method* method_;
  sim::World* world_;
  const fitness::Program* fitness_;
  std::vector<StandardCase> cases_;
  std::vector<sim::Controller*> others_;
  base::Rng selection_;
  base::Rng rescueRng_;
  int generation_ = 0;
  fitness::NonFiniteReport nonFinite_;
  sim::Vec2 rescueAnchor_;
  std::int64_t rescueSince_ = 0;  // step count when the robot was last at rescueAnchor_
  // Each individual's evaluations since it was born (reset when a child takes its slot).
  struct Record {
    double sum = 0;
    int count = 0;
  };
  std::vector<Record> records_;
  Pending pending_;
};

}  // namespace kgp::exp

#endif
