// Helpers shared by the simulator tests.
#ifndef KGP_TESTS_SIM_SIM_TEST_UTIL_H
#define KGP_TESTS_SIM_SIM_TEST_UTIL_H

#include <fstream>
#include <sstream>
#include <string>

#include "core/sim/world.h"
#include "core/sim/world_def.h"

namespace kgp::sim::testing {

/// An empty 1 m arena with one robot at `pos`, heading `headingDeg`, noise off.
inline WorldDef EmptyArena(Vec2 pos = {500, 500}, double headingDeg = 0) {
  WorldDef w;
  w.size = {1000, 1000};
  w.noise = {0, 0, 0};
  w.robots.push_back({pos, headingDeg});
  return w;
}

inline ObjectDef Brick(Vec2 pos, Vec2 size, double angle = 0) {
  ObjectDef o;
  o.type = ObjectType::kBrick;
  o.pos = pos;
  o.size = size;
  o.angle = angle;
  return o;
}

inline ObjectDef Lamp(Vec2 pos) {
  ObjectDef o;
  o.type = ObjectType::kLamp;
  o.pos = pos;
  return o;
}

inline std::string ReadText(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

inline std::string SourcePath(const std::string& relative) { return std::string(KGP_SOURCE_DIR) + "/" + relative; }

}  // namespace kgp::sim::testing

#endif
