/// @file
/// A stable sort by unsigned 64-bit keys, a byte at a time (least significant first): linear,
/// and free of the unpredictable branches of a comparison sort, which cost the planar
/// subdivision's sorts of its edges and nodes more than their comparisons.
#pragma once

#include <array>
#include <bit>
#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

namespace cdf {

/// A double's order as an unsigned key: monotone over the doubles that are not NaN, with -0
/// and +0 the same key (they compare equal).
inline std::uint64_t order_key(double v) {
  constexpr std::uint64_t sign = std::uint64_t{1} << 63;
  const auto bits = std::bit_cast<std::uint64_t>(v + 0.0);  // -0 + 0 is +0
  return (bits & sign) != 0 ? ~bits : bits | sign;
}

/// Reorders `order` stably by keys[order[i]]: after it, the keys along `order` ascend, and
/// indices with equal keys keep their relative order. Sorting by a secondary key first and
/// then by the primary one sorts by both.
inline void stable_sort_by(std::vector<std::uint32_t>& order, std::span<const std::uint64_t> keys) {
  struct Item {
    std::uint64_t key;
    std::uint32_t index;
  };
  const std::size_t n = order.size();
  if (n < 2) return;
  // Written whole before they are read: not zeroed first.
  auto items = std::make_unique_for_overwrite<Item[]>(n);
  auto moved = std::make_unique_for_overwrite<Item[]>(n);
  // Bytes every key shares leave the order as it is: only the others are counted and passed.
  std::uint64_t all = ~std::uint64_t{0}, any = 0;
  for (std::size_t i = 0; i < n; ++i) {
    items[i] = {keys[order[i]], order[i]};
    all &= items[i].key;
    any |= items[i].key;
  }
  std::array<int, 8> varying;
  int passes = 0;
  for (int d = 0; d < 8; ++d)
    if (((all ^ any) >> (8 * d) & 255) != 0) varying[passes++] = d;
  std::array<std::array<std::uint32_t, 256>, 8> count{};
  for (std::size_t i = 0; i < n; ++i)
    for (int p = 0; p < passes; ++p) ++count[p][items[i].key >> (8 * varying[p]) & 255];
  for (int p = 0; p < passes; ++p) {
    const int shift = 8 * varying[p];
    std::uint32_t start = 0;
    for (std::uint32_t& c : count[p]) start += std::exchange(c, start);
    for (std::size_t i = 0; i < n; ++i) moved[count[p][items[i].key >> shift & 255]++] = items[i];
    items.swap(moved);
  }
  for (std::size_t i = 0; i < n; ++i) order[i] = items[i].index;
}

}  // namespace cdf
