// Invariants 1-6 of DESIGN.md on every leaf, against brute force, in 2D and 3D.
#include "core/field.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/nearest_refinement.h"
#include "core/refine.h"
#include "core/surface_out.h"
#include "tests/core/field_invariants.h"
#include "tests/point_sets.h"

namespace cdf::test {
namespace {

template <class T>
class FieldTest : public ::testing::Test {};
TYPED_TEST_SUITE(FieldTest, BothDims);

template <int D>
std::vector<std::pair<std::string, PointSet<D>>> inputs() {
  std::vector<std::pair<std::string, PointSet<D>>> out;
  for (int n : {1, 2, 7, 100, 1000})
    out.emplace_back("uniform" + std::to_string(n), uniform<D>(n, n));
  out.emplace_back("clustered", clustered<D>(600, 3));
  out.emplace_back("sphere", on_sphere<D>(500, 4));
  out.emplace_back("duplicated", duplicated<D>(400, 5));
  out.emplace_back("lattice", lattice<D>(D == 2 ? 12 : 5));
  out.emplace_back("objects", two_objects<D>(300, 6));
  return out;
}

template <int D>
Field<D> voronoi_field(const PointSet<D>& pts, double min_leaf, int subsamples,
                       bool narrow = false) {
  RefineOptions o;
  o.min_leaf = min_leaf;
  o.subsamples = subsamples;
  o.narrow = narrow;
  return refine_root_down(pts, {Vec<D>::Constant(-0.25), 1.5}, o, SeveralLocations<D>(pts));
}

template <int D>
Field<D> level_field(const PointSet<D>& pts, double min_leaf, int subsamples, bool narrow = false) {
  RefineOptions o;
  o.min_leaf = min_leaf;
  o.subsamples = subsamples;
  o.narrow = narrow;
  const std::vector<double> levels{0, 0.05, 0.2};
  return refine_root_down(pts, {Vec<D>::Constant(-0.25), 1.5}, o, CrossesLevel(levels));
}

TYPED_TEST(FieldTest, VoronoiRefinementHoldsTheInvariants) {
  constexpr int D = TypeParam::value;
  for (const auto& [name, pts] : inputs<D>()) {
    for (int subsamples : {1, 3}) {
      SCOPED_TRACE(name + " subsamples " + std::to_string(subsamples));
      expect_field_invariants(voronoi_field(pts, D == 2 ? 0.01 : 0.1, subsamples), 40, 1);
    }
  }
}

TYPED_TEST(FieldTest, LevelRefinementHoldsTheInvariants) {
  constexpr int D = TypeParam::value;
  for (const auto& [name, pts] : inputs<D>()) {
    for (int subsamples : {1, 2, 5}) {
      SCOPED_TRACE(name + " subsamples " + std::to_string(subsamples));
      expect_field_invariants(level_field(pts, D == 2 ? 0.01 : 0.05, subsamples), 30, 2);
    }
  }
}

TYPED_TEST(FieldTest, ObjectRefinementSeparatesObjects) {
  constexpr int D = TypeParam::value;
  const PointSet<D> pts = two_objects<D>(200, 9);
  RefineOptions o;
  o.min_leaf = 0.02;
  o.subsamples = 2;
  const Field<D> f =
      refine_root_down(pts, {Vec<D>::Constant(-0.25), 1.5}, o, SeveralObjects<D>(pts));
  expect_field_invariants(f, 40, 3);
  // Every leaf larger than the minimum sees one object only.
  for (NodeId n : f.tree().leaves()) {
    if (f.tree().side(f.tree().node(n).level) <= o.min_leaf) continue;
    const auto c = f.candidates(n);
    for (PointId p : c) ASSERT_EQ(pts.object(p), pts.object(c.front()));
  }
}

TYPED_TEST(FieldTest, TwentyThousandPoints) {
  constexpr int D = TypeParam::value;
  const PointSet<D> pts = uniform<D>(20000, 11);
  expect_field_invariants(voronoi_field(pts, D == 2 ? 0.005 : 0.1, 2), 20, 4);
}

TYPED_TEST(FieldTest, SurfaceOutEqualsRootDownBitForBit) {
  constexpr int D = TypeParam::value;
  for (const auto& [name, pts] : inputs<D>()) {
    // Seven parts: hundreds of sub-boxes a cell in 3D, most of them skipped by the pruned search.
    for (int subsamples : {1, 2, 3, 5, 7}) {
      SCOPED_TRACE(name + " subsamples " + std::to_string(subsamples));
      for (const Field<D>& down : {voronoi_field(pts, D == 2 ? 0.02 : 0.1, subsamples),
                                   level_field(pts, D == 2 ? 0.02 : 0.1, subsamples)}) {
        expect_same_field(compute_surface_out(pts, Tree<D>(down.tree()), subsamples), down);
      }
    }
  }
}

/// A narrowed field against brute force on sampled leaves: dmin2 exact, dmax2 an upper bound no
/// tighter than the full lists' (it is taken over fewer points), every candidate within it, and
/// every point nearest (ties included) at the corners, the centre and 40 random positions of the
/// leaf a candidate. Returns the candidates stored.
template <int D>
std::size_t expect_narrowed_field(const Field<D>& field, unsigned seed) {
  const Tree<D>& tree = field.tree();
  const PointSet<D>& points = field.points();
  std::vector<NodeId> leaves = tree.leaves();
  std::mt19937_64 rng(seed);
  std::shuffle(leaves.begin(), leaves.end(), rng);
  leaves.resize(std::min<std::size_t>(leaves.size(), 30));
  for (const NodeId n : leaves) {
    const BruteCell<D> brute = brute_cell(points, tree, tree.node(n), field.subsamples());
    EXPECT_EQ(field.dmin2(n), brute.dmin2);
    EXPECT_GE(field.dmax2(n), brute.dmax2);
    const auto c = field.candidates(n);
    EXPECT_TRUE(std::is_sorted(c.begin(), c.end()));
    const Box<D> b = tree.box(n);
    for (const PointId p : c) EXPECT_TRUE(within_bound(min_dist2<D>(points[p], b), field.dmax2(n)));
    for (const Vec<D>& x : leaf_samples(b, 40, rng)) {
      double best = std::numeric_limits<double>::infinity();
      for (const auto& p : points.coords()) best = std::min(best, dist2(p, x));
      EXPECT_LE(best, field.dmax2(n));
      for (std::size_t k = 0; k < points.size(); ++k) {
        if (dist2(points[PointId(k)], x) == best) {
          EXPECT_TRUE(std::binary_search(c.begin(), c.end(), PointId(k)))
              << "a nearest point of a sample is not a candidate";
        }
      }
    }
  }
  return field.candidate_count();
}

TYPED_TEST(FieldTest, NarrowedFieldKeepsEveryNearestPoint) {
  constexpr int D = TypeParam::value;
  for (const auto& [name, pts] : inputs<D>()) {
    for (int subsamples : {1, 2, 3}) {
      SCOPED_TRACE(name + " subsamples " + std::to_string(subsamples));
      expect_narrowed_field(voronoi_field(pts, D == 2 ? 0.01 : 0.1, subsamples, true), 5);
      const std::size_t narrowed =
          expect_narrowed_field(level_field(pts, D == 2 ? 0.01 : 0.05, subsamples, true), 6);
      // Never longer than the full lists; far shorter about a dense surface.
      const std::size_t full = level_field(pts, D == 2 ? 0.01 : 0.05, subsamples).candidate_count();
      EXPECT_LE(narrowed, full);
      if (name == "sphere") {
        EXPECT_LT(2 * narrowed, full);
      }
    }
  }
}

TYPED_TEST(FieldTest, CoincidentPointsDoNotDriveRefinement) {
  constexpr int D = TypeParam::value;
  std::vector<Vec<D>> same(50, Vec<D>::Constant(0.3));
  const PointSet<D> pts(std::move(same));
  const Field<D> f = voronoi_field(pts, 1e-6, 1);
  EXPECT_EQ(f.tree().leaf_count(), 1u);
  EXPECT_EQ(f.candidates(Tree<D>::root()).size(), 50u);
}

TYPED_TEST(FieldTest, VoronoiLeavesAtMinimumSizeOnlyWhereSeveralCandidates) {
  constexpr int D = TypeParam::value;
  const PointSet<D> pts = uniform<D>(50, 21);
  const double h = D == 2 ? 0.01 : 0.05;
  const Field<D> f = voronoi_field(pts, h, 2);
  for (NodeId n : f.tree().leaves()) {
    const double side = f.tree().side(f.tree().node(n).level);
    if (side > h) {
      EXPECT_FALSE(SeveralLocations<D>(pts)({f.tree().node(n), {}, f.candidates(n), f.tree()}));
    }
    EXPECT_GT(side, h / 2);
  }
}

TYPED_TEST(FieldTest, LimitsFailClearly) {
  constexpr int D = TypeParam::value;
  const PointSet<D> pts = uniform<D>(100, 1);
  RefineOptions o;
  o.min_leaf = 1e-4;
  o.max_leaves = 1000;
  EXPECT_THROW(refine_root_down(pts, {Vec<D>::Zero(), 1}, o, SeveralLocations<D>(pts)), LimitError);
  o.max_leaves = std::size_t{1} << 26;
  o.max_candidates = 10;
  EXPECT_THROW(refine_root_down(pts, {Vec<D>::Zero(), 1}, o, SeveralLocations<D>(pts)), LimitError);
  o.max_candidates = std::size_t{1} << 30;
  o.min_leaf = 1e-300;
  EXPECT_THROW(refine_root_down(pts, {Vec<D>::Zero(), 1}, o, SeveralLocations<D>(pts)), InputError);
  o.min_leaf = 0;
  EXPECT_THROW(refine_root_down(pts, {Vec<D>::Zero(), 1}, o, SeveralLocations<D>(pts)), InputError);
  o.min_leaf = 0.1;
  o.subsamples = 0;
  EXPECT_THROW(refine_root_down(pts, {Vec<D>::Zero(), 1}, o, SeveralLocations<D>(pts)), InputError);
  o.subsamples = 1;
  EXPECT_THROW(refine_root_down(pts, {Vec<D>::Zero(), 0}, o, SeveralLocations<D>(pts)), InputError);
  EXPECT_THROW(refine_root_down(PointSet<D>(), {Vec<D>::Zero(), 1}, o, SeveralLocations<D>(pts)),
               InputError);
}

/// Squared distances must stay normal doubles: roots too large for them, and leaves too small,
/// are refused before any refinement.
TYPED_TEST(FieldTest, ScalesWhoseSquaresLeaveTheDoublesAreRefused) {
  constexpr int D = TypeParam::value;
  RefineOptions o;
  for (const double scale : {1e160, 1e-200}) {
    const PointSet<D> unit = uniform<D>(20, 5);
    std::vector<Vec<D>> scaled;
    for (const Vec<D>& p : unit.coords()) scaled.push_back(scale * p);
    const PointSet<D> pts(std::move(scaled));
    const Cube<D> root{Vec<D>::Zero(), scale};
    o.min_leaf = scale / 64;
    EXPECT_THROW(refine_root_down(pts, root, o, SeveralLocations<D>(pts)), InputError) << scale;
    EXPECT_THROW(
        refine_for_nearest<D>(pts, root, NearestRefinement{},
                              [](const Node<D>&, const Box<D>&, std::span<const PointId>) {}),
        InputError)
        << scale;
  }
}

/// Far from the origin doubles are sparse: a leaf finer than 4,096 of their steps is refused
/// rather than built as boxes of no width, and one just coarser is built and keeps the invariants.
TYPED_TEST(FieldTest, LeavesFinerThanTheDoublesAtTheRootAreRefused) {
  constexpr int D = TypeParam::value;
  for (const double far : {1e11, 1e200}) {
    const PointSet<D> unit = uniform<D>(50, 3);
    std::vector<Vec<D>> shifted;
    for (const Vec<D>& p : unit.coords()) shifted.push_back(p + Vec<D>::Constant(far));
    const PointSet<D> pts(std::move(shifted));
    const Cube<D> root{Vec<D>::Constant(far - 0.25), 1.5};
    const double finest = finest_leaf_at(magnitude(root));
    RefineOptions o;
    o.min_leaf = finest / 2;
    EXPECT_THROW(refine_root_down(pts, root, o, SeveralLocations<D>(pts)), InputError) << far;
    if (finest > 1) continue;
    o.min_leaf = finest;
    const Field<D> f = refine_root_down(pts, root, o, SeveralLocations<D>(pts));
    expect_field_invariants(f, 40, 4);
  }
}

}  // namespace
}  // namespace cdf::test
