#include "core/viewer/session.h"

#include <algorithm>

#include "core/base/json.h"

namespace kgp::viewer {

void Trace::Add(sim::Vec2 p) {
  if (!points.empty() && sim::Length(p - At(points.size() - 1)) > kJumpMm) Clear();
  if (points.size() < kCapacity) {
    points.push_back(p);
    return;
  }
  points[next] = p;
  next = (next + 1) % kCapacity;
}

sim::Vec2 Trace::At(std::size_t i) const { return points[(next + i) % points.size()]; }

bool Session::Load(const exp::ExperimentDef& def, base::Diagnostics* errors) {
  std::unique_ptr<exp::Run> run = exp::Run::Create(def, errors);
  if (!run) return false;
  run->Start();
  doc_ = run->Experiment();  // with the method's defaults filled in
  run_ = std::move(run);
  traces_.assign(run_->World().RobotCount(), Trace{});
  RecordTraces();
  return true;
}

bool Session::Reset(base::Diagnostics* errors) {
  exp::ExperimentDef def = doc_;
  return Load(def, errors);
}

bool Session::Advance(int maxSteps, int* stepsTaken) {
  int total = 0;
  bool finished = false;
  while (total < maxSteps && !finished) {
    int taken = 0;
    finished = run_->RunSteps(std::min(kTraceEverySteps, maxSteps - total), &taken);
    total += taken;
    RecordTraces();
  }
  if (stepsTaken) *stepsTaken = total;
  return finished;
}

void Session::RecordTraces() {
  const sim::World& world = run_->World();
  for (std::size_t i = 0; i < world.RobotCount() && i < traces_.size(); ++i)
    traces_[i].Add(world.Robot(world.RobotAt(i)).pose.pos);
}

std::string Session::ExperimentJson() const { return base::DumpJson(exp::ResolvedExperimentJson(doc_)); }

// Live objects keep the document's order: the world was built from doc_.world.objects and
// every add and removal since has been mirrored, so the i-th live object is the i-th entry.
int Session::DocumentIndex(sim::ObjectId id) const {
  std::vector<sim::ObjectId> ids = run_->World().Objects();
  auto it = std::find(ids.begin(), ids.end(), id);
  return it == ids.end() ? -1 : static_cast<int>(it - ids.begin());
}

bool Session::MoveObject(sim::ObjectId id, sim::Vec2 pos, double angleDeg) {
  int index = DocumentIndex(id);
  if (index < 0 || !run_->World().MoveObject(id, pos, angleDeg)) return false;
  sim::ObjectDef& o = doc_.world.objects[static_cast<std::size_t>(index)];
  o.pos = pos;
  o.angle = angleDeg;
  return true;
}

sim::ObjectId Session::AddObject(const sim::ObjectDef& def) {
  const sim::ObjectId id = run_->World().AddObject(def);
  if (run_->World().FindObject(id)) doc_.world.objects.push_back(def);  // else the world is full
  return id;
}

bool Session::RemoveObject(sim::ObjectId id) {
  int index = DocumentIndex(id);
  if (index < 0 || !run_->World().RemoveObject(id)) return false;
  doc_.world.objects.erase(doc_.world.objects.begin() + index);
  return true;
}

bool Session::MoveRobot(std::size_t index, sim::Vec2 pos, double headingDeg) {
  sim::World& world = run_->World();
  if (index >= world.RobotCount() || !world.SetRobotPose(world.RobotAt(index), pos, headingDeg)) return false;
  if (index < doc_.world.robots.size()) doc_.world.robots[index] = {pos, headingDeg};
  if (index < traces_.size()) traces_[index].Clear();
  return true;
}

void Session::ExtendGenerations(int more) {
  run_->ExtendGenerations(more);
  doc_.generations = run_->Experiment().generations;
}

bool Session::SetFitnessSource(const std::string& source, base::Diagnostics* diagnostics) {
  if (!run_->SetFitnessSource(source, diagnostics)) return false;
  doc_.task.source = source;
  doc_.task.fitnessFile.clear();
  return true;
}

}  // namespace kgp::viewer
