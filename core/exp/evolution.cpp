#include "core/exp/evolution.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "core/base/assert.h"
#include "core/base/det_math.h"
#include "core/gp/entropy.h"

namespace kgp::exp {
double SaturateFitness(double x) {
  constexpr double kMax = std::numeric_limits<double>::max();
  if (std::isnan(x)) return fitness::kWorstFitness;
  return x > kMax ? kMax : (x < -kMax ? -kMax : x);
}


void SpareChampion(int champion, std::vector<Contestant>* ranked) {
  auto it = std::find_if(ranked->begin(), ranked->end(), [champion](const Contestant& c) { return c.index == champion; });
  if (it == ranked->end() || it - ranked->begin() < static_cast<std::ptrdiff_t>(ranked->size()) - 2) return;
  std::rotate(ranked->begin() + 1, it, it + 1);  // the champion becomes the second winner
}

gp::ProgramInputs ProgramInputsFor(const sim::SensorReadings& r) {
  gp::ProgramInputs in;
  for (int i = 0; i < sim::kSensorCount; ++i) {
    in.s[i] = r.ir[i];
    in.l[i] = r.light[i];
  }
  return in;
}

fitness::FitnessInputs FitnessInputsFor(const sim::RobotState& r, bool measuredMotors) {
  fitness::FitnessInputs in;
  in.m1 = measuredMotors ? r.measuredMotors[0] : r.command.left;
  in.m2 = measuredMotors ? r.measuredMotors[1] : r.command.right;
  for (int i = 0; i < sim::kSensorCount; ++i) {
    in.s[i] = r.sensors.ir[i];
    in.l[i] = r.sensors.light[i];
  }
  in.collided = r.collided ? 1 : 0;
  in.speed = 0.5 * (r.wheelSpeed[0] + r.wheelSpeed[1]);
  in.x = r.pose.pos.x;
  in.y = r.pose.pos.y;
  in.heading = r.pose.heading * base::kRadToDeg;
  return in;
}

sim::MotorCommand ScaleOutputs(const gp::ProgramOutputs& out, int divisor, double maxCommand) {
  auto scale = [&](std::int32_t v) {
    double m = static_cast<double>(divisor > 1 ? v / divisor : v);  // integer division toward zero
    return m < -maxCommand ? -maxCommand : (m > maxCommand ? maxCommand : m);
  };
  return {scale(out.m1), scale(out.m2)};
}

Evolution::Evolution(const EvolutionParams& params, gp::Method* method, sim::World* world, const fitness::Program* fitness,
                     std::vector<StandardCase> standardCases, std::vector<sim::Controller*> others,
                     std::uint64_t seed)
    : params_(params),
      method_(method),
      world_(world),
      fitness_(fitness),
      cases_(std::move(standardCases)),
      others_(std::move(others)),
      selection_(base::MakeRng(seed, "evolution.selection")),
      rescueRng_(base::MakeRng(seed, "evolution.rescue")) {
  KGP_ASSERT(world_->RobotCount() >= 1);
  KGP_ASSERT(others_.size() + 1 == world_->RobotCount());
  KGP_ASSERT(params_.tournament >= 4 && params_.tournament <= params_.population);
}

void Evolution::Initialize() {
  method_->Initialize(selection_, params_.population);
  records_.assign(static_cast<std::size_t>(params_.population), Record{});
  generation_ = 0;
  pending_ = Pending{};
  rescueAnchor_ = world_->Robot(world_->RobotAt(0)).pose.pos;
  rescueSince_ = world_->StepCount();
}

void Evolution::StepOthers() {
  for (std::size_t i = 0; i < others_.size(); ++i) {
    sim::RobotId id = world_->RobotAt(i + 1);
    world_->SetMotors(id, others_[i]->Step(world_->Robot(id).sensors));
  }
}

// Relocates the evolved robot to a random free pose after rescueSteps without progress.
void Evolution::MaybeRescue(Stats* stats) {
  sim::RobotId id = world_->RobotAt(0);
  const sim::RobotState& r = world_->Robot(id);
  if (sim::Length(r.pose.pos - rescueAnchor_) > params_.rescueDistanceMm) {
    rescueAnchor_ = r.pose.pos;
    rescueSince_ = world_->StepCount();
    return;
  }
  if (world_->StepCount() - rescueSince_ < params_.rescueSteps) return;
  const sim::Vec2 size = world_->Size();
  const double radius = world_->Khepera().diameter * 0.5;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    double x = base::UniformReal(rescueRng_, radius, size.x - radius);
    double y = base::UniformReal(rescueRng_, radius, size.y - radius);
    double heading = base::UniformReal(rescueRng_, -180, 180);
    if (world_->ClearanceAt(id, {x, y}, 20) < 10) continue;
    world_->SetRobotPose(id, {x, y}, heading);
    ++stats->rescues;
    break;
  }
  rescueAnchor_ = world_->Robot(id).pose.pos;
  rescueSince_ = world_->StepCount();
}

