#include "core/base/names.h"

#include <algorithm>
#include <vector>

namespace kgp::base {

namespace {

// Edit distance counting an insertion, a deletion, a substitution or a swap of two neighbours
// as one edit (optimal string alignment); `limit + 1` as soon as it must exceed `limit`.
int EditDistance(std::string_view a, std::string_view b, int limit) {
  std::size_t longer = std::max(a.size(), b.size()), shorter = std::min(a.size(), b.size());
  if (static_cast<int>(longer - shorter) > limit) return limit + 1;
  std::vector<int> before(b.size() + 1), previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = static_cast<int>(i);
    int best = current[0];
    for (std::size_t j = 1; j <= b.size(); ++j) {
      int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        current[j] = std::min(current[j], before[j - 2] + 1);
      best = std::min(best, current[j]);
    }
    if (best > limit) return limit + 1;
    std::swap(before, previous);
    std::swap(previous, current);
  }
  return std::min(previous[b.size()], limit + 1);
}

bool SameIgnoringCase(std::string_view a, std::string_view b) {
  auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (lower(a[i]) != lower(b[i])) return false;
  return true;
}

}  // namespace

std::string ClosestName(std::string_view name, const std::vector<std::string>& candidates) {
  // Long names are never typos of short ones, and bounding them keeps the search cheap.
  constexpr std::size_t kLongest = 64;
  if (name.size() < 2 || name.size() > kLongest) return {};  // any one letter is one edit from another
  for (const std::string& c : candidates)                    // a difference of case only beats any other
    if (c != name && SameIgnoringCase(c, name)) return c;
  int limit = name.size() <= 3 ? 1 : 2;
  std::string best;
  int bestDistance = limit + 1;
  for (const std::string& c : candidates) {
    if (c.size() > kLongest || c == name) continue;
    int d = EditDistance(name, c, std::min(limit, bestDistance - 1));
    if (d < bestDistance) {
      bestDistance = d;
      best = c;
    }
  }
  return best;
}

}  // namespace kgp::base
