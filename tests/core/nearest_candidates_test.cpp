#include "core/nearest_candidates.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <boost/multiprecision/cpp_int.hpp>
#include <cmath>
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

/// A narrowed field's lists are read in place: the same as the copies made for a filter that
/// accepts every leaf.
TYPED_TEST(NearestCandidatesTest, ReadsANarrowedFieldsListsInPlace) {
  constexpr int D = TypeParam::value;
  RefineOptions options;
  options.min_leaf = 0.1;
  options.subsamples = 3;
  options.narrow = true;
  const PointSet<D> pts = clustered<D>(200, 6);
  const Field<D> f = refine_root_down(pts, Cube<D>{Vec<D>::Constant(-0.5), 2.0}, options,
                                      CrossesLevel(std::vector<double>{0.05, 0.2, 0.6}));
  const LeafAdjacency<D> adjacency(f.tree());
  const NearestCandidates<D> in_place(f, adjacency);
  const NearestCandidates<D> copied(f, adjacency, [](NodeId) { return true; });
  std::size_t listed = 0;
  for (std::uint32_t leaf = 0; leaf < adjacency.size(); ++leaf) {
    const auto stored = f.candidates(adjacency.leaf(leaf));
    ASSERT_EQ(in_place.of(leaf).data(), stored.data());
    ASSERT_EQ(in_place.of(leaf).size(), stored.size());
    ASSERT_TRUE(std::ranges::equal(in_place.of(leaf), copied.of(leaf))) << "leaf " << leaf;
    listed += stored.size();
  }
  EXPECT_GT(listed, adjacency.size());
}

using Exact = boost::multiprecision::cpp_rational;

template <int D>
Exact exact_dist2(const Vec<D>& a, const Vec<D>& b) {
  Exact s = 0;
  for (int i = 0; i < D; ++i) {
    const Exact d = Exact(a[i]) - Exact(b[i]);
    s += d * d;
  }
  return s;
}

template <int D>
Vec<D> corner_of(const Box<D>& box, int k) {
  Vec<D> c;
  for (int i = 0; i < D; ++i) c[i] = (k >> i) & 1 ? box.hi[i] : box.lo[i];
  return c;
}

/// A dropped point is farther than some kept point at every corner of the box, in exact
/// arithmetic, so (the difference being affine) farther everywhere in it: never nearest, not
/// even tied; and no kept point is farther everywhere than a corner's nearest point. Lists at
/// ordinary scales, with ties (a lattice, co-circular points about a corner), and at 1e-160, where
/// squared distances underflow and nothing may be dropped.
TYPED_TEST(NearestCandidatesTest, NarrowToNearestDropsOnlyPointsFartherEverywhere) {
  constexpr int D = TypeParam::value;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  std::size_t dropped = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const double scale = trial % 6 == 5 ? 1e-160 : 1.0;
    Box<D> box;
    for (int i = 0; i < D; ++i) {
      box.lo[i] = scale * u(rng);
      box.hi[i] = box.lo[i] + scale * (0.01 + 0.2 * u(rng));
    }
    std::vector<Vec<D>> coords;
    const int n = 5 + trial % 40;
    for (int k = 0; k < n; ++k) {
      Vec<D> p;
      if (trial % 3 == 1) {  // a lattice: many points tie at the box's corners
        for (int i = 0; i < D; ++i) p[i] = scale * 0.05 * double((k >> (3 * i)) % 8);
      } else if (trial % 3 == 2) {  // on a circle or sphere about the box's first corner
        Vec<D> dir;
        for (int i = 0; i < D; ++i) dir[i] = u(rng) - 0.5;
        p = box.lo + scale * 0.3 * dir / dir.norm();
      } else {
        for (int i = 0; i < D; ++i) p[i] = scale * (2 * u(rng) - 0.5);
      }
      coords.push_back(p);
    }
    const PointSet<D> points(std::move(coords));
    std::vector<PointId> in(points.size()), out(points.size());
    for (std::size_t k = 0; k < in.size(); ++k) in[k] = PointId(k);
    out.resize(narrow_to_nearest(points, box, in, out.data()));
    ASSERT_FALSE(out.empty());
    ASSERT_TRUE(std::is_sorted(out.begin(), out.end()));
    // Squared distances near 1e-320 carry relative errors far beyond the slack: keep them all.
    if (scale < 1) {
      EXPECT_EQ(out.size(), in.size());
    }
    for (const PointId p : in) {
      if (std::binary_search(out.begin(), out.end(), p)) continue;
      ++dropped;
      const bool certified = std::any_of(out.begin(), out.end(), [&](PointId q) {
        for (int k = 0; k < Dim<D>::children; ++k) {
          const Vec<D> c = corner_of(box, k);
          if (!(exact_dist2<D>(c, points[p]) > exact_dist2<D>(c, points[q]))) return false;
        }
        return true;
      });
      ASSERT_TRUE(certified) << "trial " << trial << " drops point " << index(p);
    }
    // And it is strong: no kept point is farther everywhere, by more than rounding, than the
    // point nearest a corner (random points only, where exact ties cannot blur which that is).
    if (trial % 3 != 0 || scale < 1) continue;
    for (int k = 0; k < Dim<D>::children; ++k) {
      const Vec<D> ck = corner_of(box, k);
      const PointId r = *std::min_element(in.begin(), in.end(), [&](PointId a, PointId b) {
        return exact_dist2<D>(ck, points[a]) < exact_dist2<D>(ck, points[b]);
      });
      for (const PointId p : out) {
        bool beaten = true;
        for (int j = 0; j < Dim<D>::children && beaten; ++j) {
          const Vec<D> c = corner_of(box, j);
          beaten = exact_dist2<D>(c, points[p]) > exact_dist2<D>(c, points[r]) * Exact(1.000001);
        }
        EXPECT_FALSE(beaten) << "trial " << trial << " keeps point " << index(p);
      }
    }
  }
  EXPECT_GT(dropped, 0u);  // the test exercises dropping, not only keeping
}

}  // namespace
}  // namespace cdf::test
