// viewer::Session: one interactive run of an experiment, as the viewer drives it. It owns the
// editable experiment (the document that exports and share links carry) and the exp::Run
// built from it, advances the run in bounded slices, mirrors world edits into the document
// (so a reset or a shared link starts from the edited world), and keeps each robot's trace.
//
// No ImGui here: the panels (app.h, world_view.h) draw a Session; tests drive one directly.
//
//   viewer::Session s;
//   if (!s.Load(def, &errors)) ...
//   s.Advance(200);                     // at most 200 control steps
//   s.MoveObject(id, {300, 400}, 0);    // the run goes on in the edited world
#ifndef KGP_VIEWER_SESSION_H
#define KGP_VIEWER_SESSION_H

#include <memory>
#include <string>
#include <vector>

#include "core/base/diagnostic.h"
#include "core/exp/experiment.h"
#include "core/exp/run.h"
#include "core/sim/world.h"

namespace kgp::viewer {

/// Recent positions of one robot, oldest first (a bounded ring).
struct Trace {
  static constexpr std::size_t kCapacity = 600;
  /// A step longer than this (mm) is a teleport (a rescue, a drag): the trace starts again.
  static constexpr double kJumpMm = 60;
  std::vector<sim::Vec2> points;
  std::size_t next = 0;  ///< where the next point goes once the ring is full
  void Add(sim::Vec2 p);
  void Clear() { points.clear(), next = 0; }
  /// The i-th point, oldest first (i < points.size()).
  sim::Vec2 At(std::size_t i) const;
};

class Session {
 public:
  /// Replaces the experiment and starts a fresh run of it; false (and nothing changed) with
  /// errors if the run cannot be created.
  bool Load(const exp::ExperimentDef& def, base::Diagnostics* errors);
  /// Starts the current document again from generation 0 (edits and script included).
  bool Reset(base::Diagnostics* errors);
  bool Loaded() const { return run_ != nullptr; }

  /// Advances by at most `maxSteps` control steps, stopping early at the end of a
  /// generation; true when a generation finished (recording trace points on the way).
  bool Advance(int maxSteps, int* stepsTaken = nullptr);

  exp::Run& Run() { return *run_; }
  const exp::Run& Run() const { return *run_; }
  const sim::World& World() const { return run_->World(); }
  /// The experiment as edited: what exports, resets and share links use.
  const exp::ExperimentDef& Document() const { return doc_; }
  /// The document as self-contained experiment/1 JSON text.
  std::string ExperimentJson() const;

  // --- Edits: applied to the running world and mirrored into the document ------------------

  /// Moves an object (mm, degrees); false if `id` is stale.
  bool MoveObject(sim::ObjectId id, sim::Vec2 pos, double angleDeg);
  /// A stale id (and nothing added) when the world holds sim::kMaxObjects objects.
  sim::ObjectId AddObject(const sim::ObjectDef& def);
  bool RemoveObject(sim::ObjectId id);
  /// Teleports robot `index` (its start pose in the document moves too).
  bool MoveRobot(std::size_t index, sim::Vec2 pos, double headingDeg);
  /// Lets the run go on for `more` generations past its limit (the document's generations
  /// follow, so exports and share links say how long the run was).
  void ExtendGenerations(int more);
  /// Compiles `source` and, if it compiles, the run uses it from the next step.
  bool SetFitnessSource(const std::string& source, base::Diagnostics* diagnostics);

  const std::vector<Trace>& Traces() const { return traces_; }

 private:
  int DocumentIndex(sim::ObjectId id) const;
  void RecordTraces();

  exp::ExperimentDef doc_;
  std::unique_ptr<exp::Run> run_;
  std::vector<Trace> traces_;
};

/// Advance records a trace point every this many control steps.
inline constexpr int kTraceEverySteps = 4;

}  // namespace kgp::viewer

#endif
