// Helpers shared by the GP tests.
#ifndef KGP_TESTS_GP_GP_TEST_UTIL_H
#define KGP_TESTS_GP_GP_TEST_UTIL_H

#include <cstdint>
#include <string>

#include "core/base/diagnostic.h"
#include "core/base/rng.h"
#include "core/gp/method.h"

namespace kgp::gp::testing {

/// Plausible sensor readings: IR 0..1023, light 50..500.
inline ProgramInputs RandomInputs(base::Rng& rng) {
  ProgramInputs in;
  for (int i = 0; i < 8; ++i) {
    in.s[i] = static_cast<std::int32_t>(base::UniformInt(rng, 1024));
    in.l[i] = base::UniformIntRange(rng, 50, 500);
  }
  return in;
}

/// Inputs s_i = sBase + i, l_i = lBase + i.
inline ProgramInputs CountingInputs(std::int32_t sBase, std::int32_t lBase) {
  ProgramInputs in;
  for (int i = 0; i < 8; ++i) {
    in.s[i] = sBase + i;
    in.l[i] = lBase + i;
  }
  return in;
}

/// The first diagnostic as "line:col: message" (or "path: message" without a line).
inline std::string First(const base::Diagnostics& ds) {
  if (ds.empty()) return "(no diagnostics)";
  const base::Diagnostic& d = ds[0];
  if (d.line > 0) return std::to_string(d.line) + ":" + std::to_string(d.column) + ": " + d.message;
  return d.path + ": " + d.message;
}

}  // namespace kgp::gp::testing

#endif