// One control step of individual `index` driving the evolved robot; returns its fitness.
double Evolution::EvaluateStep(int index, Stats* stats) {
  sim::RobotId robot = world_->RobotAt(0);
  const double maxCommand = world_->Khepera().maxCommand;
  gp::ProgramOutputs out = method_->Run(index, ProgramInputsFor(world_->Robot(robot).sensors));
  world_->SetMotors(robot, ScaleOutputs(out, params_.motorDivisor, maxCommand));
  StepOthers();
  world_->Step();
  const sim::RobotState& r = world_->Robot(robot);
  if (r.collided) ++stats->collisions;
  std::int64_t before = nonFinite_.count;
  double fitness = fitness::EvaluateFitness(*fitness_, FitnessInputsFor(r, params_.measuredMotors), &nonFinite_);
  stats->nonFinite += nonFinite_.count - before;
  if (params_.rescue) MaybeRescue(stats);
  return fitness;
}

// Draws the tournament's distinct contestants (a partial Fisher-Yates over the indices).
void Evolution::DrawContestants() {
  std::vector<int> pool(static_cast<std::size_t>(method_->PopulationSize()));
  for (std::size_t i = 0; i < pool.size(); ++i) pool[i] = static_cast<int>(i);
  pending_.contestants.clear();
  for (int k = 0; k < params_.tournament; ++k) {
    std::uint32_t pick = k + base::UniformInt(selection_, static_cast<std::uint32_t>(pool.size() - k));
    std::swap(pool[k], pool[pick]);
    pending_.contestants.push_back({pool[k], 0});
  }
  pending_.contestant = 0;
  pending_.step = 0;
  pending_.stepSum = 0;
}

// A contestant's evaluation is over: its fitness enters the statistics and its record.
void Evolution::ScoreContestant(Contestant* c) {
  Pending& p = pending_;
  c->fitness = SaturateFitness(p.stepSum / params_.stepsPerEval);
  if (p.evaluations == 0 || c->fitness > p.stats.bestFitness) p.stats.bestFitness = c->fitness;
  p.fitnessSum += c->fitness;
  ++p.evaluations;
  Record& record = records_[static_cast<std::size_t>(c->index)];
  record.sum = SaturateFitness(record.sum + c->fitness);
  ++record.count;
}

void Evolution::BreedTournament() {
  std::vector<Contestant>& contestants = pending_.contestants;
  // Best first; ties keep the draw order, so the ranking is the same on every platform.
  std::stable_sort(contestants.begin(), contestants.end(),
                   [](const Contestant& a, const Contestant& b) { return a.fitness > b.fitness; });
  if (params_.elitism) SpareChampion(Champion(), &contestants);
  const std::size_t n = contestants.size();
  gp::BreedingContext context;
  context.winnerFitness[0] = contestants[0].fitness;
  context.winnerFitness[1] = contestants[1].fitness;
  context.loserFitness[0] = contestants[n - 1].fitness;
  context.loserFitness[1] = contestants[n - 2].fitness;
  context.winnerStandardized[0] = StandardizedFitness(contestants[0].index);
  context.winnerStandardized[1] = StandardizedFitness(contestants[1].index);
  method_->Breed(selection_, contestants[0].index, contestants[1].index, contestants[n - 1].index,
                 contestants[n - 2].index, context);
  records_[static_cast<std::size_t>(contestants[n - 1].index)] = Record{};
  records_[static_cast<std::size_t>(contestants[n - 2].index)] = Record{};
  contestants.clear();
}

