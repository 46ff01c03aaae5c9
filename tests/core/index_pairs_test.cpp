#include "core/index_pairs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <random>
#include <vector>

namespace cdf {
namespace {

using Pairs = std::vector<std::array<std::uint32_t, 2>>;

/// Random pairs with repeats, first indices below `first_range` (dense ones take the buckets,
/// sparse ones the keys), against std::sort.
TEST(SortIndexPairs, EqualsStdSortOnDenseAndSparsePairs) {
  std::mt19937 rng(7);
  for (const std::uint32_t first_range : {1u, 50u, 1000u, 4000000000u}) {
    for (const std::size_t count : {0u, 1u, 2u, 17u, 5000u}) {
      std::uniform_int_distribution<std::uint32_t> first(0, first_range - 1), second(0, 30);
      Pairs pairs(count);
      for (auto& p : pairs) p = {first(rng), second(rng)};
      if (count > 2) pairs[count - 1] = pairs[0];  // a repeat
      Pairs expected = pairs;
      std::sort(expected.begin(), expected.end());
      sort_index_pairs(pairs);
      EXPECT_EQ(pairs, expected) << "first indices below " << first_range << ", " << count;
    }
  }
}

TEST(SortIndexPairs, KeepsExtremeIndices) {
  Pairs pairs{{UINT32_MAX, 0}, {0, UINT32_MAX}, {UINT32_MAX, UINT32_MAX}, {0, 0}};
  sort_index_pairs(pairs);
  EXPECT_EQ(pairs, (Pairs{{0, 0}, {0, UINT32_MAX}, {UINT32_MAX, 0}, {UINT32_MAX, UINT32_MAX}}));
}

}  // namespace
}  // namespace cdf
