// World files: the "world/1" JSON format (docs/file-formats.md) and the classic Khepera
// Simulator 2.0 ".world" text format (import only).
//
// Loading fills defaults for missing keys, validates every value, and reports problems as
// Diagnostics naming the JSON path (or line and column for syntax errors); unknown keys are
// errors by default (typos must not pass silently) or warnings when reading share links.
#ifndef KGP_SIM_WORLD_FILE_H
#define KGP_SIM_WORLD_FILE_H

#include <string>
#include <string_view>

#include "core/base/diagnostic.h"
#include "core/base/json.h"
#include "core/sim/world_def.h"

namespace kgp::sim {

inline constexpr const char* kWorldKind = "world/1";

/// Parses world/1 text; false (with diagnostics) on any error.
bool ParseWorld(std::string_view text, WorldDef* out, base::Diagnostics* diagnostics,
                base::UnknownKeys unknown = base::UnknownKeys::kError);
/// Reads a world from an already parsed JSON value whose path is `path` (e.g. "/world"
/// inside an experiment file).
bool WorldFromJson(const base::Json& json, const std::string& path, WorldDef* out, base::Diagnostics* diagnostics,
                   base::UnknownKeys unknown = base::UnknownKeys::kError);
/// The world as JSON, writing only values that differ from the defaults (plus kind and size).
base::Json WorldToJson(const WorldDef& def);
/// WorldToJson as file text.
std::string SerializeWorld(const WorldDef& def);

/// Parses a Khepera Simulator 2.0 world (1000 × 1000 mm, origin top-left, y down): 7 header
/// lines, 8000 comma-terminated hex bitmap words that are skipped, then records
/// `type,x,y,angle_deg,more` — 0 brick 20 × 50 mm, 1 lamp, 2 cork Ø 16 mm. Both dialects are
/// read (the first record may follow the bitmap on the same line). A file without a robot
/// gets one at (500, 500) heading 90°.
bool ParseClassicWorld(std::string_view text, WorldDef* out, base::Diagnostics* diagnostics);

}  // namespace kgp::sim

#endif
