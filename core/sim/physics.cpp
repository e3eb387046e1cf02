#include "core/sim/detail/physics.h"

#include <box2d/box2d.h>

#include "core/base/assert.h"
#include "core/base/det_math.h"

namespace kgp::sim {
namespace {

constexpr double kUnitsPerMm = 0.1;      // Box2D unit = 10 mm
constexpr double kWallThickness = 50.0;  // mm, outside the free interior
constexpr double kGravity = 9810.0;      // mm/s², for the boxes' floor friction
constexpr float kRobotWallFriction = 0.1f;
// The wheels are velocity-controlled by strong motors: in Box2D a robot weighs this many times
// its real mass, so pushing a box barely slows it while the box feels the robot's push.
constexpr double kMotorStiffness = 10.0;

b2Vec2 ToB2(Vec2 v) {
  return b2Vec2(static_cast<float>(v.x * kUnitsPerMm), static_cast<float>(v.y * kUnitsPerMm));
}

Vec2 FromB2(const b2Vec2& v) { return {v.x / kUnitsPerMm, v.y / kUnitsPerMm}; }

// Grams to Box2D mass units (kg): only ratios between bodies matter.
double Kg(double grams) { return grams * 0.001; }

void AddBoxFixture(b2Body* body, Vec2 halfMm, double density, float friction) {
  b2PolygonShape shape;
  shape.SetAsBox(static_cast<float>(halfMm.x * kUnitsPerMm), static_cast<float>(halfMm.y * kUnitsPerMm));
  b2FixtureDef fd;
  fd.shape = &shape;
  fd.density = static_cast<float>(density);
  fd.friction = friction;
  body->CreateFixture(&fd);
}

}  // namespace

Physics::Physics(Vec2 arena, const KheperaDef& khepera)
    : world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))),
      robotRadius_(khepera.diameter * 0.5),
      robotMass_(khepera.mass) {
  // Near contacts the World takes sub-steps of at most a millimetre of travel, so nothing can
  // tunnel through a wall (50 mm) or a brick: continuous collision would only cost time.
  world_->SetContinuousPhysics(false);
  b2BodyDef groundDef;
  ground_ = world_->CreateBody(&groundDef);
  // Four walls whose inner faces are the arena's edges.
  const double t = kWallThickness, w = arena.x, h = arena.y;
  const Vec2 centers[4] = {{w / 2, -t / 2}, {w / 2, h + t / 2}, {-t / 2, h / 2}, {w + t / 2, h / 2}};
  const Vec2 halves[4] = {{w / 2 + t, t / 2}, {w / 2 + t, t / 2}, {t / 2, h / 2 + t}, {t / 2, h / 2 + t}};
  for (int i = 0; i < 4; ++i) {
    b2PolygonShape shape;
    shape.SetAsBox(static_cast<float>(halves[i].x * kUnitsPerMm), static_cast<float>(halves[i].y * kUnitsPerMm),
                   ToB2(centers[i]), 0.0f);
    ground_->CreateFixture(&shape, 0.0f);
  }
}

Physics::~Physics() = default;

int Physics::Adopt(b2Body* body) {
  if (!freeBodies_.empty()) {
    int n = freeBodies_.back();
    freeBodies_.pop_back();
    bodies_[n] = body;
    return n;
  }
  bodies_.push_back(body);
  return static_cast<int>(bodies_.size()) - 1;
}

int Physics::AddObject(const ObjectDef& def) {
  KGP_ASSERT(IsObstacle(def.type));
  b2BodyDef bd;
  bd.position = ToB2(def.pos);
  bd.angle = static_cast<float>(def.angle * base::kDegToRad);
  bool movable = def.type == ObjectType::kBox;
  bd.type = movable ? b2_dynamicBody : b2_staticBody;
  b2Body* body = world_->CreateBody(&bd);
  if (def.type == ObjectType::kCork) {
    b2CircleShape shape;
    shape.m_radius = static_cast<float>(def.radius * kUnitsPerMm);
    body->CreateFixture(&shape, 0.0f);
  } else {
    double areaUnits = def.size.x * def.size.y * kUnitsPerMm * kUnitsPerMm;
    AddBoxFixture(body, 0.5 * def.size, movable ? Kg(def.mass) / areaUnits : 0.0, 0.3f);
  }
  if (movable) {
    // Floor friction as a friction joint to the ground: Coulomb-like, so a pushed box slides
    // and comes to rest once no longer pushed.
    double maxForce = def.friction * Kg(def.mass) * kGravity * kUnitsPerMm;
    double lever = 0.25 * (def.size.x + def.size.y) * kUnitsPerMm;
    b2FrictionJointDef jd;
    jd.Initialize(ground_, body, body->GetWorldCenter());
    jd.maxForce = static_cast<float>(maxForce);
    jd.maxTorque = static_cast<float>(maxForce * lever);
    world_->CreateJoint(&jd);
  }
  return Adopt(body);
}

int Physics::AddRobot(const Pose& pose) {
  b2BodyDef bd;
  bd.type = b2_dynamicBody;
  bd.position = ToB2(pose.pos);
  bd.angle = static_cast<float>(pose.heading);
  bd.allowSleep = false;
  b2Body* body = world_->CreateBody(&bd);
  b2CircleShape shape;
  shape.m_radius = static_cast<float>(robotRadius_ * kUnitsPerMm);
  double r = robotRadius_ * kUnitsPerMm;
  b2FixtureDef fd;
  fd.shape = &shape;
  fd.density = static_cast<float>(kMotorStiffness * Kg(robotMass_) / (base::kPi * r * r));
  fd.friction = kRobotWallFriction;
  body->CreateFixture(&fd);
  return Adopt(body);
}

void Physics::Remove(int body) {
  world_->DestroyBody(Body(body));  // also destroys its joints
  bodies_[body] = nullptr;
  freeBodies_.push_back(body);
}

void Physics::SetPose(int body, const Pose& pose) {
  b2Body* b = Body(body);
  b->SetTransform(ToB2(pose.pos), static_cast<float>(pose.heading));
  b->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  b->SetAngularVelocity(0.0f);
  b->SetAwake(true);
}

void Physics::Park(int body, const Pose& pose) {
  b2Body* b = Body(body);
  b->SetTransform(ToB2(pose.pos), static_cast<float>(pose.heading));
  b->SetAwake(false);
}

Pose Physics::GetPose(int body) const {
  const b2Body* b = Body(body);
  return {FromB2(b->GetPosition()), static_cast<double>(b->GetAngle())};
}

void Physics::SetVelocity(int body, Vec2 velocity, double angular) {
  b2Body* b = Body(body);
  b->SetLinearVelocity(ToB2(velocity));
  b->SetAngularVelocity(static_cast<float>(angular));
}

void Physics::GetVelocity(int body, Vec2* velocity, double* angular) const {
  const b2Body* b = Body(body);
  *velocity = FromB2(b->GetLinearVelocity());
  *angular = b->GetAngularVelocity();
}

bool Physics::IsTouching(int body) const {
  for (const b2ContactEdge* e = Body(body)->GetContactList(); e; e = e->next)
    if (e->contact->IsTouching()) return true;
  return false;
}

bool Physics::IsMoving(int body) const {
  const b2Body* b = Body(body);
  if (b->GetType() != b2_dynamicBody || !b->IsAwake()) return false;
  return b->GetLinearVelocity().LengthSquared() > 1e-10f || b->GetAngularVelocity() * b->GetAngularVelocity() > 1e-10f;
}

void Physics::Step(double seconds) { world_->Step(static_cast<float>(seconds), 8, 3); }

}  // namespace kgp::sim
