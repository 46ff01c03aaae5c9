#include "dim2/box_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace cdf {
namespace {

/// Every box holding a point is among the point's cell's boxes, listed in insertion order.
TEST(BoxGrid, ACellListsEveryBoxHoldingItsPoints) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1), size(0, 0.3);
  std::vector<Box<2>> boxes;
  for (int i = 0; i < 300; ++i) {
    const Vec<2> lo(u(rng), u(rng));
    boxes.push_back({lo, (lo + Vec<2>(size(rng), i % 7 == 0 ? 0.0 : size(rng))).cwiseMin(1.0)});
  }
  boxes.push_back({Vec<2>(0, 0), Vec<2>(1, 1)});
  BoxGrid grid({Vec<2>(0, 0), Vec<2>(1, 1)}, boxes.size());
  for (std::uint32_t i = 0; i < boxes.size(); ++i) grid.insert(i, boxes[i]);
  for (int t = 0; t < 2000; ++t) {
    // Points on box sides too: the corners of random boxes.
    const Vec<2> q = t % 2 ? Vec<2>(u(rng), u(rng)) : boxes[t % boxes.size()].hi;
    const auto near = grid.near(q);
    ASSERT_TRUE(std::is_sorted(near.begin(), near.end()));
    for (std::uint32_t i = 0; i < boxes.size(); ++i) {
      const bool holds =
          (q.array() >= boxes[i].lo.array()).all() && (q.array() <= boxes[i].hi.array()).all();
      if (!holds) continue;
      ASSERT_TRUE(std::binary_search(near.begin(), near.end(), i)) << t << " " << i;
    }
  }
}

}  // namespace
}  // namespace cdf
