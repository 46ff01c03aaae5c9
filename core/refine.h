/// @file
/// Root-down computation and refinement (thesis 3.1.3 and 3.2, "resolve" of 4.3): a child's
/// field is computed from its parent's candidates only, and a leaf holding the feature is split
/// until it is no larger than the minimum leaf size.
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/field.h"
#include "core/nearest_candidates.h"
#include "core/predicates.h"
#include "core/root.h"

namespace cdf {

struct RefineOptions {
  /// A leaf holding the feature is split while its side exceeds this, so resolved leaves have a
  /// side in (min_leaf / 2, min_leaf].
  double min_leaf = 0;
  /// Deepest level a split may create; -1 for the tree's own limit.
  int max_depth = -1;
  /// Splitting beyond this many leaves throws LimitError (default: about 3 GiB of nodes).
  std::size_t max_leaves = std::size_t{1} << 26;
  /// Storing more candidates than this throws LimitError (default: 4 GiB of indices).
  std::size_t max_candidates = std::size_t{1} << 30;
  /// Sub-boxes per axis for the dmax2 bound; 1 is the loose bound.
  int subsamples = 1;
  /// Keep of each child's candidates only those that can be nearest somewhere in it (the corner
  /// test of narrow_to_nearest), not every point within its bound: far shorter lists where the
  /// points are dense, so less memory and cheaper splits below. Every nearest point is still a
  /// candidate and dmin2 stays exact; dmax2 is an upper bound from the shorter lists, so it may
  /// be looser than the full lists' bound, and the field is no longer surface-out's.
  bool narrow = false;
  /// Called about every 65,536 splits with the current leaf count.
  std::function<void(std::size_t)> progress;
};

/// Checks the options against the root and the tree's limits. `root_magnitude` is the root's
/// magnitude().
/// @throw InputError for a non-positive or non-finite min_leaf, subsamples out of [1, 64], a
///        max_depth beyond the tree's, a min_leaf that needs more levels than the tree has, or
///        one that doubles at the root's coordinates cannot resolve (its leaves would collapse)
void validate(const RefineOptions& options, double root_side, double root_magnitude,
              int tree_max_depth);

namespace detail {

template <int D, class Predicate>
class RootDown {
 public:
  RootDown(Field<D>& field, const RefineOptions& options, Predicate& split)
      : field_(field),
        options_(options),
        split_(split),
        evaluator_(field.points(), field.tree(), field.subsamples()),
        lists_(Tree<D>::max_depth + 1),
        max_depth_(options.max_depth < 0 ? Tree<D>::max_depth : options.max_depth) {}

  void run(std::span<const PointId> all) {
    std::vector<PointId> root;
    const CellBounds b = evaluator_.evaluate(field_.tree().node(Tree<D>::root()), all, root);
    if (options_.narrow)
      root.resize(narrow_to_nearest(field_.points(), field_.tree().box(Tree<D>::root()), root,
                                    root.data()));
    const Node<D> node = field_.tree().node(Tree<D>::root());
    if (refines(node, b, root)) {
      split_leaf(Tree<D>::root(), node, root);
    } else {
      settle(Tree<D>::root(), b, root);
    }
  }

 private:
  /// Whether the leaf `node` with this field is split.
  bool refines(const Node<D>& node, CellBounds bounds, std::span<const PointId> mine) {
    return node.level < max_depth_ && field_.tree().side(node.level) > options_.min_leaf &&
           split_(CellView<D>{node, bounds, mine, field_.tree()});
  }

  /// Stores the field of a leaf that stays one.
  void settle(NodeId n, CellBounds bounds, std::span<const PointId> mine) {
    if (field_.candidate_count() + mine.size() > options_.max_candidates)
      throw LimitError("refinement would store more than " +
                       std::to_string(options_.max_candidates) +
                       " candidates (raise the limit or the minimum leaf size)");
    field_.assign(n, bounds, mine);
  }

