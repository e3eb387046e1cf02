// Internals of sim::World shared by world.cpp (slots, editing, stepping) and
// world_sensing.cpp (scene queries, sensors). Not part of the public API.
#ifndef KGP_SIM_DETAIL_WORLD_IMPL_H
#define KGP_SIM_DETAIL_WORLD_IMPL_H

#include <cstdint>
#include <memory>
#include <vector>

#include "core/base/rng.h"
#include "core/sim/detail/physics.h"
#include "core/sim/world.h"

namespace kgp::sim {

/// An obstacle's shape in the world frame.
struct Solid {
  bool isCircle = false;
  Circle circle;
  Rect rect;
  Vec2 center;               ///< centre of the shape's bounding circle
  double boundRadius = 0;    ///< radius of a circle enclosing the shape
  int object = -1;  ///< object slot, or -1 for a robot
  int robot = -1;   ///< robot slot, or -1 for an object
  bool movable = false;  ///< a box, which Box2D moves
};

/// How a robot moves in one step: by the free-space integration (nothing within reach), with
/// the analytic contact model (only static geometry within reach, detail/contact.h), or in
/// Box2D (a box or another robot within reach).
enum class RobotMotion { kFree, kContact, kPhysics };

struct ObjectSlot {
  ObjectDef def;
  Solid solid;          ///< valid for obstacles
  std::uint32_t generation = 0;
  bool alive = false;
  int body = -1;        ///< physics body, -1 for lamps
  std::uint64_t order = 0;  ///< insertion serial, for Objects() order
};

struct RobotSlot {
  RobotState state;
  std::uint32_t generation = 0;
  bool alive = false;
  int body = -1;
  bool bodyStale = false;  ///< moved by kinematics since the physics body was last set
  RobotMotion motion = RobotMotion::kFree;  ///< how this step moves the robot (World::PlanMotion)
  bool parked = false;       ///< its Box2D body sleeps where the robot stood at the last park
  base::Rng motorRng, irRng, lightRng;
  double speed = 0, turnRate = 0;  ///< this step's forward speed (mm/s) and turn rate (rad/s)
  double clearance = 0;     ///< body to the nearest wall or object (not robots), mm, after the step
  double boxClearance = 0;  ///< body to the nearest movable box, mm, after the step
};

/// Object slots listed per cell of a uniform grid, each cell's list in slot order (a compact
/// CSR layout: no list per cell, which made large arenas slow to build). Points and boxes
/// outside the grid fall into its edge cells.
class CellLists {
 public:
  struct Box {
    int slot;
    Vec2 lo, hi;
  };
  struct Range {
    const int* first;
    const int* last;
    const int* begin() const { return first; }
    const int* end() const { return last; }
  };
  /// Lays cells of `cellMm` from `origin` over `extent` (mm) and lists each box's slot in
  /// every cell the box meets.
  void Build(Vec2 origin, Vec2 extent, double cellMm, const std::vector<Box>& boxes);
  int CellX(double x) const;
  int CellY(double y) const;
  /// The slots listed in cells x0..x1 of row y, cell by cell (a slot may appear in several).
  Range Row(int y, int x0, int x1) const;
  bool Empty() const { return items_.empty(); }

 private:
  double cellMm_ = 1;
  int nx_ = 0, ny_ = 0;
  Vec2 origin_;
  std::vector<int> cellStart_;  // cell c lists items_[cellStart_[c] .. cellStart_[c + 1])
  std::vector<int> items_;
};

/// Where the objects that do not move are, for the scene queries: static obstacles per cell of
/// their bounds, light emitters per cell of the area they may light a sensor from, and the
/// boxes (which move, and are few). Rebuilt after every edit.
class StaticGrid {
 public:
  void Build(Vec2 arenaSize, const std::vector<ObjectSlot>& objects);
  /// Appends the slots of static obstacles whose bounds meet [lo, hi] (each once).
  void Query(Vec2 lo, Vec2 hi, std::vector<int>* out) const;
  /// The emitters whose light may reach a sensor of a robot centred at `p`, in slot order:
  /// every one whose range plus the sensors' mount radius and 1 mm covers `p`, and others.
  CellLists::Range EmittersNear(Vec2 p) const;
  /// The slots of the live boxes, in slot order.
  const std::vector<int>& Boxes() const { return boxes_; }

