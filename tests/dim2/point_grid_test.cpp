#include "dim2/point_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace cdf {
namespace {

/// The k nearest by brute force, ordered as PointGrid orders them.
std::vector<PointGrid::Hit> brute_nearest(const std::vector<Vec<2>>& xy,
                                          const std::vector<std::uint32_t>& ids, const Vec<2>& q,
                                          std::size_t k, std::uint32_t skip_below,
                                          double within2 = HUGE_VAL) {
  std::vector<PointGrid::Hit> all;
  for (const std::uint32_t id : ids)
    if (id >= skip_below && dist2<2>(q, xy[id]) <= within2)
      all.emplace_back(dist2<2>(q, xy[id]), id);
  std::sort(all.begin(), all.end());
  all.resize(std::min(all.size(), k));
  return all;
}

/// Random and lattice points (many ties, repeated ids), queries inside and far outside; the
/// single nearest point as well as the k nearest.
TEST(PointGrid, FindsTheSameNearestPointsAsBruteForce) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> lattice(0, 6);
  for (const bool on_lattice : {false, true}) {
    std::vector<Vec<2>> xy;
    xy.reserve(400);
    for (int i = 0; i < 400; ++i)
      xy.push_back(on_lattice ? Vec<2>(lattice(rng), lattice(rng) * 0.5) : Vec<2>(u(rng), u(rng)));
    std::vector<std::uint32_t> ids;
    for (std::uint32_t i = 0; i < xy.size(); i += 2) ids.push_back(i);
    ids.push_back(4);  // an id listed twice is found twice
    const PointGrid grid(xy, ids);
    std::vector<PointGrid::Hit> hits;
    for (int t = 0; t < 200; ++t) {
      const Vec<2> q = (t % 10 == 0 ? 30.0 : 1.5) * Vec<2>(u(rng), u(rng));
      ASSERT_EQ(grid.nearest(q), brute_nearest(xy, ids, q, 1, 0).front()) << "query " << t;
      for (const std::size_t k : {1, 5, 64, 1000}) {
        const std::uint32_t skip_below = t % 3 == 0 ? 100 : 0;
        grid.nearest(q, k, hits, [&](std::uint32_t id) { return id >= skip_below; });
        ASSERT_EQ(hits, brute_nearest(xy, ids, q, k, skip_below)) << "query " << t << " k " << k;
        // Bounded by a point's own distance (inclusive: that point and its ties are found).
        const double within2 = dist2<2>(q, xy[ids[std::size_t(t) % ids.size()]]);
        grid.nearest(
            q, k, hits, [&](std::uint32_t id) { return id >= skip_below; }, within2);
        ASSERT_EQ(hits, brute_nearest(xy, ids, q, k, skip_below, within2))
            << "query " << t << " k " << k << " within " << within2;
      }
    }
  }
}

/// Grown from two points, some added outside the box it was built over: after every insertion
/// the grid answers as brute force over all points so far, near them and far from them.
TEST(PointGrid, InsertedPointsAreFoundAsIfIndexedFromTheStart) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Vec<2>> xy{{0, 0}, {0.1, 0.1}};
  for (int i = 0; i < 300; ++i) xy.push_back((i % 7 == 0 ? 3.0 : 1.0) * Vec<2>(u(rng), u(rng)));
  std::vector<std::uint32_t> ids{0, 1};
  PointGrid grid(xy, ids);
  std::vector<PointGrid::Hit> hits;
  for (std::uint32_t id = 2; id < xy.size(); ++id) {
    grid.insert(id);
    ids.push_back(id);
    // Far queries search many rings, bounded through the box of the points held, which the
    // points added outside it must have grown.
    const Vec<2> q = (id % 5 == 0 ? 40.0 : 2.0) * Vec<2>(u(rng), u(rng));
    ASSERT_EQ(grid.nearest(q), brute_nearest(xy, ids, q, 1, 0).front()) << "after " << id;
    for (const std::size_t k : {1, 8, 64}) {
      grid.nearest(q, k, hits, [](std::uint32_t) { return true; });
      ASSERT_EQ(hits, brute_nearest(xy, ids, q, k, 0)) << "after " << id << " k " << k;
    }
  }
}