int Evolution::Champion() const {
  int best = 0;
  double bestMean = 0;
  for (int minimum : {kChampionEvaluations, 1}) {
    bool found = false;
    for (std::size_t i = 0; i < records_.size(); ++i) {
      const Record& r = records_[i];
      if (r.count < minimum) continue;
      double mean = r.sum / r.count;
      if (!found || mean > bestMean) {
        found = true;
        best = static_cast<int>(i);
        bestMean = mean;
      }
    }
    if (found) break;
  }
  return best;
}

double Evolution::StandardizedFitness(int index) {
  const double maxCommand = world_->Khepera().maxCommand;
  double sum = 0;
  for (const StandardCase& c : cases_) {
    sim::MotorCommand m = ScaleOutputs(method_->Run(index, c.sensors), params_.motorDivisor, maxCommand);
    fitness::FitnessInputs in;
    in.m1 = m.left;
    in.m2 = m.right;
    for (int i = 0; i < sim::kSensorCount; ++i) {
      in.s[i] = c.sensors.s[i];
      in.l[i] = c.sensors.l[i];
    }
    in.speed = 0.5 * (m.left + m.right) * world_->Khepera().speedPerUnit;
    sum += fitness::EvaluateFitness(*fitness_, in, nullptr);
  }
  return cases_.empty() ? 0 : SaturateFitness(sum / cases_.size());
}

void Evolution::FinishGeneration(Stats* stats) {
  const int n = method_->PopulationSize();
  std::vector<double> standardized(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) standardized[static_cast<std::size_t>(i)] = StandardizedFitness(i);
  stats->entropy = gp::Entropy(standardized);
  std::vector<int> replaced;
  method_->EndGeneration(selection_, standardized, stats->entropy, &replaced);
  for (int i : replaced) records_[static_cast<std::size_t>(i)] = Record{};
  for (int i = 0; i < n; ++i) {
    gp::Complexity c = method_->Measure(i);
    stats->avgSize += c.size;
    stats->avgSc += c.structural;
    stats->avgEc += c.evaluational;
  }
  stats->avgSize /= n;
  stats->avgSc /= n;
  stats->avgEc /= n;
  stats->method = method_->Stats();
  stats->bestProgram = method_->ProgramText(Champion());
  // A clean physics state at every generation boundary: snapshots taken here resume exactly.
  world_->ResetPhysics();
}

bool Evolution::RunSteps(int maxSteps, Stats* finished, int* stepsTaken) {
  KGP_ASSERT(maxSteps >= 1);
  Pending& p = pending_;
  if (!p.active) {
    p = Pending{};
    p.active = true;
    p.stats.generation = generation_;
  }
  int steps = 0;
  const int tournaments = params_.population / 2;
  while (p.tournament < tournaments && steps < maxSteps) {
    if (p.contestants.empty()) DrawContestants();
    Contestant& c = p.contestants[p.contestant];
    p.stepSum += EvaluateStep(c.index, &p.stats);
    ++steps;
    if (++p.step < params_.stepsPerEval) continue;
    ScoreContestant(&c);
    p.step = 0;
    p.stepSum = 0;
    if (++p.contestant < p.contestants.size()) continue;
    BreedTournament();
    ++p.tournament;
  }
  if (stepsTaken) *stepsTaken = steps;
  if (p.tournament < tournaments) return false;
  p.stats.avgFitness = p.evaluations > 0 ? SaturateFitness(p.fitnessSum / p.evaluations) : 0;
  FinishGeneration(&p.stats);
  ++generation_;
  *finished = std::move(p.stats);
  p = Pending{};
  return true;
}

EvolutionMoment Evolution::Moment() const {
  const Pending& p = pending_;
  EvolutionMoment m;
  m.tournament = p.tournament;
  m.tournaments = TournamentsPerGeneration();
  m.contestants = params_.tournament;
  m.steps = params_.stepsPerEval;
  if (p.contestants.empty() || p.contestant >= p.contestants.size()) return m;
  m.contestant = static_cast<int>(p.contestant);
  m.individual = p.contestants[p.contestant].index;
  m.step = p.step;
  m.fitnessSoFar = p.step > 0 ? p.stepSum / p.step : 0;
  return m;
}

