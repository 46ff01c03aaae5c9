/// @file
/// Sorting pairs of 32-bit indices (edges, joins) in lexicographic order.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <vector>

namespace cdf {

/// Sorts the pairs lexicographically. Bucketed by their first index in one counting pass and
/// each bucket's few second indices then sorted, where the first indices are dense (a mesh's
/// edges by node); as 64-bit keys first << 32 | second otherwise. std::sort on the pairs
/// themselves compares through std::array's operator<=>, an element at a time: sorting a 3D
/// offset surface's millions of joins that way cost more than their search.
inline void sort_index_pairs(std::vector<std::array<std::uint32_t, 2>>& pairs) {
  std::uint32_t highest = 0;
  for (const auto& p : pairs) highest = std::max(highest, p[0]);
  if (std::uint64_t{highest} > 4 * std::uint64_t{pairs.size()} + 1024) {
    std::vector<std::uint64_t> keys(pairs.size());
    for (std::size_t i = 0; i < pairs.size(); ++i)
      keys[i] = std::uint64_t{pairs[i][0]} << 32 | pairs[i][1];
    std::sort(keys.begin(), keys.end());
    for (std::size_t i = 0; i < pairs.size(); ++i)
      pairs[i] = {static_cast<std::uint32_t>(keys[i] >> 32), static_cast<std::uint32_t>(keys[i])};
    return;
  }
  std::vector<std::uint32_t> begin(std::size_t{highest} + 2, 0);
  for (const auto& p : pairs) ++begin[p[0] + 1];
  std::partial_sum(begin.begin(), begin.end(), begin.begin());
  std::vector<std::uint32_t> second(pairs.size()), fill(begin.begin(), begin.end() - 1);
  for (const auto& p : pairs) second[fill[p[0]]++] = p[1];
  for (std::uint32_t first = 0; first <= highest; ++first) {
    // A bucket holds a node's few edges: sorted by insertion, in place of a call to std::sort.
    for (std::uint32_t i = begin[first]; i < begin[first + 1]; ++i) {
      const std::uint32_t value = second[i];
      std::uint32_t j = i;
      for (; j > begin[first] && pairs[j - 1][1] > value; --j) pairs[j] = pairs[j - 1];
      pairs[j] = {first, value};
    }
  }
}

}  // namespace cdf
