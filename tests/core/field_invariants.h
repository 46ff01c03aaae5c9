/// @file
/// The field's invariants of DESIGN.md checked on a sample of leaves against brute force, for
/// the core's tests and the 3D ones at scale.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "tests/core/field_oracle.h"

namespace cdf::test {

/// Positions to test a leaf's field at: its corners, its centre and `random` positions inside.
template <int D>
std::vector<Vec<D>> leaf_samples(const Box<D>& b, int random, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec<D>> samples;
  for (int k = 0; k < Dim<D>::children; ++k) {
    Vec<D> x;
    for (int i = 0; i < D; ++i) x[i] = (k >> i & 1) ? b.hi[i] : b.lo[i];
    samples.push_back(x);
  }
  samples.push_back((b.lo + b.hi) / 2);
  for (int s = 0; s < random; ++s) {
    Vec<D> x;
    for (int i = 0; i < D; ++i)
      x[i] = std::clamp(b.lo[i] + u(rng) * (b.hi[i] - b.lo[i]), b.lo[i], b.hi[i]);
    samples.push_back(x);
  }
  return samples;
}

/// Checks invariants 1-4 on `sampled` leaves against brute force, and 5 on all of them.
template <int D>
void expect_field_invariants(const Field<D>& field, std::size_t max_checked, unsigned seed) {
  const Tree<D>& tree = field.tree();
  const PointSet<D>& points = field.points();
  std::vector<NodeId> leaves = tree.leaves();
  ASSERT_EQ(leaves.size(), tree.leaf_count());

  // Invariant 5: the leaves tile the root once. Along the Morton curve, each leaf starts
  // exactly where the previous one ends, and together they fill the root's key range.
  std::uint64_t next = 0;
  for (NodeId n : leaves) {
    const Node<D>& nd = tree.node(n);
    ASSERT_EQ(morton_key<D>(nd.anchor), next);
    std::uint64_t volume = 1;
    for (int i = 0; i < D; ++i) volume *= Tree<D>::cells(nd.level);
    next += volume;
  }
  std::uint64_t root_volume = 1;
  for (int i = 0; i < D; ++i) root_volume *= Tree<D>::cells(0);
  ASSERT_EQ(next, root_volume);

  std::mt19937_64 rng(seed);
  std::shuffle(leaves.begin(), leaves.end(), rng);
  if (leaves.size() > max_checked) leaves.resize(max_checked);
  for (std::size_t rank = 0; rank < leaves.size(); ++rank) {
    const NodeId n = leaves[rank];
    const BruteCell<D> brute = brute_cell(points, tree, tree.node(n), field.subsamples());
    // Invariants 1 and 3, bit for bit: a leaf's field depends only on its box and the points.
    ASSERT_EQ(field.dmin2(n), brute.dmin2);
    ASSERT_EQ(field.dmax2(n), brute.dmax2);
    const auto c = field.candidates(n);
    ASSERT_TRUE(std::equal(c.begin(), c.end(), brute.candidates.begin(), brute.candidates.end()));
    ASSERT_TRUE(std::is_sorted(c.begin(), c.end()));
    // The subsampled bound is no looser than the loose one.
    ASSERT_LE(field.dmax2(n), brute.loose);
    // Invariant 2 and 3 at samples: corners, centre and random positions in the leaf.
    const Box<D> b = tree.box(n);
    const std::vector<Vec<D>> samples = leaf_samples(b, 8, rng);
    for (const Vec<D>& x : samples) {
      double best = std::numeric_limits<double>::infinity();
      for (const auto& p : points.coords()) best = std::min(best, dist2(p, x));
      ASSERT_LE(field.dmin2(n), best);
      ASSERT_LE(best, field.dmax2(n));
      for (std::size_t k = 0; k < points.size(); ++k) {
        if (dist2(points[PointId(k)], x) == best) {
          ASSERT_TRUE(std::binary_search(c.begin(), c.end(), PointId(k)))
              << "a nearest point of a sample is not a candidate";
        }
      }
    }
    // Invariant 4: a child's candidates are a subset of every ancestor's (a few leaves' chains).
    if (rank >= 8) continue;
    for (NodeId a : ancestry(tree, n)) {
      const BruteCell<D> up = brute_cell(points, tree, tree.node(a), field.subsamples());
      ASSERT_TRUE(std::includes(up.candidates.begin(), up.candidates.end(), c.begin(), c.end()));
      ASSERT_LE(field.dmax2(n), up.dmax2);
    }
  }
}

/// The same field on the same tree, bit for bit: every node's bounds and candidates.
template <int D>
void expect_same_field(const Field<D>& a, const Field<D>& b) {
  ASSERT_EQ(a.tree().size(), b.tree().size());
  for (std::size_t k = 0; k < a.tree().size(); ++k) {
    const NodeId n = NodeId(k);
    ASSERT_EQ(a.dmin2(n), b.dmin2(n));
    ASSERT_EQ(a.dmax2(n), b.dmax2(n));
    const auto ca = a.candidates(n), cb = b.candidates(n);
    ASSERT_TRUE(std::equal(ca.begin(), ca.end(), cb.begin(), cb.end()));
  }
}

}  // namespace cdf::test
