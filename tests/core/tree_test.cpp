#include "core/tree.h"

#include <gtest/gtest.h>

#include <random>

#include "core/errors.h"
#include "tests/point_sets.h"

namespace cdf::test {
namespace {

template <class T>
class TreeTest : public ::testing::Test {};
TYPED_TEST_SUITE(TreeTest, BothDims);

/// A tree split at random, deeper in one corner, so leaves of many levels meet.
template <int D>
Tree<D> random_tree(unsigned seed, int splits) {
  Tree<D> t(Vec<D>::Constant(-1.0), 3.0);
  std::mt19937_64 rng(seed);
  for (int s = 0; s < splits; ++s) {
    const auto leaves = t.leaves();
    const NodeId n = leaves[rng() % leaves.size()];
    if (t.node(n).level < 12) t.split(n);
  }
  return t;
}

TYPED_TEST(TreeTest, ChildrenAreAContiguousBlockInMortonOrder) {
  constexpr int D = TypeParam::value;
  Tree<D> t(Vec<D>::Zero(), 1.0);
  const NodeId first = t.split(Tree<D>::root());
  EXPECT_EQ(index(first), 1u);
  EXPECT_EQ(t.leaf_count(), std::size_t(Dim<D>::children));
  for (int k = 0; k < Dim<D>::children; ++k) {
    const Box<D> b = t.box(t.child(Tree<D>::root(), k));
    for (int i = 0; i < D; ++i) EXPECT_EQ(b.lo[i], (k >> i & 1) ? 0.5 : 0.0);
  }
}

TYPED_TEST(TreeTest, ChildBoxesNestInTheirParentsAndShareFacesExactly) {
  constexpr int D = TypeParam::value;
  const Tree<D> t = random_tree<D>(1, 300);
  for (std::size_t k = 0; k < t.size(); ++k) {
    const NodeId n = NodeId(k);
    if (t.is_leaf(n)) continue;
    const Box<D> p = t.box(n);
    for (int c = 0; c < Dim<D>::children; ++c) {
      const Box<D> b = t.box(t.child(n, c));
      for (int i = 0; i < D; ++i) {
        EXPECT_EQ((c >> i & 1) ? b.hi[i] : b.lo[i], (c >> i & 1) ? p.hi[i] : p.lo[i]);
        // The two halves meet at one coordinate.
        const Box<D> other = t.box(t.child(n, c ^ (1 << i)));
        EXPECT_EQ((c >> i & 1) ? b.lo[i] : b.hi[i], (c >> i & 1) ? other.hi[i] : other.lo[i]);
      }
    }
  }
}

TYPED_TEST(TreeTest, SubEdgesNestAcrossLevels) {
  constexpr int D = TypeParam::value;
  Tree<D> t(Vec<D>::Constant(0.1), 0.7);
  t.split(t.split(Tree<D>::root()));
  for (int parts : {1, 3, 5, 7}) {
    std::vector<double> parent(parts + 1), child(parts + 1);
    t.sub_edges(t.node(Tree<D>::root()), 0, parts, parent.data());
    t.sub_edges(t.node(NodeId(1)), 0, parts, child.data());
    // Every child sub-interval lies inside one parent sub-interval, in floating point.
    for (int k = 0; k < parts; ++k) {
      const auto j = std::upper_bound(parent.begin(), parent.end(), child[k]) - parent.begin() - 1;
      EXPECT_LE(child[k + 1], parent[j + 1]);
    }
    EXPECT_EQ(child[0], parent[0]);
  }
}

TYPED_TEST(TreeTest, SubCoordsEqualAsRationalsAreEqualBitForBit) {
  constexpr int D = TypeParam::value;
  Tree<D> t(Vec<D>::Constant(0.1), 0.7);
  t.split(Tree<D>::root());
  const Node<D>& root = t.node(Tree<D>::root());
  const Node<D>& high = t.node(t.child(Tree<D>::root(), Dim<D>::children - 1));  // upper half
  for (const std::uint64_t parts : {3, 5, 7, 11}) {
    for (std::uint64_t k = 0; k < parts; ++k) {
      const double mid = t.sub_coord(high, 0, 2 * k + 1, 2 * parts);
      // The same point as a fraction of the root, and as the mean of three midpoints around it.
      EXPECT_EQ(mid, t.sub_coord(root, 0, 2 * parts + 2 * k + 1, 4 * parts));
      EXPECT_EQ(mid, t.sub_coord(high, 0, 3 * (2 * k + 1), 6 * parts));
    }
  }
}

TYPED_TEST(TreeTest, LocateFindsTheLeafHoldingAPoint) {
  constexpr int D = TypeParam::value;
  const Tree<D> t = random_tree<D>(2, 400);
  const PointSet<D> pts = uniform<D>(500, 3);
  const auto leaves = t.leaves();
  for (const auto& p01 : pts.coords()) {
    const Vec<D> x = Vec<D>::Constant(-1.0) + 3.0 * p01;
    const NodeId n = t.locate(x);
    ASSERT_TRUE(t.is_leaf(n));
    ASSERT_TRUE(t.box(n).contains(x));
  }
  // Positions outside the root go to the leaf holding their clamped position.
  EXPECT_TRUE(t.box(t.locate(Vec<D>::Constant(10.0))).contains(Vec<D>::Constant(2.0)));
}

TYPED_TEST(TreeTest, MortonKeysFollowTheLeafOrder) {
  constexpr int D = TypeParam::value;
  const Tree<D> t = random_tree<D>(4, 200);
  const auto leaves = t.leaves();
  for (std::size_t k = 1; k < leaves.size(); ++k)
    EXPECT_LT(morton_key<D>(t.node(leaves[k - 1]).anchor), morton_key<D>(t.node(leaves[k]).anchor));
}

TYPED_TEST(TreeTest, DegenerateRootsAreRejected) {
  constexpr int D = TypeParam::value;
  EXPECT_THROW(Tree<D>(Vec<D>::Zero(), 0.0), InputError);
  EXPECT_THROW(Tree<D>(Vec<D>::Zero(), -1.0), InputError);
  EXPECT_THROW(Tree<D>(Vec<D>::Zero(), std::nan("")), InputError);
  EXPECT_THROW(Tree<D>(Vec<D>::Constant(std::numeric_limits<double>::infinity()), 1.0), InputError);
  EXPECT_THROW(Tree<D>(Vec<D>::Constant(1e308), 1e308), InputError);
}

}  // namespace
}  // namespace cdf::test