Stats Evolution::RunGeneration() {
  Stats stats;
  while (!RunSteps(1 << 30, &stats)) {
  }
  return stats;
}

// [SECTION] Snapshots -----------------------------------------------------------------------------
//
// RestoreState is all or nothing in three stages. StageState reads and checks everything
// without a lasting change: this object's fields, the world (World::CheckState), the length of
// the saved population and each controller's state (tried and put back). Method::Load, all or
// nothing itself, is then the only step left that can fail; after it, ApplyState commits the
// world, the controllers and this object's fields, none of which can fail any more.

namespace {

using base::Diagnostics;
using base::Json;
using base::ObjectReader;

constexpr int kMaxEvaluations = 1 << 30;  // per record; leaves room to count on

// Controller has no check-only call; trying a state and putting the old one back is exact,
// since a controller's SaveState/RestoreState round trip is.
bool Accepts(sim::Controller* controller, const std::vector<double>& state) {
  const std::vector<double> current = controller->SaveState();
  const bool fits = controller->RestoreState(state);
  const bool back = controller->RestoreState(current);
  KGP_ASSERT(back);
  (void)back;
  return fits;
}

// Diagnostics of a part read on its own (paths from its root), moved under `prefix`.
void AddUnder(const std::string& prefix, Diagnostics inner, Diagnostics* errors) {
  for (base::Diagnostic& d : inner) {
    d.path = prefix + (d.path == "/" ? "" : d.path);
    errors->push_back(std::move(d));
  }
}

}  // namespace

struct Evolution::StagedState {
  int generation = 0;
  base::Rng selection, rescue;
  double rescueAnchor[2] = {};
  std::int64_t rescueSince = 0, nonFinite = 0;
  std::vector<Record> records;
  std::vector<std::vector<double>> controllers;
  const Json* world = nullptr;
  const Json* method = nullptr;
};

Json Evolution::RecordsJson() const {
  Json sums = Json::array(), counts = Json::array();
  for (const Record& r : records_) {
    sums.push_back(r.sum);
    counts.push_back(r.count);
  }
  return {{"sums", sums}, {"counts", counts}};
}

// "records": {"sums": [...], "counts": [...]}, one entry per individual.
void Evolution::ReadRecords(ObjectReader* parent, StagedState* out) const {
  const Json* j = parent->Get("records");
  if (!j) return;
  ObjectReader r(*j, parent->PathOf("records"), parent->Errors());
  if (!r.Ok()) return;
  r.Require("sums");
  r.Require("counts");
  const std::size_t n = static_cast<std::size_t>(params_.population);
  std::vector<double> sums(n, 0.0);
  std::vector<int> counts(n, 0);
  const Json* array = nullptr;
  if (r.Array("sums", n, "fitness sums (one per individual: evolution.population)", &array) && array)
    r.Numbers("sums", n, sums.data());
  if (r.Array("counts", n, "evaluation counts (one per individual: evolution.population)", &array) && array)
    r.Ints("counts", n, counts.data(), 0, kMaxEvaluations);
  out->records.resize(n);
  for (std::size_t i = 0; i < n; ++i) out->records[i] = {sums[i], counts[i]};
}

// "controllers": one state (an array of numbers) per other robot, each one its controller accepts.
void Evolution::ReadControllers(ObjectReader* parent, StagedState* out) {
  const Json* states = nullptr;
  if (!parent->Array("controllers", others_.size(), "controller states (one per robot after the first)", &states) ||
      !states)
    return;
  out->controllers.resize(others_.size());
  for (std::size_t i = 0; i < others_.size(); ++i) {
    const Json& j = (*states)[i];
    const std::string path = base::JoinPath(parent->PathOf("controllers"), i);
    const std::string expected = "expected the state of a " + others_[i]->Name() + " controller";
    std::vector<double>& state = out->controllers[i];
    if (!j.is_array()) {
      parent->Errors()->push_back(base::PathError(path, expected + " (an array of numbers), found " +
                                                            std::string(base::JsonTypeName(j))));
      continue;
    }
    state.assign(j.size(), 0.0);
    const double max = std::numeric_limits<double>::max();
    if (base::ReadNumbers(j, path, state.size(), state.data(), -max, max, parent->Errors()) &&
        !Accepts(others_[i], state))
      parent->Errors()->push_back(base::PathError(path, expected + ", found one it does not accept"));
  }
}

