#include "core/leaf_sampler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/refine.h"
#include "tests/point_sets.h"
#include "tests/scale.h"

namespace cdf::test {
namespace {

template <class T>
class LeafSamplerTest : public ::testing::Test {};
TYPED_TEST_SUITE(LeafSamplerTest, BothDims);

/// The points of `pts` labelled with one of `objects` objects at random.
template <int D>
PointSet<D> with_objects(const PointSet<D>& pts, std::uint32_t objects, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::uint32_t> object(pts.size());
  for (auto& o : object) o = static_cast<std::uint32_t>(rng() % objects);
  return PointSet<D>(coords(pts), std::move(object));
}

/// Every sub-box's minimum, largest corner value and whether its corners' nearest points (the
/// first candidate at the minimum) have different objects, against a scan over the candidates,
/// in every leaf (every fifth under the sanitizers).
template <int D>
void expect_brute_force(const PointSet<D>& pts, int parts) {
  RefineOptions options;
  options.min_leaf = 1.0 / 16;
  const Field<D> f = refine_root_down(pts, Cube<D>{Vec<D>::Constant(-0.5), 2.0}, options,
                                      CrossesLevel(std::vector<double>{0.05, 0.3}));
  LeafSampler<D> sampler(f, parts);
  std::vector<double> edges[D];
  for (auto& e : edges) e.resize(parts + 1);
  const std::vector<NodeId> leaves = f.tree().leaves();
  for (std::size_t k = 0; k < leaves.size(); k += scale_divisor) {
    const NodeId leaf = leaves[k];
    const auto candidates = f.candidates(leaf);
    if (candidates.empty()) continue;
    sampler.sample(leaf, candidates);
    for (int i = 0; i < D; ++i) f.tree().sub_edges(f.tree().node(leaf), i, parts, edges[i].data());
    ASSERT_EQ(sampler.sub_count(), static_cast<int>(std::pow(parts, D)));
    for (int s = 0; s < sampler.sub_count(); ++s) {
      const auto at = sampler.sub_index(s);
      Box<D> sub;
      for (int i = 0; i < D; ++i) sub.lo[i] = edges[i][at[i]], sub.hi[i] = edges[i][at[i] + 1];
      double min2 = HUGE_VAL, corner_max2 = 0;
      std::vector<std::uint32_t> corner_objects;
      for (int k = 0; k < Dim<D>::children; ++k) {
        Vec<D> corner;
        for (int i = 0; i < D; ++i) corner[i] = (k >> i) & 1 ? sub.hi[i] : sub.lo[i];
        double best = HUGE_VAL;
        std::uint32_t object = 0;
        for (const PointId p : candidates) {
          if (dist2<D>(corner, pts[p]) < best) {
            best = dist2<D>(corner, pts[p]);
            object = pts.object(p);
          }
        }
        corner_max2 = std::max(corner_max2, best);
        corner_objects.push_back(object);
      }
      for (const PointId p : candidates) min2 = std::min(min2, min_dist2<D>(pts[p], sub));
      const bool differ = std::any_of(corner_objects.begin(), corner_objects.end(),
                                      [&](std::uint32_t o) { return o != corner_objects[0]; });
      ASSERT_EQ(sampler.sub_min2(s), min2) << "leaf " << index(leaf) << " sub-box " << s;
      ASSERT_EQ(sampler.sub_corner_max2(s), corner_max2) << "leaf " << index(leaf);
      ASSERT_EQ(sampler.objects_differ(s), differ) << "leaf " << index(leaf) << " sub-box " << s;
    }
  }
}

TYPED_TEST(LeafSamplerTest, EqualsBruteForce) {
  constexpr int D = TypeParam::value;
  for (const int parts : {1, 2, 5}) {
    SCOPED_TRACE(parts);
    expect_brute_force<D>(with_objects(uniform<D>(300, 21), 1, 1), parts);
    expect_brute_force<D>(with_objects(uniform<D>(300, 22), 3, 2), parts);
    expect_brute_force<D>(with_objects(clustered<D>(300, 23), 2, 3), parts);
  }
}

/// Ties everywhere: repeated points with different objects and a lattice whose cells' corners
/// are equidistant from several points, so the first candidate at the minimum decides.
TYPED_TEST(LeafSamplerTest, TiesKeepTheFirstCandidate) {
  constexpr int D = TypeParam::value;
  for (const int parts : {2, 3}) {
    SCOPED_TRACE(parts);
    expect_brute_force<D>(with_objects(duplicated<D>(200, 24), 2, 4), parts);
    expect_brute_force<D>(with_objects(lattice<D>(D == 2 ? 6 : 4), 3, 5), parts);
  }
}

}  // namespace
}  // namespace cdf::test
