/// @file
/// Brute-force oracles for the field: every quantity recomputed over all points, by formulas
/// written independently of core/cell_field.cpp (corners enumerated, not separable terms).
#pragma once

#include <algorithm>
#include <limits>
#include <vector>

#include "core/field.h"

namespace cdf::test {

template <int D>
struct BruteCell {
  double dmin2, dmax2, loose;
  std::vector<PointId> candidates;
};

/// Squared distance from p to the farthest corner of [lo, hi], corners enumerated.
template <int D>
double farthest_corner2(const Vec<D>& p, const Vec<D>& lo, const Vec<D>& hi) {
  double best = 0;
  for (int k = 0; k < Dim<D>::children; ++k) {
    Vec<D> c;
    for (int i = 0; i < D; ++i) c[i] = (k >> i & 1) ? hi[i] : lo[i];
    best = std::max(best, dist2(p, c));
  }
  return best;
}

template <int D>
double nearest2(const Vec<D>& p, const Vec<D>& lo, const Vec<D>& hi) {
  double s = 0;
  for (int i = 0; i < D; ++i) {
    const double d = p[i] < lo[i] ? lo[i] - p[i] : (p[i] > hi[i] ? p[i] - hi[i] : 0.0);
    s += d * d;
  }
  return s;
}

/// The field of one node's cell over all points.
template <int D>
BruteCell<D> brute_cell(const PointSet<D>& points, const Tree<D>& tree, const Node<D>& node,
                        int parts) {
  std::vector<double> edges[D];
  for (int i = 0; i < D; ++i) {
    edges[i].resize(parts + 1);
    tree.sub_edges(node, i, parts, edges[i].data());
  }
  const Box<D> box = tree.box(node);
  BruteCell<D> out{
      std::numeric_limits<double>::infinity(), 0, std::numeric_limits<double>::infinity(), {}};
  int boxes = 1;
  for (int i = 0; i < D; ++i) boxes *= parts;
  for (int s = 0; s < boxes; ++s) {
    Vec<D> lo, hi;
    for (int i = 0, r = s; i < D; ++i, r /= parts) {
      lo[i] = edges[i][r % parts];
      hi[i] = edges[i][r % parts + 1];
    }
    double best = std::numeric_limits<double>::infinity();
    for (const auto& p : points.coords()) best = std::min(best, farthest_corner2(p, lo, hi));
    out.dmax2 = std::max(out.dmax2, best);
  }
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Vec<D>& p = points[PointId(k)];
    out.dmin2 = std::min(out.dmin2, nearest2(p, box.lo, box.hi));
    out.loose = std::min(out.loose, farthest_corner2(p, box.lo, box.hi));
  }
  for (std::size_t k = 0; k < points.size(); ++k)
    if (within_bound(nearest2(points[PointId(k)], box.lo, box.hi), out.dmax2))
      out.candidates.push_back(PointId(k));
  return out;
}

/// The chain of nodes from the root down to `leaf`, the leaf last.
template <int D>
std::vector<NodeId> ancestry(const Tree<D>& tree, NodeId leaf) {
  const Node<D>& target = tree.node(leaf);
  std::vector<NodeId> chain{Tree<D>::root()};
  while (chain.back() != leaf) {
    const Node<D>& n = tree.node(chain.back());
    const std::uint64_t half = Tree<D>::cells(n.level + 1);
    int k = 0;
    for (int i = 0; i < D; ++i)
      if (target.anchor[i] >= n.anchor[i] + half) k |= 1 << i;
    chain.push_back(tree.child(chain.back(), k));
  }
  return chain;
}

}  // namespace cdf::test
