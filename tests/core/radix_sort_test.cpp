#include "core/radix_sort.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <tuple>

namespace cdf::test {
namespace {

/// order_key orders doubles as < does, and equal doubles (-0 and +0 among them) get equal keys:
/// every pair from random bit patterns (subnormals and infinities included), signed zeros,
/// extremes and near-ties.
TEST(RadixSort, OrderKeyOrdersAsDoublesCompare) {
  std::mt19937_64 rng(11);
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                -1.0,
                                std::numeric_limits<double>::min(),
                                -std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::denorm_min(),
                                -std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::max(),
                                -std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                std::nextafter(1.0, 2.0),
                                std::nextafter(-1.0, -2.0)};
  while (values.size() < 300) {
    const double v = std::bit_cast<double>(rng());
    if (!std::isnan(v)) values.push_back(v);
  }
  for (const double a : values) {
    for (const double b : values) {
      SCOPED_TRACE(testing::Message() << a << " " << b);
      EXPECT_EQ(order_key(a) < order_key(b), a < b);
      EXPECT_EQ(order_key(a) == order_key(b), a == b);
    }
  }
}

/// stable_sort_by equals std::stable_sort by the same keys, from any starting order: keys with
/// many ties, keys sharing all but one byte, all equal keys, and full 64-bit keys; and two
/// passes sort by (primary, secondary).
TEST(RadixSort, EqualsStableSort) {
  std::mt19937_64 rng(5);
  for (const std::size_t n : {0, 1, 2, 3, 17, 1000, 20000}) {
    for (int kind = 0; kind < 4; ++kind) {
      SCOPED_TRACE(testing::Message() << "n " << n << " kind " << kind);
      std::vector<std::uint64_t> keys(n);
      for (auto& k : keys) {
        const std::uint64_t r = rng();
        k = kind == 0 ? r % 7 : kind == 1 ? (r % 256) << 40 : kind == 2 ? 42 : r;
      }
      std::vector<std::uint32_t> order(n);
      std::iota(order.begin(), order.end(), 0u);
      std::shuffle(order.begin(), order.end(), rng);
      std::vector<std::uint32_t> expected = order;
      std::stable_sort(expected.begin(), expected.end(),
                       [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
      stable_sort_by(order, keys);
      EXPECT_EQ(order, expected);
    }
  }
  const std::size_t n = 5000;
  std::vector<std::uint64_t> primary(n), secondary(n);
  for (std::size_t i = 0; i < n; ++i) {
    primary[i] = rng() % 3;
    secondary[i] = order_key(double(rng() % 50) - 25.0);
  }
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::vector<std::uint32_t> expected = order;
  std::sort(expected.begin(), expected.end(), [&](std::uint32_t a, std::uint32_t b) {
    return std::tie(primary[a], secondary[a], a) < std::tie(primary[b], secondary[b], b);
  });
  stable_sort_by(order, secondary);
  stable_sort_by(order, primary);
  EXPECT_EQ(order, expected);
}

}  // namespace
}  // namespace cdf::test
