#include "core/viewer/world_view.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "core/base/det_math.h"
#include "core/sim/khepera.h"

namespace kgp::viewer {
namespace {

const ImU32 kArenaColor = IM_COL32(236, 232, 222, 255);
const ImU32 kWallColor = IM_COL32(90, 80, 70, 255);
const ImU32 kSelectColor = IM_COL32(255, 80, 200, 255);

ImU32 ObjectColor(sim::ObjectType t) {
  switch (t) {
    case sim::ObjectType::kBrick: return IM_COL32(178, 74, 52, 255);
    case sim::ObjectType::kCork: return IM_COL32(196, 160, 110, 255);
    case sim::ObjectType::kBox: return IM_COL32(120, 96, 60, 255);
    case sim::ObjectType::kLamp: return IM_COL32(255, 214, 60, 255);
    case sim::ObjectType::kLightBox: return IM_COL32(240, 200, 70, 255);
    case sim::ObjectType::kCount: break;
  }
  return IM_COL32_WHITE;
}

sim::Vec2 Corner(const sim::ObjectDef& o, double sx, double sy) {
  return o.pos + sim::Rotate(sim::MakeRot(o.angle * base::kDegToRad), {sx * o.size.x * 0.5, sy * o.size.y * 0.5});
}

bool InsideObject(const sim::ObjectDef& o, sim::Vec2 at, double slack) {
  if (!sim::IsRectangle(o.type)) {
    double r = o.type == sim::ObjectType::kLamp ? 12 : o.radius;
    return sim::Length(at - o.pos) <= r + slack;
  }
  sim::Vec2 local = sim::InvRotate(sim::MakeRot(o.angle * base::kDegToRad), at - o.pos);
  return std::fabs(local.x) <= o.size.x * 0.5 + slack && std::fabs(local.y) <= o.size.y * 0.5 + slack;
}

}  // namespace

const char* ToolName(Tool tool) {
  static const char* const kNames[] = {"Select / drag", "Add brick", "Add cork", "Add box",
                                       "Add lamp",      "Add light box", "Delete"};
  static_assert(sizeof kNames / sizeof kNames[0] == kToolCount, "ORDER: Tool");
  return kNames[static_cast<int>(tool)];
}

sim::ObjectDef NewObjectFor(Tool tool, sim::Vec2 at) {
  sim::ObjectDef o;
  o.pos = at;
  switch (tool) {
    case Tool::kAddCork: o.type = sim::ObjectType::kCork; break;
    case Tool::kAddBox: o.type = sim::ObjectType::kBox, o.size = {40, 40}; break;
    case Tool::kAddLamp: o.type = sim::ObjectType::kLamp; break;
    case Tool::kAddLightBox: o.type = sim::ObjectType::kLightBox, o.size = {40, 40}; break;
    default: o.type = sim::ObjectType::kBrick, o.size = {20, 120}; break;
  }
  return o;
}

Selection HitTest(const sim::World& world, sim::Vec2 at, double slackMm) {
  Selection s;
  const double radius = world.Khepera().diameter * 0.5;
  for (std::size_t i = 0; i < world.RobotCount(); ++i)
    if (sim::Length(world.Robot(world.RobotAt(i)).pose.pos - at) <= radius + slackMm) {
      s.robot = static_cast<int>(i);
      return s;
    }
  std::vector<sim::ObjectId> ids = world.Objects();
  for (auto it = ids.rbegin(); it != ids.rend(); ++it)  // the topmost (last drawn) first
    if (InsideObject(*world.FindObject(*it), at, slackMm)) {
      s.object = *it;
      return s;
    }
  return s;
}

ImVec2 WorldView::ToScreen(sim::Vec2 p) const {
  return ImVec2(static_cast<float>(origin_.x + size_.x * 0.5 + (p.x - center_.x) * scale_),
                static_cast<float>(origin_.y + size_.y * 0.5 - (p.y - center_.y) * scale_));
}

sim::Vec2 WorldView::ToWorld(ImVec2 p) const {
  return {center_.x + (p.x - origin_.x - size_.x * 0.5) / scale_, center_.y - (p.y - origin_.y - size_.y * 0.5) / scale_};
}

void WorldView::Fit(const sim::World& world, ImVec2 size) {
  const sim::Vec2 w = world.Size();
  center_ = 0.5 * w;
  scale_ = std::fmin(size.x / (w.x * 1.06), size.y / (w.y * 1.06));
  fitScale_ = scale_;
  fitted_ = true;
  lastSize_ = size;
}

void WorldView::DrawRect(ImDrawList* dl, const sim::ObjectDef& o, ImU32 fill, ImU32 outline) const {
  ImVec2 p[4] = {ToScreen(Corner(o, -1, -1)), ToScreen(Corner(o, 1, -1)), ToScreen(Corner(o, 1, 1)),
                 ToScreen(Corner(o, -1, 1))};
  dl->AddQuadFilled(p[0], p[1], p[2], p[3], fill);
  dl->AddQuad(p[0], p[1], p[2], p[3], outline, 1.5f);
}

void WorldView::Draw(const char* id, const sim::World& world, Session* session, ImVec2 size,
                     const WorldViewStyle& style) {
  ImVec2 avail = ImGui::GetContentRegionAvail();
  if (size.x <= 0) size.x = avail.x;
  if (size.y <= 0) size.y = avail.y;
  if (size.x < 50) size.x = 50;
  if (size.y < 50) size.y = 50;
  origin_ = ImGui::GetCursorScreenPos();
  size_ = size;
  if (!fitted_ || size.x != lastSize_.x || size.y != lastSize_.y) Fit(world, size);
  ImGui::InvisibleButton(id, size, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                                       ImGuiButtonFlags_MouseButtonMiddle);
  ImGui::SetItemAllowOverlap();  // the Fit button is drawn over it
  HandleInput(world, style.editable ? session : nullptr);

  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(origin_, ImVec2(origin_.x + size.x, origin_.y + size.y), true);
  dl->AddRectFilled(origin_, ImVec2(origin_.x + size.x, origin_.y + size.y), IM_COL32(40, 44, 52, 255));
  const sim::Vec2 ws = world.Size();
  const float wall = static_cast<float>(8 * scale_);
  ImVec2 a = ToScreen({0, ws.y}), b = ToScreen({ws.x, 0});
  dl->AddRectFilled(ImVec2(a.x - wall, a.y - wall), ImVec2(b.x + wall, b.y + wall), kWallColor);
  dl->AddRectFilled(a, b, kArenaColor);
  DrawObjects(dl, world, style);
  if (session && style.trace) DrawTraces(dl, *session);
  DrawRobots(dl, world, style);
  dl->PopClipRect();
  DrawFitButton();
}

// A small "Fit" button in the view's top right corner: the whole arena again.
void WorldView::DrawFitButton() {
  const ImVec2 after = ImGui::GetCursorScreenPos();
  const float width = ImGui::CalcTextSize("Fit").x + ImGui::GetStyle().FramePadding.x * 2;
  ImGui::SetCursorScreenPos(ImVec2(origin_.x + size_.x - width - 6, origin_.y + 6));
  if (ImGui::SmallButton("Fit")) fitted_ = false;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Show the whole arena (the wheel zooms, right-drag pans)");
  ImGui::SetCursorScreenPos(after);
}

// Zooms about the mouse by kZoomPerNotch per wheel notch (up: in), within kZoomRange of the
// scale that fits the arena, so no number of notches can lose the world or divide by zero.
void WorldView::Zoom(double notches) {
  constexpr double kZoomPerNotch = 1.2, kZoomOut = 0.25, kZoomIn = 40;
  const ImGuiIO& io = ImGui::GetIO();
  const sim::Vec2 before = ToWorld(io.MousePos);
  scale_ = std::clamp(scale_ * std::pow(kZoomPerNotch, notches), fitScale_ * kZoomOut, fitScale_ * kZoomIn);
  const sim::Vec2 after = ToWorld(io.MousePos);
  center_ = center_ + (before - after);
}

void WorldView::DrawObjects(ImDrawList* dl, const sim::World& world, const WorldViewStyle& style) const {
  for (sim::ObjectId id : world.Objects()) {
    const sim::ObjectDef& o = *world.FindObject(id);
    const bool selected = selection.HasObject() && selection.object == id;
    const ImU32 outline = selected ? kSelectColor : IM_COL32(0, 0, 0, 120);
    if (sim::EmitsLight(o.type) && style.lightFalloff) DrawLight(dl, o);
    if (sim::IsRectangle(o.type)) {
      DrawRect(dl, o, ObjectColor(o.type), outline);
    } else if (o.type == sim::ObjectType::kCork) {
      dl->AddCircleFilled(ToScreen(o.pos), static_cast<float>(o.radius * scale_), ObjectColor(o.type));
      dl->AddCircle(ToScreen(o.pos), static_cast<float>(o.radius * scale_), outline, 0, 1.5f);
    } else {  // lamp: overhead, drawn as a bulb
      dl->AddCircleFilled(ToScreen(o.pos), static_cast<float>(8 * scale_) + 2, ObjectColor(o.type));
      dl->AddCircle(ToScreen(o.pos), static_cast<float>(8 * scale_) + 2, outline, 0, 1.5f);
    }
  }
}

// The light falls off linearly to zero at the lamp's range: concentric discs, denser inside.
void WorldView::DrawLight(ImDrawList* dl, const sim::ObjectDef& o) const {
  const int rings = 6;
  const double strength = o.intensity > 1 ? 1 : o.intensity;
  for (int i = rings; i >= 1; --i) {
    float r = static_cast<float>(o.range * i / rings * scale_);
    int alpha = static_cast<int>(22 * strength);
    dl->AddCircleFilled(ToScreen(o.pos), r, IM_COL32(255, 220, 80, alpha), 48);
  }
  dl->AddCircle(ToScreen(o.pos), static_cast<float>(o.range * scale_), IM_COL32(200, 160, 40, 90), 48);
}

void WorldView::DrawTraces(ImDrawList* dl, const Session& session) const {
  for (const Trace& t : session.Traces()) {
    const std::size_t n = t.points.size();
    for (std::size_t i = 1; i < n; ++i) {
      int alpha = static_cast<int>(200 * i / n);
      dl->AddLine(ToScreen(t.At(i - 1)), ToScreen(t.At(i)), IM_COL32(40, 110, 200, alpha), 2);
    }
  }
}

void WorldView::DrawRobots(ImDrawList* dl, const sim::World& world, const WorldViewStyle& style) const {
  const double radius = world.Khepera().diameter * 0.5;
  for (std::size_t i = 0; i < world.RobotCount(); ++i) {
    const sim::RobotState& r = world.Robot(world.RobotAt(i));
    const sim::Rot rot = sim::MakeRot(r.pose.heading);
    if (style.sensorRays) DrawSensorRays(dl, r, rot);
    if (style.sensorRays) DrawLightBars(dl, r, rot, radius);
    const ImVec2 c = ToScreen(r.pose.pos);
    const float rad = static_cast<float>(radius * scale_);
    const ImU32 body = i == 0 ? IM_COL32(60, 140, 90, 255) : IM_COL32(110, 110, 130, 255);
    dl->AddCircleFilled(c, rad, body, 32);
    const bool selected = selection.robot == static_cast<int>(i);
    dl->AddCircle(c, rad, selected ? kSelectColor : IM_COL32(20, 20, 20, 255), 32, selected ? 3.0f : 1.5f);
    dl->AddLine(c, ToScreen(r.pose.pos + sim::Rotate(rot, {radius, 0})), IM_COL32(255, 255, 255, 255), 2.5f);
    if (r.collided) dl->AddCircle(c, rad + 3, IM_COL32(255, 60, 40, 220), 32, 2);
    if (style.motorArrows) DrawMotorArrows(dl, r, rot, world.Khepera());
  }
}

// Each light sensor: a yellow bar outward from the rim, longer the more light it reads (the
// Khepera's ambient readings fall from kLightDark in the dark towards 0 in bright light).
void WorldView::DrawLightBars(ImDrawList* dl, const sim::RobotState& r, const sim::Rot& rot, double radius) const {
  for (int s = 0; s < sim::kSensorCount; ++s) {
    const double light = std::clamp(1 - r.sensors.light[s] / static_cast<double>(sim::kLightDark), 0.0, 1.0);
    if (light < 0.02) continue;
    const sim::SensorMount& m = sim::SensorMountAt(s);
    const sim::Vec2 dir = sim::Rotate(rot, sim::Rotate(sim::MakeRot(m.facingDeg * base::kDegToRad), {1, 0}));
    const sim::Vec2 rim = r.pose.pos + (radius + 1) * dir;
    dl->AddLine(ToScreen(rim), ToScreen(rim + (4 + 22 * light) * dir), IM_COL32(250, 200, 40, 230), 3);
  }
}

// Each wheel's command: an arrow along the heading from the wheel, forwards or backwards,
// as long as the robot's diameter at full command.
void WorldView::DrawMotorArrows(ImDrawList* dl, const sim::RobotState& r, const sim::Rot& rot, const sim::KheperaDef& k) const {
  const double commands[2] = {r.command.left, r.command.right};
  const sim::Vec2 forward = sim::Rotate(rot, {1, 0});
  for (int w = 0; w < 2; ++w) {
    const double share = std::clamp(commands[w] / k.maxCommand, -1.0, 1.0);
    if (std::abs(share) < 0.02) continue;
    const sim::Vec2 wheel = r.pose.pos + sim::Rotate(rot, {0, (w == 0 ? 0.5 : -0.5) * k.wheelBase});
    const sim::Vec2 tip = wheel + (share * k.diameter) * forward;
    const ImVec2 a = ToScreen(wheel), b = ToScreen(tip);
    const ImU32 colour = share > 0 ? IM_COL32(255, 255, 255, 230) : IM_COL32(255, 150, 60, 230);
    dl->AddLine(a, b, colour, 2.5f);
    const ImVec2 d(b.x - a.x, b.y - a.y);
    const float len = std::sqrt(d.x * d.x + d.y * d.y);
    if (len < 3) continue;
    const ImVec2 u(d.x / len, d.y / len), n(-u.y, u.x);
    const float head = std::min(7.0f, len * 0.6f);
    dl->AddTriangleFilled(b, ImVec2(b.x - u.x * head + n.x * head * 0.6f, b.y - u.y * head + n.y * head * 0.6f),
                          ImVec2(b.x - u.x * head - n.x * head * 0.6f, b.y - u.y * head - n.y * head * 0.6f), colour);
  }
}

// Each IR sensor: a faint ray across its reach, brighter and longer the nearer what it sees.
void WorldView::DrawSensorRays(ImDrawList* dl, const sim::RobotState& r, const sim::Rot& rot) const {
  for (int s = 0; s < sim::kSensorCount; ++s) {
    const sim::SensorMount& m = sim::SensorMountAt(s);
    const sim::Vec2 from = r.pose.pos + sim::Rotate(rot, m.pos);
    const sim::Vec2 dir = sim::Rotate(rot, sim::Rotate(sim::MakeRot(m.facingDeg * base::kDegToRad), {1, 0}));
    const double value = r.sensors.ir[s] / static_cast<double>(sim::kIrMax);
    dl->AddLine(ToScreen(from), ToScreen(from + sim::kIrReachMm * dir), IM_COL32(255, 60, 60, 45), 1);
    if (value > 0.005)
      dl->AddLine(ToScreen(from), ToScreen(from + (sim::kIrReachMm * value) * dir),
                  IM_COL32(255, 40, 40, 90 + static_cast<int>(160 * value)), 2.5f);
  }
}

void WorldView::HandleInput(const sim::World& world, Session* session) {
  ImGuiIO& io = ImGui::GetIO();
  const bool hovered = ImGui::IsItemHovered();
  if (hovered && io.MouseWheel != 0) Zoom(io.MouseWheel);
  if (ImGui::IsItemActive() && (ImGui::IsMouseDragging(ImGuiMouseButton_Right) ||
                                ImGui::IsMouseDragging(ImGuiMouseButton_Middle))) {
    center_ = center_ + sim::Vec2{-io.MouseDelta.x / scale_, io.MouseDelta.y / scale_};
  }
  const sim::Vec2 at = ToWorld(io.MousePos);
  if (ImGui::IsItemClicked(ImGuiMouseButton_Left)) {
    if (tool == Tool::kSelect || !session) {
      selection = HitTest(world, at, 4 / scale_);
      dragging_ = session && !selection.Empty();
      if (selection.HasObject()) dragOffset_ = world.FindObject(selection.object)->pos - at;
      if (selection.robot >= 0) dragOffset_ = world.Robot(world.RobotAt(selection.robot)).pose.pos - at;
    } else {
      ApplyTool(world, session, at);
    }
  }
  // A release that arrives in the same frame as the last move still ends where the mouse is.
  const bool held = ImGui::IsMouseDown(ImGuiMouseButton_Left) || ImGui::IsMouseReleased(ImGuiMouseButton_Left);
  if (dragging_ && held && io.MousePos.x > -FLT_MAX) Drag(world, session, at);
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) dragging_ = false;
}

