// Tables indexed by an enum — one row per member, in the enum's order, each row naming its
// member — and the compile-time check that keeps them so:
//
//   enum class Color { kRed, kGreen, kCount };
//   struct ColorInfo { Color color; const char* name; };
//   constexpr ColorInfo kColors[] = {{Color::kRed, "red"}, {Color::kGreen, "green"}};
//   static_assert(base::IsEnumTable(kColors, &ColorInfo::color), "ORDER Color");
//
// Adding a member without its row (or rows out of order) then fails to compile. Every enum
// that is counted ends with a kCount sentinel, so there is one way to write its size.
#ifndef KGP_BASE_ENUM_TABLE_H
#define KGP_BASE_ENUM_TABLE_H

#include <cstddef>

namespace kgp::base {

/// The number of members of an enum that ends with the sentinel kCount.
template <typename Enum>
constexpr int EnumCount() {
  return static_cast<int>(Enum::kCount);
}

/// True if `rows` has one row per member of Enum (up to kCount) and row i names member i.
template <typename Enum, typename Row, std::size_t N>
constexpr bool IsEnumTable(const Row (&rows)[N], Enum Row::*member) {
  if (N != static_cast<std::size_t>(Enum::kCount)) return false;
  for (std::size_t i = 0; i < N; ++i)
    if (static_cast<std::size_t>(rows[i].*member) != i) return false;
  return true;
}

}  // namespace kgp::base

#endif
