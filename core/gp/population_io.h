// The population JSON shared by the methods' Save and Load:
//
//   {"method": "tree", "population": ["(m1 s0)\n(m2 (Add s1 3))\n", ...]}
//
// one program text per individual (the same text ProgramText shows), plus method-specific keys
// the method reads itself (e.g. linear GP's "registers").
#ifndef KGP_GP_POPULATION_IO_H
#define KGP_GP_POPULATION_IO_H

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/diagnostic.h"
#include "core/base/json.h"

namespace kgp::gp {

/// Most individuals a saved population may hold.
inline constexpr int kMaxSavedPopulation = 1 << 20;

/// {"method": method, "population": texts}.
base::Json PopulationJson(std::string_view method, const std::vector<std::string>& texts);

/// Parses one individual's text, keeping the result; false with located text diagnostics.
using ParseIndividual = std::function<bool(const std::string& text, base::Diagnostics* errors)>;

/// Reads "method" (required, must equal `method`) and "population" (required, a non-empty
/// array of strings) through `reader`, calling `parse` on each text in order. A text's
/// diagnostics are re-addressed to its JSON path ("/population/3: line 2, column 5: ...").
/// Returns false if anything was wrong (all problems found are reported).
bool ReadPopulation(base::ObjectReader* reader, std::string_view method, const ParseIndividual& parse,
                    base::Diagnostics* errors);

}  // namespace kgp::gp

#endif
