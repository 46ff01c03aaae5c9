/// @file
/// The refinement of the Voronoi-dual search (thesis 4.2, step 6a; 6.2 in space), in any
/// dimension: a cell splits while more than a limit of the sites that may be nearest in it
/// remain, they are not clustered far from it, and it is not yet much smaller than their
/// spacing or its distance to them. Below that, splitting no longer separates them
/// (co-circular or co-spherical sites stay together at any depth), and the leaf's exact test
/// takes over. Each leaf is handed to that test as it is made (thesis: refinement "terminating
/// whenever an edge is known").
#pragma once

#include <algorithm>
#include <array>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "core/cell_field.h"
#include "core/dominance.h"
#include "core/errors.h"
#include "core/root.h"
#include "core/tree.h"

namespace cdf {

struct NearestRefinement {
  /// Leaves keep at most this many nearest sites, where splitting separates them.
  std::size_t limit = 6;
  /// Cells stop splitting once this many times smaller than the spacing of their nearest sites
  /// or their distance to them.
  double resolution = 64;
  /// Whether a leaf whose list is still longer than 64 gets the dominance cut too (worth it
  /// where the leaf's test grows fast with its list; else the list is handed on uncut).
  bool cut_long_leaves = false;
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

/// Whether a node's box lies along the boundary of the root: where the cells of sites reaching
/// outside the root cross it.
template <int D>
bool on_root_boundary(const Node<D>& node) {
  const std::uint64_t full = Tree<D>::cells(0), cells = Tree<D>::cells(node.level);
  for (int a = 0; a < D; ++a)
    if (node.anchor[a] == 0 || node.anchor[a] + cells == full) return true;
  return false;
}

namespace detail {

/// The descent behind refine_for_nearest: each level's children lists live in reused buffers.
template <int D, class Visit>
class NearestDescent {
 public:
  using Lists = std::array<std::vector<PointId>, Dim<D>::children>;

  NearestDescent(const PointSet<D>& points, Tree<D>& tree, const NearestRefinement& rule,
                 Visit& visit)
      : points_(points),
        tree_(tree),
        rule_(rule),
        visit_(visit),
        evaluator_(points, tree, 1),
        loose_(Tree<D>::max_depth + 1),
        lists_(Tree<D>::max_depth + 1) {}

