// The population JSON shared by the methods' Save and Load:
//
//   {"method": "tree", "population": ["(m1 s0)\n(m2 (Add s1 3))\n", ...]}
//
// one program text per individual (the same text ProgramText shows), plus method-specific keys
// the method reads itself (e.g. linear GP's "registers").
#ifndef KGP_GP_DETAIL_POPULATION_IO_H
#define KGP_GP_DETAIL_POPULATION_IO_H

#include <functional>
#include <string>
#include <string_view>
#include <utility>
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

/// Appends the diagnostics of the text held by the JSON string at `path` to *errors,
/// re-addressed to that path with their line and column moved into the message ("line 2,
/// column 5: ..."): the position is inside the string, not the JSON file.
void AddressTextErrors(const base::Diagnostics& textErrors, const std::string& path, base::Diagnostics* errors);

/// A method's own key beside the population (linear GP's "registers", MA's "rates"). `read` is
/// called with the number of individuals once every text has parsed; otherwise the key is only
/// marked as known, so that a broken population is not also reported as an unknown key.
struct SavedKey {
  std::string_view key;  ///< empty: the method has no key of its own
  std::function<void(base::ObjectReader* reader, std::size_t count)> read;
};

/// Reads a whole saved population (ReadPopulation, then `extra`; unknown keys are errors),
/// parsing each text with `parse(text, &individual, textErrors)`. Returns true and replaces
/// *population only if nothing was wrong; otherwise *population is unchanged.
template <typename Individual, typename Parse>
bool LoadPopulation(const base::Json& json, std::string_view method, Parse parse, std::vector<Individual>* population,
                    base::Diagnostics* errors, const SavedKey& extra = {});

// --- Implementation ---------------------------------------------------------------------------

namespace detail {
// LoadPopulation without the individuals' type: `parse` keeps each individual itself.
bool ReadSavedPopulation(const base::Json& json, std::string_view method, const ParseIndividual& parse,
                         const SavedKey& extra, base::Diagnostics* errors);
}  // namespace detail

template <typename Individual, typename Parse>
bool LoadPopulation(const base::Json& json, std::string_view method, Parse parse, std::vector<Individual>* population,
                    base::Diagnostics* errors, const SavedKey& extra) {
  std::vector<Individual> loaded;
  auto parseNext = [&](const std::string& text, base::Diagnostics* textErrors) {
    loaded.emplace_back();
    return parse(text, &loaded.back(), textErrors);
  };
  if (!detail::ReadSavedPopulation(json, method, parseNext, extra, errors)) return false;
  *population = std::move(loaded);
  return true;
}

}  // namespace kgp::gp

#endif
