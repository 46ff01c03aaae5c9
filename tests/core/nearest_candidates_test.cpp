#include "core/nearest_candidates.h"

#include <gtest/gtest.h>

#include <random>

#include "core/refine.h"
#include "tests/point_sets.h"

namespace cdf::test {
namespace {

template <class T>
class NearestCandidatesTest : public ::testing::Test {};
TYPED_TEST_SUITE(NearestCandidatesTest, BothDims);

/// Every point nearest (ties included) at a leaf's corners, centre or random positions inside it
/// is kept, on random, clustered, duplicated and co-circular inputs.
template <int D>
void expect_keeps_every_nearest(const PointSet<D>& pts, double min_leaf, unsigned seed) {
  RefineOptions options;
  options.min_leaf = min_leaf;
  const Field<D> f = refine_root_down(pts, Cube<D>{Vec<D>::Constant(-0.5), 2.0}, options,
                                      CrossesLevel(std::vector<double>{0.05, 0.2, 0.6}));
  const LeafAdjacency<D> adjacency(f.tree());
  const NearestCandidates<D> nearest(f, adjacency);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::size_t narrowed = 0, stored = 0;
  for (std::uint32_t leaf = 0; leaf < adjacency.size(); ++leaf) {
    const auto kept = nearest.of(leaf);
    narrowed += kept.size();
    stored += f.candidates(adjacency.leaf(leaf)).size();
    ASSERT_TRUE(std::is_sorted(kept.begin(), kept.end()));
    const Box<D> b = f.tree().box(adjacency.leaf(leaf));
    std::vector<Vec<D>> probes;
    for (int k = 0; k < Dim<D>::children; ++k) {
      Vec<D> x;
      for (int i = 0; i < D; ++i) x[i] = (k >> i) & 1 ? b.hi[i] : b.lo[i];
      probes.push_back(x);
    }
    for (int s = 0; s < 4; ++s) {
      Vec<D> x;
      for (int i = 0; i < D; ++i) x[i] = b.lo[i] + u(rng) * (b.hi[i] - b.lo[i]);
      probes.push_back(x);
    }
    for (const Vec<D>& x : probes) {
      double best = HUGE_VAL;
      for (const Vec<D>& p : pts.coords()) best = std::min(best, dist2<D>(x, p));
      for (std::uint32_t p = 0; p < pts.size(); ++p) {
        if (dist2<D>(x, pts[PointId{p}]) != best) continue;
        ASSERT_TRUE(std::binary_search(kept.begin(), kept.end(), PointId{p}))
            << "leaf " << leaf << " drops a nearest point";
      }
    }
  }
  EXPECT_LE(narrowed, stored);
}

TYPED_TEST(NearestCandidatesTest, KeepsEveryNearestPoint) {
  constexpr int D = TypeParam::value;
  expect_keeps_every_nearest(uniform<D>(150, 3), 0.1, 1);
  expect_keeps_every_nearest(clustered<D>(150, 4), 0.1, 2);
  expect_keeps_every_nearest(duplicated<D>(120, 5), 0.1, 3);
  expect_keeps_every_nearest(lattice<D>(D == 2 ? 6 : 3), 0.1, 4);
}

}  // namespace
}  // namespace cdf::test
