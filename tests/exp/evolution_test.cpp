// The evolution loop's pieces that can be checked on their own.
#include <catch2/catch.hpp>

#include <vector>

#include "core/exp/evolution.h"

namespace kgp::exp {
namespace {

std::vector<int> Order(const std::vector<Contestant>& ranked) {
  std::vector<int> order;
  for (const Contestant& c : ranked) order.push_back(c.index);
  return order;
}

}  // namespace

TEST_CASE("elitism moves a losing champion to second place and leaves the rest in order", "[exp][evolution]") {
  const std::vector<Contestant> ranked = {{7, 9}, {3, 8}, {5, 7}, {1, 6}};
  auto spared = [&](int champion) {
    std::vector<Contestant> r = ranked;
    SpareChampion(champion, &r);
    return Order(r);
  };
  CHECK(spared(7) == std::vector<int>{7, 3, 5, 1});  // a winner: nothing changes
  CHECK(spared(3) == std::vector<int>{7, 3, 5, 1});
  CHECK(spared(5) == std::vector<int>{7, 5, 3, 1});  // third: 3 and 1 are replaced
  CHECK(spared(1) == std::vector<int>{7, 1, 3, 5});  // last: 3 and 5 are replaced
  CHECK(spared(42) == std::vector<int>{7, 3, 5, 1});  // not in this tournament

  std::vector<Contestant> six = {{0, 6}, {1, 5}, {2, 4}, {3, 3}, {4, 2}, {5, 1}};
  SpareChampion(3, &six);  // fourth of six is not a loser
  CHECK(Order(six) == std::vector<int>{0, 1, 2, 3, 4, 5});
  SpareChampion(4, &six);
  CHECK(Order(six) == std::vector<int>{0, 4, 1, 2, 3, 5});
}

}  // namespace kgp::exp