/// A point added outside the box the grid was built over, nearest a query far beyond both: the
/// bound for far queries must count it among the points held.
TEST(PointGrid, APointAddedOutsideIsFoundFromAfar) {
  std::vector<Vec<2>> xy;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) xy.emplace_back(0.1 * i + 0.05, 0.1 * j + 0.05);
  std::vector<std::uint32_t> ids(xy.size());
  std::iota(ids.begin(), ids.end(), 0u);
  xy.emplace_back(5, 0.5);
  PointGrid grid(xy, ids);
  grid.insert(100);
  ids.push_back(100);
  for (const Vec<2>& q : {Vec<2>(30, 30), Vec<2>(30, -30), Vec<2>(6, 40), Vec<2>(-30, 0.5)})
    EXPECT_EQ(grid.nearest(q), brute_nearest(xy, ids, q, 1, 0).front()) << q.transpose();
}

/// Every point held in a box, indexed or added (outside the grid too), is visited: random
/// boxes, and boxes whose sides pass through points.
TEST(PointGrid, VisitsEveryPointInABox) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1), size(0, 0.5);
  std::vector<Vec<2>> xy;
  xy.reserve(500);
  for (int i = 0; i < 500; ++i) xy.push_back((i % 9 == 0 ? 2.0 : 1.0) * Vec<2>(u(rng), u(rng)));
  std::vector<std::uint32_t> ids(400);
  std::iota(ids.begin(), ids.end(), 0u);
  PointGrid grid(xy, ids);
  for (std::uint32_t id = 400; id < 450; ++id) {
    grid.insert(id);
    ids.push_back(id);
  }
  for (int t = 0; t < 500; ++t) {
    const Vec<2> lo = t % 2 ? Vec<2>(2.2 * u(rng), 2.2 * u(rng)) : xy[ids[t % ids.size()]];
    const Box<2> box{lo, lo + Vec<2>(size(rng), t % 5 == 0 ? 0.0 : size(rng))};
    std::vector<std::uint32_t> seen;
    grid.for_each_near(box, [&](std::uint32_t id) { seen.push_back(id); });
    std::sort(seen.begin(), seen.end());
    for (const std::uint32_t id : ids) {
      if (!box.contains(xy[id])) continue;
      ASSERT_TRUE(std::binary_search(seen.begin(), seen.end(), id)) << t << " " << id;
    }
  }
}

TEST(PointGrid, AllPointsOnOneLineOrOnePlace) {
  const std::vector<Vec<2>> xy{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 0}};
  const PointGrid line(xy, std::vector<std::uint32_t>{0, 1, 2, 3, 4});
  std::vector<PointGrid::Hit> hits;
  line.nearest({2.9, 5}, 2, hits, [](std::uint32_t) { return true; });
  EXPECT_EQ(hits, brute_nearest(xy, {0, 1, 2, 3, 4}, {2.9, 5}, 2, 0));
  const PointGrid place(xy, std::vector<std::uint32_t>{3, 4});
  place.nearest({0, 0}, 3, hits, [](std::uint32_t) { return true; });
  EXPECT_EQ(hits.size(), 2u);
  const PointGrid none(xy, std::vector<std::uint32_t>{});
  none.nearest({0, 0}, 3, hits, [](std::uint32_t) { return true; });
  EXPECT_TRUE(hits.empty());
  EXPECT_EQ(none.nearest({0, 0}), PointGrid::Hit(HUGE_VAL, PointGrid::none));
  EXPECT_EQ(place.nearest({0, 0}), PointGrid::Hit(9, 3));  // the lower id of a tie
}

}  // namespace
}  // namespace cdf
