// The analytic contact model: a robot's disc against static geometry (internal to core/sim).
//
// A robot that can reach only the arena's walls and static obstacles (bricks, corks, light
// boxes) is not simulated by Box2D. It moves by the free-space integration scheme, and after
// each sub-step its disc is projected out of every shape it overlaps, along the shortest way
// out: the part of the move into a surface is cancelled, the part along it is kept, so the
// robot slides along walls and around corners without friction and never penetrates them.
// Heading is not affected (the disc is round and the wheels keep turning it as commanded).
// Box2D stays for bodies that push each other: movable boxes and robot against robot.
#ifndef KGP_SIM_DETAIL_CONTACT_H
#define KGP_SIM_DETAIL_CONTACT_H

#include <vector>

#include "core/sim/detail/world_impl.h"

namespace kgp::sim {

/// Moves the centre `*p` of a disc of `radius` out of the walls of the arena [0, w] × [0, h]
/// and out of `solids` (robots among them are ignored). `previous` is where the disc stood
/// before the move, free of overlap; if the shapes hem the disc in so that no projection frees
/// it, it goes back there. Returns true if the disc touched anything (a projection moved it).
bool ResolveStaticContacts(Vec2 arena, double radius, const std::vector<Solid>& solids, Vec2 previous, Vec2* p);

/// How far the disc at `p` overlaps the walls or `solids` (0 if it overlaps nothing).
double DeepestOverlap(Vec2 arena, double radius, const std::vector<Solid>& solids, Vec2 p);

}  // namespace kgp::sim

#endif
