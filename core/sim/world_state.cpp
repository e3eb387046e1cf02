// Saving and restoring sim::World's dynamic state (evolution snapshots), and rebuilding Box2D.
#include <algorithm>

#include "core/base/det_math.h"
#include "core/sim/detail/physics.h"
#include "core/sim/world.h"
#include "core/sim/detail/world_impl.h"

namespace kgp::sim {
namespace {

using base::Json;

Json RngToJson(const base::Rng& rng) {
  base::Rng::State s = rng.GetState();
  return Json::array({base::ToHex64(s.state), base::ToHex64(s.increment)});
}

bool RngFromJson(const Json& j, base::Rng* rng) {
  std::uint64_t state = 0, increment = 0;
  if (!j.is_array() || j.size() != 2 || !j[0].is_string() || !j[1].is_string() ||
      !base::ParseHex64(j[0].get<std::string>(), &state) || !base::ParseHex64(j[1].get<std::string>(), &increment))
    return false;
  *rng = base::Rng::FromState({state, increment});
  return true;
}

bool Numbers(const Json& j, std::size_t n, double* out) {
  if (!j.is_array() || j.size() != n) return false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!j[i].is_number()) return false;
    out[i] = j[i].get<double>();
  }
  return true;
}

bool Readings(const Json& j, std::int32_t* out) {
  if (!j.is_array() || j.size() != kSensorCount) return false;
  for (int i = 0; i < kSensorCount; ++i) {
    if (!j[i].is_number_integer()) return false;
    out[i] = j[i].get<std::int32_t>();
  }
  return true;
}

Json RobotToJson(const RobotSlot& s) {
  const RobotState& r = s.state;
  Json ir = Json::array(), light = Json::array();
  for (int i = 0; i < kSensorCount; ++i) {
    ir.push_back(r.sensors.ir[i]);
    light.push_back(r.sensors.light[i]);
  }
  return {{"pose", {r.pose.pos.x, r.pose.pos.y, r.pose.heading}},
          {"command", {r.command.left, r.command.right}},
          {"wheels", {r.wheelSpeed[0], r.wheelSpeed[1]}},
          {"distance", r.distance},
          {"collisions", r.collisions},
          {"collided", r.collided},
          {"ir", ir},
          {"light", light},
          {"clearance", s.clearance},
          {"rng", Json::array({RngToJson(s.motorRng), RngToJson(s.irRng), RngToJson(s.lightRng)})}};
}

bool RobotFromJson(const Json& j, RobotSlot* s) {
  if (!j.is_object()) return false;
  RobotState& r = s->state;
  double pose[3], command[2], wheels[2];
  auto has = [&](const char* key) { return j.find(key) != j.end(); };
  for (const char* key : {"pose", "command", "wheels", "distance", "collisions", "collided", "ir", "light",
                          "clearance", "rng"})
    if (!has(key)) return false;
  if (!Numbers(j["pose"], 3, pose) || !Numbers(j["command"], 2, command) || !Numbers(j["wheels"], 2, wheels) ||
      !j["distance"].is_number() || !j["collisions"].is_number_integer() || !j["collided"].is_boolean() ||
      !j["clearance"].is_number() || !Readings(j["ir"], r.sensors.ir) || !Readings(j["light"], r.sensors.light))
    return false;
  const Json& rng = j["rng"];
  if (!rng.is_array() || rng.size() != 3 || !RngFromJson(rng[0], &s->motorRng) || !RngFromJson(rng[1], &s->irRng) ||
      !RngFromJson(rng[2], &s->lightRng))
    return false;
  r.pose = {{pose[0], pose[1]}, pose[2]};
  r.command = {command[0], command[1]};
  r.wheelSpeed[0] = wheels[0];
  r.wheelSpeed[1] = wheels[1];
  r.distance = j["distance"].get<double>();
  r.collisions = j["collisions"].get<std::int64_t>();
  r.collided = j["collided"].get<bool>();
  s->clearance = j["clearance"].get<double>();
  return true;
}

}  // namespace

void World::ResetPhysics() {
  Impl& w = *impl_;
  // Boxes keep their motion across the rebuild.
  std::vector<std::pair<Vec2, double>> motion(w.objects.size());
  for (std::size_t k = 0; k < w.objects.size(); ++k)
    if (w.objects[k].alive && w.objects[k].def.type == ObjectType::kBox)
      w.physics->GetVelocity(w.objects[k].body, &motion[k].first, &motion[k].second);
  w.physics = std::make_unique<Physics>(def_.size, def_.khepera);
  for (std::size_t k = 0; k < w.objects.size(); ++k) {
    ObjectSlot& o = w.objects[k];
    o.body = o.alive && IsObstacle(o.def.type) ? w.physics->AddObject(o.def) : -1;
    if (o.body >= 0 && o.def.type == ObjectType::kBox) w.physics->SetVelocity(o.body, motion[k].first, motion[k].second);
  }
  for (RobotSlot& s : w.robots) {
    if (!s.alive) continue;
    s.body = w.physics->AddRobot(s.state.pose);
    s.bodyStale = false;
    s.parked = false;
  }
}

