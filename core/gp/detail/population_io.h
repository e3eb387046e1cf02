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

/// What a method saves beside its population (linear GP's "registers", MA's "rates", ARL's
/// function set), read with the population all or nothing.
struct SavedKeys {
  /// Every key of the method's own. When reading stops early (a broken population, or `before`
  /// failed) they are only marked as known, so that one problem is not also reported as
  /// unknown keys.
  std::vector<std::string_view> keys;
  /// Reads what the texts are parsed against (ARL's function set), before them; false: the
  /// texts are not read. None: nothing to read first.
  std::function<bool(base::ObjectReader* reader)> before;
  /// Reads the rest once every text has parsed, given the number of individuals. None: nothing.
  std::function<void(base::ObjectReader* reader, std::size_t count)> after;
};

/// Reads a whole saved population (`extra.before`, ReadPopulation, then `extra.after`; unknown
/// keys are errors), parsing each text with `parse(text, &individual, textErrors)`. Returns
/// true and replaces *population only if nothing was wrong; otherwise *population is unchanged.
template <typename Individual, typename Parse>
bool LoadPopulation(const base::Json& json, std::string_view method, Parse parse, std::vector<Individual>* population,
                    base::Diagnostics* errors, const SavedKeys& extra = {});

// [SECTION] Implementation ------------------------------------------------------------------------

namespace detail {
// LoadPopulation without the individuals' type: `parse` keeps each individual itself.
bool ReadSavedPopulation(const base::Json& json, std::string_view method, const ParseIndividual& parse,
                         const SavedKeys& extra, base::Diagnostics* errors);
}  // namespace detail

template <typename Individual, typename Parse>
bool LoadPopulation(const base::Json& json, std::string_view method, Parse parse, std::vector<Individual>* population,
                    base::Diagnostics* errors, const SavedKeys& extra) {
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
