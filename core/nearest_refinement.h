/// @file
/// The refinement of the Voronoi-dual search (thesis 4.2, step 6a; 6.2 in space), in any
/// dimension: a cell splits while more than a limit of its candidates may be nearest somewhere
/// in it and it is not yet much smaller than their spacing or its distance to them. Below that,
/// splitting no longer separates them (co-circular or co-spherical sites stay together at any
/// depth), and the leaf's exact test takes over. Each leaf is handed to that test as it is made,
/// with the list its split decision cut (thesis: refinement "terminating whenever an edge is
/// known").
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <span>
#include <vector>

#include "core/dominance.h"
#include "core/refine.h"

namespace cdf {

struct NearestRefinement {
  /// Leaves keep at most this many nearest sites, where splitting separates them.
  std::size_t limit = 6;
  /// Cells stop splitting once this many times smaller than the spacing of their nearest sites
  /// or their distance to them.
  double resolution = 64;
  std::size_t max_leaves = std::size_t{1} << 26;
  std::function<void(std::size_t)> progress;
};

/// The least squared distance between two of the sites: what a split must be finer than to part
/// them.
template <int D>
double spacing2(const PointSet<D>& points, std::span<const PointId> sites) {
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < sites.size(); ++i)
    for (std::size_t j = i + 1; j < sites.size(); ++j)
      least = std::min(least, dist2<D>(points[sites[i]], points[sites[j]]));
  return least;
}

namespace detail {

template <int D, class Visit>
class NearestSplit {
 public:
  NearestSplit(const PointSet<D>& points, const NearestRefinement& rule, Visit& visit)
      : points_(points), rule_(rule), visit_(visit) {}

  bool operator()(const CellView<D>& c) {
    const Box<D> box = c.tree.box(c.node);
    if (!split(c, box)) {
      visit_(c.node, box, std::span<const PointId>(nearest_));
      return false;
    }
    // Children at the deepest level are never offered to the rule: they are visited after.
    if (c.node.level + 1 == Tree<D>::max_depth) deepest_leaves = true;
    return true;
  }

  /// The cut list of a leaf never offered to the rule.
  std::span<const PointId> cut(const Box<D>& box, std::span<const PointId> candidates) {
    nearest_.clear();
    cut_.cut(points_, box, candidates, nearest_);
    return nearest_;
  }

  bool deepest_leaves = false;

 private:
  /// Whether the cell splits; when it does not, nearest_ holds its cut list.
  bool split(const CellView<D>& c, const Box<D>& box) {
    const double side = c.tree.side(c.node.level);
    const double far = side * side * (rule_.resolution * rule_.resolution);
    const std::size_t limit = rule_.limit;
    if (c.candidates.size() <= limit || far < c.bounds.dmin2) return keep(box, c.candidates);
    // Lists this long keep more than `limit` nearest anyway; the cut would cost their length.
    if (c.candidates.size() > 8 * limit) return true;
    nearest_.clear();
    cut_.cut(points_, box, c.candidates, nearest_, limit + 1);
    if (nearest_.size() <= limit) return false;
    return far > spacing2<D>(points_, nearest_) || keep(box, c.candidates);
  }

  bool keep(const Box<D>& box, std::span<const PointId> candidates) {
    cut(box, candidates);
    return false;
  }

  const PointSet<D>& points_;
  const NearestRefinement& rule_;
  Visit& visit_;
  std::vector<PointId> nearest_;
  Undominated<D> cut_;
};

}  // namespace detail

/// Whether a node's box lies along the boundary of the root: where the cells of sites reaching
/// outside the root cross it.
template <int D>
bool on_root_boundary(const Node<D>& node) {
  const std::uint64_t full = Tree<D>::cells(0), cells = Tree<D>::cells(node.level);
  for (int a = 0; a < D; ++a)
    if (node.anchor[a] == 0 || node.anchor[a] + cells == full) return true;
  return false;
}

/// Refines the field of distinct sites over `root` for the Voronoi-dual search and calls
/// `visit(node, box, nearest)` once per leaf, `nearest` being a superset of the sites nearest
/// somewhere in the closed box.
/// @throw LimitError when refinement would need more leaves than `max_leaves`
template <int D, class Visit>
Field<D> refine_for_nearest(const PointSet<D>& points, const Cube<D>& root,
                            const NearestRefinement& rule, Visit&& visit) {
  RefineOptions options;
  options.min_leaf = std::ldexp(root.side, -Tree<D>::max_depth);
  options.max_leaves = rule.max_leaves;
  options.progress = rule.progress;
  detail::NearestSplit<D, Visit> split(points, rule, visit);
  Field<D> field = refine_root_down(points, root, options, std::ref(split));
  if (split.deepest_leaves) {
    for (const NodeId leaf : field.tree().leaves()) {
      const Node<D>& node = field.tree().node(leaf);
      if (node.level != Tree<D>::max_depth) continue;
      const Box<D> box = field.tree().box(leaf);
      visit(node, box, split.cut(box, field.candidates(leaf)));
    }
  }
  return field;
}

}  // namespace cdf
