// viewer::WorldView: draws a Session's world with ImGui draw lists — arena, bricks, corks,
// boxes, lamps with their light falloff, light boxes, robots with heading, IR rays and a
// fading trace — and handles pan (right or middle drag), zoom (wheel), selection (click) and
// editing (drag objects and robots; add or delete with a palette tool).
#ifndef KGP_VIEWER_WORLD_VIEW_H
#define KGP_VIEWER_WORLD_VIEW_H

#include <string>

#include "core/sim/world.h"
#include "core/viewer/session.h"
#include "imgui.h"

namespace kgp::viewer {

/// What a click in the world does.
enum class Tool { kSelect, kAddBrick, kAddCork, kAddBox, kAddLamp, kAddLightBox, kDelete, kCount };
inline constexpr int kToolCount = static_cast<int>(Tool::kCount);
/// "Select / drag", "Add brick", ... (ORDER: Tool).
const char* ToolName(Tool tool);

/// What is selected: a robot (by index) or an object (by handle), or nothing.
struct Selection {
  int robot = -1;
  sim::ObjectId object;
  bool HasObject() const { return object.index != ~0u; }
  bool Empty() const { return robot < 0 && !HasObject(); }
};

/// Drawing options.
struct WorldViewStyle {
  bool sensorRays = true;   ///< IR readings as rays, light readings as bars around the body
  bool motorArrows = true;  ///< each wheel's command as an arrow beside it
  bool trace = true;
  bool lightFalloff = true;
  bool editable = true;  ///< false: a read-only view (compare mode, "watch the best")
};

class WorldView {
 public:
  /// Draws `world` (and `session`'s traces and edits when `session` is given) as one item of
  /// `size` pixels (-1: the available width or height).
  void Draw(const char* id, const sim::World& world, Session* session, ImVec2 size, const WorldViewStyle& style);

  Tool tool = Tool::kSelect;
  Selection selection;
  /// What the last click could not do ("the world holds ... objects"); the app shows and clears it.
  std::string notice;
  /// Where world point `p` (mm) was drawn last frame, in screen pixels.
  ImVec2 WorldToScreen(sim::Vec2 p) const { return ToScreen(p); }
  /// True once the view has been drawn.
  bool Visible() const { return fitted_; }
  /// Where the view was drawn last frame (screen pixels: x, y, width, height) and how far it is
  /// zoomed in from showing the whole arena (1; the wheel keeps it within 0.25 … 40).
  ImVec4 ScreenRect() const { return ImVec4(origin_.x, origin_.y, size_.x, size_.y); }
  double ZoomFactor() const { return scale_ / fitScale_; }
  /// Forgets the view (the next Draw fits the arena again) and the selection.
  void ResetView() { fitted_ = false, selection = {}; }

 private:
  ImVec2 ToScreen(sim::Vec2 p) const;
  sim::Vec2 ToWorld(ImVec2 p) const;
  void Fit(const sim::World& world, ImVec2 size);
  void HandleInput(const sim::World& world, Session* session);
  void Zoom(double notches);
  void DrawFitButton();
  void ApplyTool(const sim::World& world, Session* session, sim::Vec2 at);
  void Drag(const sim::World& world, Session* session, sim::Vec2 at);
  void DrawObjects(ImDrawList* dl, const sim::World& world, const WorldViewStyle& style) const;
  void DrawLight(ImDrawList* dl, const sim::ObjectDef& o) const;
  void DrawRect(ImDrawList* dl, const sim::ObjectDef& o, ImU32 fill, ImU32 outline) const;
  void DrawTraces(ImDrawList* dl, const Session& session) const;
  void DrawRobots(ImDrawList* dl, const sim::World& world, const WorldViewStyle& style) const;
  void DrawLightBars(ImDrawList* dl, const sim::RobotState& r, const sim::Rot& rot, double radius) const;
  void DrawMotorArrows(ImDrawList* dl, const sim::RobotState& r, const sim::Rot& rot, const sim::KheperaDef& k) const;
  void DrawSensorRays(ImDrawList* dl, const sim::RobotState& r, const sim::Rot& rot) const;

  bool fitted_ = false;
  double fitScale_ = 0.5;  // scale_ that shows the whole arena
  ImVec2 lastSize_;
  sim::Vec2 center_;       // world point at the centre of the view, mm
  double scale_ = 0.5;     // pixels per mm
  ImVec2 origin_, size_;
  bool dragging_ = false;
  sim::Vec2 dragOffset_;   // object centre minus the grab point, mm
};

/// The robot (index) or object under `at` (mm), robots first; an empty Selection if none.
Selection HitTest(const sim::World& world, sim::Vec2 at, double slackMm);

/// A palette tool's new object at `at` (mm), with the usual sizes.
sim::ObjectDef NewObjectFor(Tool tool, sim::Vec2 at);

}  // namespace kgp::viewer

#endif