Json World::SaveState() const {
  const Impl& w = *impl_;
  Json robots = Json::array(), objects = Json::array();
  for (RobotId id : robotOrder_) robots.push_back(RobotToJson(w.robots[id.index]));
  for (ObjectId id : Objects()) {
    const ObjectSlot& o = w.objects[id.index];
    Json j = {{"pos", {o.def.pos.x, o.def.pos.y}}, {"angle", o.def.angle}};
    if (o.def.type == ObjectType::kBox) {
      Vec2 v;
      double omega = 0;
      w.physics->GetVelocity(o.body, &v, &omega);
      j["velocity"] = {v.x, v.y, omega};
    }
    objects.push_back(j);
  }
  return {{"steps", counters_.steps},
          {"physics_steps", counters_.physicsSteps},
          {"physics_robot_steps", counters_.physicsRobotSteps},
          {"robots", robots},
          {"objects", objects}};
}

bool World::RestoreState(const Json& state, const std::string& path, base::Diagnostics* errors) {
  auto fail = [&](const std::string& where, const std::string& message) {
    errors->push_back(base::PathError(path + where, message));
    return false;
  };
  if (!state.is_object()) return fail("", "expected an object");
  for (const char* key : {"steps", "physics_steps", "physics_robot_steps"})
    if (state.find(key) == state.end() || !state[key].is_number_integer()) return fail(std::string("/") + key, "expected an integer");
  const std::vector<ObjectId> objects = Objects();
  const Json* robots = state.find("robots") != state.end() ? &state["robots"] : nullptr;
  const Json* items = state.find("objects") != state.end() ? &state["objects"] : nullptr;
  if (!robots || !robots->is_array() || robots->size() != robotOrder_.size())
    return fail("/robots", "expected " + std::to_string(robotOrder_.size()) + " robots, as in the world");
  if (!items || !items->is_array() || items->size() != objects.size())
    return fail("/objects", "expected " + std::to_string(objects.size()) + " objects, as in the world");
  Impl& w = *impl_;
  std::vector<RobotSlot> saved = w.robots;  // restore into copies: all or nothing
  for (std::size_t i = 0; i < robotOrder_.size(); ++i)
    if (!RobotFromJson((*robots)[i], &saved[robotOrder_[i].index])) return fail("/robots/" + std::to_string(i), "malformed robot state");
  std::vector<ObjectSlot> objectSlots = w.objects;
  std::vector<double> boxMotion(objects.size() * 3, 0.0);
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const Json& j = (*items)[i];
    ObjectSlot& o = objectSlots[objects[i].index];
    double pos[2], angle = 0;
    if (!j.is_object() || j.find("pos") == j.end() || !Numbers(j["pos"], 2, pos) || j.find("angle") == j.end() ||
        !j["angle"].is_number())
      return fail("/objects/" + std::to_string(i), "malformed object state");
    angle = j["angle"].get<double>();
    if (o.def.type == ObjectType::kBox &&
        (j.find("velocity") == j.end() || !Numbers(j["velocity"], 3, &boxMotion[i * 3])))
      return fail("/objects/" + std::to_string(i) + "/velocity", "expected [vx, vy, omega]");
    o.def.pos = {pos[0], pos[1]};
    o.def.angle = angle;
    o.solid = MakeSolid(o.def);
    o.solid.object = static_cast<int>(objects[i].index);
  }
  w.robots = std::move(saved);
  w.objects = std::move(objectSlots);
  counters_.steps = state["steps"].get<std::int64_t>();
  counters_.physicsSteps = state["physics_steps"].get<std::int64_t>();
  counters_.physicsRobotSteps = state["physics_robot_steps"].get<std::int64_t>();
  w.grid.Build(def_.size, w.objects);
  ResetPhysics();
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const ObjectSlot& o = w.objects[objects[i].index];
    if (o.def.type == ObjectType::kBox)
      w.physics->SetVelocity(o.body, {boxMotion[i * 3], boxMotion[i * 3 + 1]}, boxMotion[i * 3 + 2]);
  }
  return true;
}

}  // namespace kgp::sim
