#include "core/exp/evolution.h"

#include <algorithm>
#include <cmath>

#include "core/base/assert.h"
#include "core/base/det_math.h"
#include "core/gp/entropy.h"

namespace kgp::exp {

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
  c->fitness = p.stepSum / params_.stepsPerEval;
  if (p.evaluations == 0 || c->fitness > p.stats.bestFitness) p.stats.bestFitness = c->fitness;
  p.fitnessSum += c->fitness;
  ++p.evaluations;
  Record& record = records_[static_cast<std::size_t>(c->index)];
  record.sum += c->fitness;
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
  return cases_.empty() ? 0 : sum / cases_.size();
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
  p.stats.avgFitness = p.evaluations > 0 ? p.fitnessSum / p.evaluations : 0;
  FinishGeneration(&p.stats);
  ++generation_;
  *finished = std::move(p.stats);
  p = Pending{};
  return true;
}

Stats Evolution::RunGeneration() {
  Stats stats;
  while (!RunSteps(1 << 30, &stats)) {
  }
  return stats;
}

// --- Snapshots --------------------------------------------------------------------------------

namespace {

base::Json RngJson(const base::Rng& rng) {
  base::Rng::State s = rng.GetState();
  return base::Json::array({base::ToHex64(s.state), base::ToHex64(s.increment)});
}

bool RngFrom(const base::Json* j, base::Rng* rng) {
  std::uint64_t a = 0, b = 0;
  if (!j || !j->is_array() || j->size() != 2 || !(*j)[0].is_string() || !(*j)[1].is_string() ||
      !base::ParseHex64((*j)[0].get<std::string>(), &a) || !base::ParseHex64((*j)[1].get<std::string>(), &b))
    return false;
  *rng = base::Rng::FromState({a, b});
  return true;
}

}  // namespace

base::Json Evolution::RecordsJson() const {
  base::Json sums = base::Json::array(), counts = base::Json::array();
  for (const Record& r : records_) {
    sums.push_back(r.sum);
    counts.push_back(r.count);
  }
  return {{"sums", sums}, {"counts", counts}};
}

bool Evolution::RecordsFromJson(const base::Json* j) {
  if (!j || !j->is_object() || j->find("sums") == j->end() || j->find("counts") == j->end()) return false;
  const base::Json& sums = (*j)["sums"];
  const base::Json& counts = (*j)["counts"];
  if (!sums.is_array() || !counts.is_array() || sums.size() != records_.size() || counts.size() != records_.size())
    return false;
  std::vector<Record> records(records_.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (!sums[i].is_number() || !counts[i].is_number_integer() || counts[i].get<int>() < 0) return false;
    records[i] = {sums[i].get<double>(), counts[i].get<int>()};
  }
  records_ = std::move(records);
  return true;
}

base::Json Evolution::SaveState() const {
  base::Json others = base::Json::array();
  for (const sim::Controller* c : others_) others.push_back(c->SaveState());
  return {{"generation", generation_},
          {"selection_rng", RngJson(selection_)},
          {"rescue_rng", RngJson(rescueRng_)},
          {"rescue_anchor", {rescueAnchor_.x, rescueAnchor_.y}},
          {"rescue_since", rescueSince_},
          {"nonfinite", nonFinite_.count},
          {"records", RecordsJson()},
          {"world", world_->SaveState()},
          {"method", method_->Save()},
          {"controllers", others}};
}

bool Evolution::RestoreState(const base::Json& state, base::Diagnostics* errors) {
  auto fail = [&](const std::string& path, const std::string& message) {
    errors->push_back(base::PathError(path, message));
    return false;
  };
  auto get = [&](const char* key) -> const base::Json* {
    auto it = state.find(key);
    return it == state.end() ? nullptr : &*it;
  };
  if (!state.is_object()) return fail("/", "expected an object");
  const base::Json* gen = get("generation");
  const base::Json* anchor = get("rescue_anchor");
  const base::Json* since = get("rescue_since");
  const base::Json* nonFinite = get("nonfinite");
  const base::Json* others = get("controllers");
  base::Rng selection, rescue;
  if (!gen || !gen->is_number_integer() || gen->get<int>() < 0) return fail("/generation", "expected an integer");
  if (!RngFrom(get("selection_rng"), &selection)) return fail("/selection_rng", "expected a generator state");
  if (!RngFrom(get("rescue_rng"), &rescue)) return fail("/rescue_rng", "expected a generator state");
  if (!anchor || !anchor->is_array() || anchor->size() != 2 || !(*anchor)[0].is_number() || !(*anchor)[1].is_number())
    return fail("/rescue_anchor", "expected [x, y]");
  if (!since || !since->is_number_integer()) return fail("/rescue_since", "expected an integer");
  if (!nonFinite || !nonFinite->is_number_integer()) return fail("/nonfinite", "expected an integer");
  if (!RecordsFromJson(get("records"))) return fail("/records", "expected {sums, counts} for every individual");
  if (!others || !others->is_array() || others->size() != others_.size())
    return fail("/controllers", "expected " + std::to_string(others_.size()) + " controller states");
  const base::Json* world = get("world");
  const base::Json* method = get("method");
  if (!world || !world_->RestoreState(*world, "/world", errors)) return world ? false : fail("/world", "missing");
  if (!method || !method_->Load(*method, errors)) return method ? false : fail("/method", "missing");
  for (std::size_t i = 0; i < others_.size(); ++i) {
    const base::Json& c = (*others)[i];
    std::vector<double> values;
    for (const auto& v : c)
      if (v.is_number()) values.push_back(v.get<double>());
    if (!c.is_array() || values.size() != c.size() || !others_[i]->RestoreState(values))
      return fail("/controllers/" + std::to_string(i), "malformed controller state");
  }
  generation_ = gen->get<int>();
  pending_ = Pending{};
  selection_ = selection;
  rescueRng_ = rescue;
  rescueAnchor_ = {(*anchor)[0].get<double>(), (*anchor)[1].get<double>()};
  rescueSince_ = since->get<std::int64_t>();
  nonFinite_.count = nonFinite->get<std::int64_t>();
  return true;
}

}  // namespace kgp::exp
