#include "core/neighbours.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/leaf_adjacency.h"
#include "tests/point_sets.h"

namespace cdf::test {
namespace {

template <class T>
class NeighboursTest : public ::testing::Test {};
TYPED_TEST_SUITE(NeighboursTest, BothDims);

/// Brute-force contact in real coordinates: the dyadic root makes every box exact.
template <int D>
Contact brute_contact(const Box<D>& a, const Box<D>& b) {
  int touching = 0;
  bool same = true;
  for (int i = 0; i < D; ++i) {
    if (a.hi[i] < b.lo[i] || b.hi[i] < a.lo[i]) return Contact::none;
    if (a.hi[i] == b.lo[i] || b.hi[i] == a.lo[i]) ++touching;
    same = same && a.lo[i] == b.lo[i] && a.hi[i] == b.hi[i];
  }
  if (touching == 0) return same ? Contact::same : Contact::none;
  return touching == 1 ? Contact::face : Contact::corner;
}

TYPED_TEST(NeighboursTest, EqualABruteForceAdjacencyTestOverAllLeaves) {
  constexpr int D = TypeParam::value;
  for (unsigned seed : {1u, 2u, 3u}) {
    Tree<D> t(Vec<D>::Zero(), 1.0);
    std::mt19937_64 rng(seed);
    for (int s = 0; s < (D == 2 ? 250 : 120); ++s) {
      const auto leaves = t.leaves();
      // Prefer splitting small leaves, so that levels differ sharply between neighbours.
      const NodeId n = leaves[(rng() % leaves.size() + rng() % leaves.size()) / 2];
      if (t.node(n).level < 14) t.split(n);
    }
    const auto leaves = t.leaves();
    std::vector<NodeId> got;
    for (NodeId a : leaves) {
      for (auto kind : {Neighbourhood::all, Neighbourhood::face, Neighbourhood::corner}) {
        got.clear();
        neighbours(t, a, kind, got);
        std::vector<NodeId> want;
        for (NodeId b : leaves) {
          const Contact c = brute_contact(t.box(a), t.box(b));
          if ((c == Contact::face && kind != Neighbourhood::corner) ||
              (c == Contact::corner && kind != Neighbourhood::face))
            want.push_back(b);
          ASSERT_EQ(contact(t, a, b), c);
        }
        std::sort(got.begin(), got.end());
        std::sort(want.begin(), want.end());
        ASSERT_EQ(got, want);
      }
    }
  }
}

/// A random tree whose leaf levels differ sharply between neighbours.
template <int D>
Tree<D> graded_tree(unsigned seed, int splits) {
  Tree<D> t(Vec<D>::Zero(), 1.0);
  std::mt19937_64 rng(seed);
  for (int s = 0; s < splits; ++s) {
    const auto leaves = t.leaves();
    const NodeId n = leaves[(rng() % leaves.size() + rng() % leaves.size()) / 2];
    if (t.node(n).level < 14) t.split(n);
  }
  return t;
}

/// The all-neighbours graph, found from the touching pairs, lists what the walk from the root
/// finds for every leaf, in the same order and with the same contacts.
TYPED_TEST(NeighboursTest, AdjacencyEqualsTheWalkFromTheRoot) {
  constexpr int D = TypeParam::value;
  for (unsigned seed : {4u, 5u, 6u}) {
    const Tree<D> t = graded_tree<D>(seed, D == 2 ? 400 : 150);
    const LeafAdjacency<D> adjacency(t);
    ASSERT_EQ(adjacency.size(), t.leaves().size());
    std::vector<NodeId> walk;
    for (std::uint32_t i = 0; i < adjacency.size(); ++i) {
      walk.clear();
      neighbours(t, adjacency.leaf(i), Neighbourhood::all, walk);
      const auto listed = adjacency.neighbours_of(i);
      ASSERT_EQ(listed.size(), walk.size()) << "leaf " << i;
      for (std::size_t k = 0; k < walk.size(); ++k) {
        ASSERT_EQ(adjacency.leaf(listed[k].leaf), walk[k]) << "leaf " << i;
        ASSERT_EQ(listed[k].contact, contact(t, adjacency.leaf(i), walk[k]));
      }
    }
  }
  const LeafAdjacency<D> single(Tree<D>(Vec<D>::Zero(), 1.0));
  ASSERT_EQ(single.size(), 1u);
  EXPECT_TRUE(single.neighbours_of(0).empty());
}

/// The face lists of some leaves: each wanted leaf's list holds exactly the leaves whose boxes
/// share a face with it by the brute-force test over all leaves, each with a face contact (the
/// constructor takes that from the walk without testing it); the others get none.
TYPED_TEST(NeighboursTest, FaceAdjacencyOfWantedLeavesEqualsABruteForceFaceTest) {
  constexpr int D = TypeParam::value;
  for (unsigned seed : {7u, 8u}) {
    const Tree<D> t = graded_tree<D>(seed, D == 2 ? 400 : 150);
    const auto wanted = [](NodeId leaf) { return index(leaf) % 3 != 0; };
    const LeafAdjacency<D> adjacency(t, Neighbourhood::face, wanted);
    const auto leaves = t.leaves();
    ASSERT_EQ(adjacency.size(), leaves.size());
    for (std::uint32_t i = 0; i < adjacency.size(); ++i) {
      const NodeId leaf = adjacency.leaf(i);
      std::vector<NodeId> want;
      if (wanted(leaf))
        for (const NodeId m : leaves)
          if (brute_contact(t.box(leaf), t.box(m)) == Contact::face) want.push_back(m);
      std::vector<NodeId> got;
      for (const auto& n : adjacency.neighbours_of(i)) {
        got.push_back(adjacency.leaf(n.leaf));
        ASSERT_EQ(n.contact, Contact::face) << "leaf " << i;
      }
      std::sort(got.begin(), got.end());
      std::sort(want.begin(), want.end());
      ASSERT_EQ(got, want) << "leaf " << i;
    }
  }
}

}  // namespace
}  // namespace cdf::test
