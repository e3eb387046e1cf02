#include "core/sim/world_def.h"

namespace kgp::sim {
namespace {

// ORDER: ObjectType.
const char* const kObjectTypeNames[] = {"brick", "cork", "box", "lamp", "lightbox"};
static_assert(sizeof kObjectTypeNames / sizeof kObjectTypeNames[0] == kObjectTypeCount, "ORDER: ObjectType");

}  // namespace

const char* ObjectTypeName(ObjectType type) { return kObjectTypeNames[static_cast<int>(type)]; }

bool ParseObjectType(const std::string& name, ObjectType* out) {
  for (int i = 0; i < kObjectTypeCount; ++i) {
    if (name == kObjectTypeNames[i]) {
      *out = static_cast<ObjectType>(i);
      return true;
    }
  }
  return false;
}

WorldDef WithoutNoise(WorldDef def) {
  def.noise = NoiseDef{0, 0, 0};
  return def;
}

}  // namespace kgp::sim