void WorldView::Drag(const sim::World& world, Session* session, sim::Vec2 at) {
  const sim::Vec2 to = at + dragOffset_;
  if (selection.HasObject()) {
    const sim::ObjectDef* o = world.FindObject(selection.object);
    if (!o) {
      dragging_ = false;
      return;
    }
    if (to.x != o->pos.x || to.y != o->pos.y) session->MoveObject(selection.object, to, o->angle);
  } else if (selection.robot >= 0 && static_cast<std::size_t>(selection.robot) < world.RobotCount()) {
    const sim::RobotState& r = world.Robot(world.RobotAt(static_cast<std::size_t>(selection.robot)));
    if (to.x != r.pose.pos.x || to.y != r.pose.pos.y)
      session->MoveRobot(static_cast<std::size_t>(selection.robot), to, r.pose.heading * base::kRadToDeg);
  }
}

void WorldView::ApplyTool(const sim::World& world, Session* session, sim::Vec2 at) {
  if (tool == Tool::kDelete) {
    Selection hit = HitTest(world, at, 4 / scale_);
    if (hit.HasObject()) session->RemoveObject(hit.object);
    selection = {};
    return;
  }
  selection = {};
  selection.object = session->AddObject(NewObjectFor(tool, at));
  if (!world.FindObject(selection.object))
    notice = "The world holds " + std::to_string(sim::kMaxObjects) + " objects, the most it can: delete one first";
}

}  // namespace kgp::viewer