 private:
  static constexpr double kCellMm = 50;

  CellLists obstacles_, emitters_;
  std::vector<int> boxes_;
  mutable std::vector<std::uint32_t> stamp_;  // per object slot: last query that listed it
  mutable std::uint32_t queryId_ = 0;
};

/// Sensor geometry in the robot frame, precomputed from the KheperaDef.
struct SensorRay {
  Vec2 dir;          ///< unit direction, robot frame
  double cosOffset;  ///< cos of the angle from the sensor's axis
  double weight;     ///< share of this ray in the reading (the rays of a sensor sum to 1)
  double length;     ///< mm from the sensor to where the ray's gap reaches kIrReachMm
};

struct SensorGeometry {
  Vec2 pos[kSensorCount];
  Vec2 axis[kSensorCount];
  double inset[kSensorCount];  ///< distance from the sensor to the body's tangent across its axis
  std::vector<SensorRay> rays[kSensorCount];
  double maxRayLength = 0;     ///< mm from a sensor
  double mountRadius = 0;      ///< mm from the robot's centre to its farthest sensor
};

struct World::Impl {
  explicit Impl(const WorldDef& def);

  std::vector<ObjectSlot> objects;
  std::vector<RobotSlot> robots;
  std::unique_ptr<Physics> physics;
  StaticGrid grid;
  SensorGeometry sensors;
  std::uint64_t objectSerial = 0;
  std::uint64_t robotSerial = 0;
  double radius = 27.5;
  double gatherRadius = 0;  ///< mm around a robot's centre that sensing and clearance look at

  // Scratch space reused every step (no allocation in the steady state).
  mutable std::vector<int> scratchSlots;
  mutable std::vector<Solid> scratchSolids;
  mutable std::vector<int> scratchEmitters;
  std::vector<Pose> scratchPoses;     // robots' poses before the step
  std::vector<char> scratchTouched;   // per robot slot: touched something during the step
};

/// Builds the world-frame shape of an obstacle definition.
Solid MakeSolid(const ObjectDef& def);
/// The shape of a robot's body.
Solid MakeRobotSolid(Vec2 pos, double radius, int robotSlot);
/// Precomputes the sensor layout for a robot model.
SensorGeometry MakeSensorGeometry(const KheperaDef& k);
/// Appends the obstacles near `center` within `radius` (static, boxes, and other robots
/// unless `withRobots` is false) to `out`; skips robot slot `self`.
void GatherSolids(const World::Impl& w, const WorldDef& def, Vec2 center, double radius, int self,
                  bool withRobots, std::vector<Solid>* out);
/// Distances (mm, negative = overlap) from a disc to what lies around it.
struct DiscClearances {
  double toObjects = kNoHit;   ///< to the walls and the objects
  double toBoxes = kNoHit;     ///< to the movable boxes (kNoHit if none)
  double toAnything = kNoHit;  ///< to the walls, objects and robots
};
/// The clearances of a disc of `radius` at `p` among `solids` in the arena.
DiscClearances Clearances(Vec2 p, double radius, Vec2 arena, const std::vector<Solid>& solids);
/// Distance from p to the solid's boundary (negative inside a circle, 0 inside a rectangle).
double DistanceToSolid(Vec2 p, const Solid& s);
/// Distance along the unit `dir` from `p` (inside the arena) to the nearest wall.
double RayWalls(Vec2 p, Vec2 dir, Vec2 arena);
/// Distance along the unit `dir` from `p` to the solid, kNoHit if missed or beyond maxT.
double RaySolid(Vec2 p, Vec2 dir, const Solid& s, double maxT);
/// Noise-free IR and light values of a robot at `pose`, given the solids around it, as reals.
void SenseRaw(const World::Impl& w, const WorldDef& def, const Pose& pose, int self,
              const std::vector<Solid>& solids, double ir[kSensorCount], double light[kSensorCount]);
/// Rounds raw values to integer readings, applying the noise model when enabled.
SensorReadings Quantize(const double ir[kSensorCount], const double light[kSensorCount], const NoiseDef& noise,
                        base::Rng* irRng, base::Rng* lightRng);

}  // namespace kgp::sim

#endif
