#include "core/sorted_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace cdf::test {
namespace {

/// count_below and count_at_most give std::lower_bound's and std::upper_bound's indices: on
/// every length from 0 to 130, with runs of equal values, for queries below, among, equal to
/// and above the values.
TEST(SortedSearch, CountsAsTheStandardBoundsDo) {
  std::mt19937 rng(5);
  for (std::size_t n = 0; n <= 130; ++n) {
    std::vector<double> values(n);
    std::uniform_int_distribution<int> small(0, int(n / 3) + 1);
    for (double& v : values) v = small(rng) * 0.5;
    std::sort(values.begin(), values.end());
    std::vector<double> queries = {-1.0, 1e9};
    for (const double v : values) queries.insert(queries.end(), {v, v - 0.25, v + 0.25});
    for (const double x : queries) {
      EXPECT_EQ(count_below(values, x),
                std::size_t(std::lower_bound(values.begin(), values.end(), x) - values.begin()))
          << n << " " << x;
      EXPECT_EQ(count_at_most(values, x),
                std::size_t(std::upper_bound(values.begin(), values.end(), x) - values.begin()))
          << n << " " << x;
    }
  }
}

}  // namespace
}  // namespace cdf::test
