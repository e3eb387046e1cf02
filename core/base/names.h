// "Did you mean ...?": the closest of a set of known names to a mistyped one, for the
// diagnostics of every parser (fitness scripts, program text, experiment keys).
#ifndef KGP_BASE_NAMES_H
#define KGP_BASE_NAMES_H

#include <string>
#include <string_view>
#include <vector>

namespace kgp::base {

/// The candidate closest to `name` by edit distance (adjacent swaps count as one edit): at
/// most 1 edit for names of 1 to 3 characters, 2 otherwise; a difference of case only wins
/// outright. Empty if none is that close.
std::string ClosestName(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace kgp::base

#endif