  void run() {
    std::vector<PointId> all(points_.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = PointId(i);
    visit(Tree<D>::root(), all, 0);
  }

 private:
  /// `list` holds every site nearest somewhere in the node's closed box; `dmin2` is the least
  /// squared distance from the box to them.
  void visit(NodeId n, std::span<const PointId> list, double dmin2) {
    const Node<D> node = tree_.node(n);
    const Box<D> box = tree_.box(node);
    if (!splits(node, list, dmin2)) {
      const bool cut_here = rule_.cut_long_leaves && list.size() > long_list;
      if (cut_here) cut(box, list, scratch_);
      visit_(node, box, cut_here ? std::span<const PointId>(scratch_) : list);
      return;
    }
    if (tree_.leaf_count() + Dim<D>::children - 1 > rule_.max_leaves)
      throw LimitError("refinement would make more than " + std::to_string(rule_.max_leaves) +
                       " leaves (raise the limit)");
    const NodeId first = tree_.split(n);
    if (rule_.progress && ++splits_ % 65536 == 0) rule_.progress(tree_.leaf_count());
    const auto child = [&](int k) { return NodeId{index(first) + std::uint32_t(k)}; };
    Lists& theirs = lists_[node.level + 1];
    std::array<std::span<const PointId>, Dim<D>::children> their_list;
    std::array<double, Dim<D>::children> their_dmin2{};
    if (list.size() > long_list) {
      // The loose bound's filter, all children in one pass (the core's field evaluation).
      ChildLists<D>& loose = loose_[node.level + 1];
      std::array<CellBounds, Dim<D>::children> bounds;
      evaluator_.evaluate_children(node, list, loose, bounds);
      for (int k = 0; k < Dim<D>::children; ++k) {
        their_dmin2[k] = bounds[k].dmin2;
        their_list[k] = loose[k];
        if (loose[k].size() > long_list && !seen_from_afar(loose[k], bounds[k].dmin2)) continue;
        cut(tree_.box(child(k)), loose[k], theirs[k]);
        their_list[k] = theirs[k];
      }
    } else {
      for (int k = 0; k < Dim<D>::children; ++k) {
        their_dmin2[k] = cut(tree_.box(child(k)), list, theirs[k]);
        their_list[k] = theirs[k];
      }
    }
    for (int k = 0; k < Dim<D>::children; ++k) visit(child(k), their_list[k], their_dmin2[k]);
  }

  /// A cell splits while more than `limit` sites may be nearest in it, it is not yet
  /// `resolution` times smaller than their spacing or its distance to them, and they are not
  /// seen from afar: there the Voronoi edges through it are as good as rays from one place,
  /// which splitting does not part, and which doubles may not even order (1e-9 across, 1e9
  /// away, the sites' squared distances differ below their rounding); the leaf's exact test
  /// decides them.
  bool splits(const Node<D>& node, std::span<const PointId> list, double dmin2) const {
    if (list.size() <= rule_.limit || node.level == Tree<D>::max_depth) return false;
    const double side = tree_.side(node.level);
    const double far = side * side * (rule_.resolution * rule_.resolution);
    if (far < dmin2 || seen_from_afar(list, dmin2)) return false;
    if (list.size() > long_list) return true;
    // A cut list comes nearest first: its first limit + 1 sites are those a split must part.
    return far > spacing2<D>(points_, list.first(rule_.limit + 1));
  }

  /// Whether the sites lie within an eighth of their distance from a cell: the cut then keeps
  /// only the few that face it, however many there are, where the loose bound keeps them all,
  /// and the cell splits no further. Else a cluster far below the root's scale made an annulus
  /// of 38,000 leaves per octave of distance, down to the far rule's side.
  bool seen_from_afar(std::span<const PointId> list, double dmin2) const {
    if (!(dmin2 > 0)) return false;
    // Any two sites bound the extent from below: most lists fail on their first two.
    if (list.size() > 1 && dist2<D>(points_[list[0]], points_[list[1]]) * (afar * afar) >= dmin2)
      return false;
    Vec<D> lo = points_[list.front()], hi = lo;
    for (const PointId p : list) {
      lo = lo.cwiseMin(points_[p]);
      hi = hi.cwiseMax(points_[p]);
    }
    return (hi - lo).squaredNorm() * (afar * afar) < dmin2;
  }

  /// The dominance cut of `in` over the box, into `out`; returns the least squared distance
  /// from the box to the sites kept (the site nearest the box is never dominated).
  double cut(const Box<D>& box, std::span<const PointId> in, std::vector<PointId>& out) {
    out.clear();
    cut_.cut(points_, box, in, out);
    double dmin2 = std::numeric_limits<double>::infinity();
    for (const PointId p : out) dmin2 = std::min(dmin2, min_dist2<D>(points_[p], box));
    return dmin2;
  }

  /// Lists longer than this are narrowed by the loose bound alone, unless seen from afar: the
  /// cut is quadratic in what it keeps.
  static constexpr std::size_t long_list = 64;
  /// Sites this many times their extent away are seen from afar.
  static constexpr double afar = 8;

  const PointSet<D>& points_;
  Tree<D>& tree_;
  const NearestRefinement& rule_;
  Visit& visit_;
  CellEvaluator<D> evaluator_;
  std::vector<ChildLists<D>> loose_;  ///< per level: the children's lists by the loose bound
  std::vector<Lists> lists_;          ///< per level: the children's lists after the cut
  std::vector<PointId> scratch_;
  Undominated<D> cut_;
  std::size_t splits_ = 0;
};

}  // namespace detail

/// Refines a tree over `root` for the Voronoi-dual search of the distinct sites. No field is
/// kept: each cell's list is narrowed from its parent's (the loose bound's filter while long,
/// then the dominance cut), so deep cells filter a few sites instead of every candidate the
/// loose bound keeps, and no lists are stored. `visit(node,
/// box, list)` is called once per leaf; `list` is a superset of the sites nearest somewhere in the
/// closed box, dominance-cut unless longer than 64.
/// @throw InputError for a root whose squared distances leave the normal doubles (see
///        require_normal_squares; leaves stop by the sites' spacing, so the root's side is the
///        scale that counts)
/// @throw LimitError when refinement would need more leaves than `max_leaves`
template <int D, class Visit>
Tree<D> refine_for_nearest(const PointSet<D>& points, const Cube<D>& root,
                           const NearestRefinement& rule, Visit&& visit) {
  require_normal_squares(root.side, root.side, "the root's side");
  Tree<D> tree(root.lo, root.side);
  tree.reserve(std::min(rule.max_leaves, points.size() * 16) * 8 / 7 + 1);
  detail::NearestDescent<D, Visit> descent(points, tree, rule, visit);
  descent.run();
  return tree;
}

}  // namespace cdf