// The loop indexes records and tournaments by evolution.population: the saved population must
// have that many individuals (Method::Load checks everything else about it).
bool Evolution::CheckPopulationSize(const Json& method, const std::string& path, Diagnostics* errors) const {
  auto population = method.is_object() ? method.find("population") : method.end();
  if (!method.is_object() || population == method.end() || !population->is_array() ||
      population->size() == static_cast<std::size_t>(params_.population))
    return true;
  errors->push_back(base::PathError(path + "/population", "expected " + std::to_string(params_.population) +
                                                              " program texts (evolution.population), found " +
                                                              std::to_string(population->size())));
  return false;
}

Json Evolution::SaveState() const {
  Json others = Json::array();
  for (const sim::Controller* c : others_) others.push_back(c->SaveState());
  return {{"generation", generation_},
          {"selection_rng", base::RngToJson(selection_)},
          {"rescue_rng", base::RngToJson(rescueRng_)},
          {"rescue_anchor", {rescueAnchor_.x, rescueAnchor_.y}},
          {"rescue_since", rescueSince_},
          {"nonfinite", nonFinite_.count},
          {"records", RecordsJson()},
          {"world", world_->SaveState()},
          {"method", method_->Save()},
          {"controllers", others}};
}

bool Evolution::StageState(const Json& state, const std::string& path, int generation, Diagnostics* errors,
                           StagedState* out) {
  const std::size_t before = errors->size();
  ObjectReader r(state, path, errors);
  if (!r.Ok()) return false;
  for (const char* key : {"generation", "selection_rng", "rescue_rng", "rescue_anchor", "rescue_since", "nonfinite",
                          "records", "world", "method", "controllers"})
    r.Require(key);
  if (r.Int("generation", &out->generation, 0) && r.Has("generation") && out->generation != generation)
    r.Error("generation", "expected " + std::to_string(generation) +
                              " (the generation of the enclosing document), found " + std::to_string(out->generation));
  r.Generator("selection_rng", &out->selection);
  r.Generator("rescue_rng", &out->rescue);
  r.Numbers("rescue_anchor", 2, out->rescueAnchor);
  r.Int64("rescue_since", &out->rescueSince, 0, base::kMaxExactInteger);
  r.Int64("nonfinite", &out->nonFinite, 0, base::kMaxExactInteger);
  ReadRecords(&r, out);
  ReadControllers(&r, out);
  if ((out->world = r.Get("world"))) world_->CheckState(*out->world, r.PathOf("world"), errors);
  if ((out->method = r.Get("method"))) CheckPopulationSize(*out->method, r.PathOf("method"), errors);
  r.Finish();
  return !base::HasErrorsSince(*errors, before);
}

void Evolution::ApplyState(StagedState&& staged) {
  Diagnostics unexpected;
  const bool restored = world_->RestoreState(*staged.world, "", &unexpected);
  KGP_ASSERT(restored);  // StageState checked it
  (void)restored;
  for (std::size_t i = 0; i < others_.size(); ++i) {
    const bool fits = others_[i]->RestoreState(staged.controllers[i]);
    KGP_ASSERT(fits);
    (void)fits;
  }
  generation_ = staged.generation;
  pending_ = Pending{};
  selection_ = staged.selection;
  rescueRng_ = staged.rescue;
  rescueAnchor_ = {staged.rescueAnchor[0], staged.rescueAnchor[1]};
  rescueSince_ = staged.rescueSince;
  nonFinite_.count = staged.nonFinite;
  records_ = std::move(staged.records);
}

bool Evolution::RestoreState(const Json& state, const std::string& path, int generation, Diagnostics* errors) {
  StagedState staged;
  if (!StageState(state, path, generation, errors, &staged)) return false;
  Diagnostics methodErrors;
  if (!method_->Load(*staged.method, &methodErrors)) {
    AddUnder(base::JoinPath(path, "method"), std::move(methodErrors), errors);
    return false;
  }
  KGP_ASSERT(method_->PopulationSize() == params_.population);
  ApplyState(std::move(staged));
  return true;
}

}  // namespace kgp::exp
