// Box2D behind a small interface (internal to core/sim; world.h is the public API).
//
// Box2D works in its own units: 1 unit = 10 mm here, so the Khepera (Ø 5.5 units) and the
// arena (100 units) sit in the size range Box2D is tuned for. Bodies are named by small
// integers; the World keeps them in step with its own object and robot slots.
#ifndef KGP_SIM_DETAIL_PHYSICS_H
#define KGP_SIM_DETAIL_PHYSICS_H

#include <memory>
#include <vector>

#include "core/sim/geometry.h"
#include "core/sim/world_def.h"

class b2World;
class b2Body;

namespace kgp::sim {

class Physics {
 public:
  /// Walls around the free interior [0, w] × [0, h] (mm).
  Physics(Vec2 arenaSize, const KheperaDef& khepera);
  ~Physics();
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  /// A static body for a brick, cork or light box, or a dynamic one (with floor friction) for
  /// a box; returns its body number.
  int AddObject(const ObjectDef& def);
  /// A dynamic disc for a robot at `pose`; returns its body number.
  int AddRobot(const Pose& pose);
  /// Destroys body `body` (its number may be reused).
  void Remove(int body);

  /// Teleports a body (mm, radians) and stops it.
  void SetPose(int body, const Pose& pose);
  /// The body's pose in mm and radians.
  Pose GetPose(int body) const;
  /// Teleports a robot and puts it to sleep: an obstacle that Box2D does not integrate (for
  /// robots moved by kinematics this step, far from every body Box2D moves).
  void Park(int body, const Pose& pose);
  /// Sets a body's velocity: mm/s in the world frame and rad/s.
  void SetVelocity(int body, Vec2 velocity, double angular);
  /// A body's velocity: mm/s in the world frame and rad/s.
  void GetVelocity(int body, Vec2* velocity, double* angular) const;
  /// True if the body has a touching contact (after the last Step).
  bool IsTouching(int body) const;
  /// True if a dynamic body is still moving (its sliding is not finished).
  bool IsMoving(int body) const;

  /// Advances the physics by `seconds`.
  void Step(double seconds);

 private:
  b2Body* Body(int body) const { return bodies_[body]; }
  int Adopt(b2Body* body);

  std::unique_ptr<b2World> world_;
  b2Body* ground_ = nullptr;
  std::vector<b2Body*> bodies_;
  std::vector<int> freeBodies_;
  double robotRadius_;
  double robotMass_;
};

}  // namespace kgp::sim

#endif