  /// Splits leaf n and settles or splits each child in turn; lists_[level] holds the candidates
  /// of the children being visited at that level. A child that stays a leaf, three in four, is
  /// settled here rather than in a call of its own. Returns n's aggregate, which it stores: what
  /// Field::finish would find, without a second pass over the tree.
  CellBounds split_leaf(NodeId n, const Node<D>& node, std::span<const PointId> mine) {
    if (field_.tree().leaf_count() + Dim<D>::children - 1 > options_.max_leaves)
      throw LimitError("refinement would make more than " + std::to_string(options_.max_leaves) +
                       " leaves (raise the limit or the minimum leaf size)");
    const NodeId first = field_.split(n);
    if (options_.progress && ++splits_ % 65536 == 0) options_.progress(field_.tree().leaf_count());
    ChildLists<D>& theirs = lists_[node.level + 1];
    std::array<CellBounds, Dim<D>::children> child_bounds;
    evaluator_.evaluate_children(node, mine, theirs, child_bounds);
    // Copied: the children's own splits overwrite the evaluator's.
    std::array<std::optional<PointId>, Dim<D>::children> seeds;
    if (options_.narrow)
      for (std::size_t k = 0; k < evaluator_.seeds().size(); ++k) seeds[k] = evaluator_.seeds()[k];
    for (int k = 0; k < Dim<D>::children; ++k) {
      const NodeId child{index(first) + std::uint32_t(k)};
      // A single candidate is nearest everywhere in the child: nothing to narrow.
      if (options_.narrow && theirs[k].size() > 1) {
        const std::span<PointId> list = theirs.edit(k);
        theirs.truncate(k, narrow_to_nearest(field_.points(), field_.tree().box(child), list,
                                             list.data(), seeds[k]));
      }
      const Node<D> c = field_.tree().node(child);
      if (refines(c, child_bounds[k], theirs[k])) {
        child_bounds[k] = split_leaf(child, c, theirs[k]);
      } else {
        settle(child, child_bounds[k], theirs[k]);
      }
    }
    CellBounds aggregate{std::numeric_limits<double>::infinity(), 0};
    for (const CellBounds& b : child_bounds) {
      aggregate.dmin2 = std::min(aggregate.dmin2, b.dmin2);
      aggregate.dmax2 = std::max(aggregate.dmax2, b.dmax2);
    }
    field_.aggregate(n, aggregate);
    return aggregate;
  }

  Field<D>& field_;
  const RefineOptions& options_;
  Predicate& split_;
  CellEvaluator<D> evaluator_;
  std::vector<ChildLists<D>> lists_;
  int max_depth_;
  std::size_t splits_ = 0;
};

}  // namespace detail

/// Builds the field over the root cube root-down, splitting every leaf for which
/// `split(CellView<D>)` is true until the stop rules hold.
/// @pre points outlive the returned field
/// @throw InputError for an empty point set or bad options (see validate)
/// @throw LimitError when the leaf or candidate limit would be exceeded
template <int D, class Predicate>
Field<D> refine_root_down(const PointSet<D>& points, const Cube<D>& root,
                          const RefineOptions& options, Predicate split) {
  if (points.empty()) throw InputError("the point set is empty");
  Tree<D> tree(root.lo, root.side);
  validate(options, root.side, magnitude(root), Tree<D>::max_depth);
  Field<D> field(points, std::move(tree), options.subsamples, options.narrow);
  // Measured fields have 30 to 200 leaves per point, and up to 2,900 candidates per point in
  // 3D. The reserve is address space only: its pages are touched as they fill, where a growing
  // pool would copy itself into fresh pages the kernel must zero (a fifth of a 3D build).
  const std::size_t leaves = std::min(options.max_leaves, points.size() * 16 * Dim<D>::children);
  field.reserve(leaves + leaves / (Dim<D>::children - 1) + 1,
                std::min(options.max_candidates, 32 * leaves));
  std::vector<PointId> all(points.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = PointId(i);
  detail::RootDown<D, Predicate>(field, options, split).run(all);
  return field;
}

}  // namespace cdf
