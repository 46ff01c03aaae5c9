/// @file
/// The correspondence distance field (thesis 3.1.2, the OwnPt array) over a tree: per node the
/// exact dmin2, the upper bound dmax2, and a leaf's candidates as a range into one flat pool.
#pragma once

#include <cassert>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "core/bulk_array.h"
#include "core/cell_field.h"
#include "core/point_set.h"
#include "core/tree.h"

namespace cdf {

/// The field owns its tree and refers to the points, which the caller owns and keeps alive.
///
/// A leaf carries its cell's exact field (see CellEvaluator). An internal node carries the
/// aggregate of its leaves: dmin2 the minimum of theirs (exact for its box), dmax2 the maximum of
/// theirs (an upper bound), and no candidates of its own.
template <int D>
class Field {
 public:
  /// An empty field over `tree`: every node still to be assigned; `narrowed` says that the
  /// lists assigned will be narrowed (RefineOptions::narrow).
  /// @pre 1 <= subsamples <= CellEvaluator<D>::max_subsamples
  Field(const PointSet<D>& points, Tree<D> tree, int subsamples, bool narrowed = false);

  const PointSet<D>& points() const { return *points_; }
  const Tree<D>& tree() const { return tree_; }
  int subsamples() const { return subsamples_; }
  /// Whether every leaf's list holds only points narrow_to_nearest keeps for its box.
  bool narrowed() const { return narrowed_; }

  double dmin2(NodeId n) const { return nodes_[index(n)].dmin2; }
  double dmax2(NodeId n) const { return nodes_[index(n)].dmax2; }
  /// A leaf's candidates, ascending point indices; empty for an internal node.
  std::span<const PointId> candidates(NodeId n) const {
    const NodeField& f = nodes_[index(n)];
    return {pool_.data() + f.begin, f.count};
  }
  /// Candidates stored over all leaves.
  std::size_t candidate_count() const { return pool_.size(); }
  /// Bytes in use by the tree, the per-node arrays and the pool. Reserved address space that
  /// was never written is not counted: the kernel gives it no memory.
  std::size_t bytes() const;
  /// Reserves address space for a build, so that growing never copies; untouched, it costs
  /// no memory.
  void reserve(std::size_t nodes, std::size_t candidates);

  /// Splits a leaf, making room for its children's field; the parent's candidates stay until
  /// the children are assigned (they are the input to evaluate them).
  NodeId split(NodeId leaf) {
    const NodeId first = tree_.split(leaf);
    NodeField* const children = nodes_.extend(Dim<D>::children);
    for (int k = 0; k < Dim<D>::children; ++k) children[k] = NodeField{};
    return first;
  }
  /// Sets a leaf's field, appending its candidates to the pool. Inline, with a loop for the
  /// copy: a build assigns millions of leaves of a few candidates each, and the call and a
  /// memcpy per leaf cost more than the copying.
  void assign(NodeId leaf, CellBounds bounds, std::span<const PointId> candidates) {
    assert(tree_.is_leaf(leaf));
    assert(pool_.size() + candidates.size() <= UINT32_MAX);
    nodes_[index(leaf)] = {bounds.dmin2, bounds.dmax2, static_cast<std::uint32_t>(pool_.size()),
                           static_cast<std::uint32_t>(candidates.size())};
    PointId* out = pool_.extend(candidates.size());
    for (const PointId p : candidates) *out++ = p;
  }
  /// Sets an internal node's aggregate of its leaves (see the class comment).
  void aggregate(NodeId internal, CellBounds bounds) {
    assert(!tree_.is_leaf(internal));
    nodes_[index(internal)] = {bounds.dmin2, bounds.dmax2, 0, 0};
  }
  /// Aggregates every internal node from its children, for a builder that assigned the leaves
  /// only.
  void finish();

 private:
  const PointSet<D>* points_;
  Tree<D> tree_;
  int subsamples_;
  bool narrowed_;
  /// One record per tree node, so that a split grows one array.
  struct NodeField {
    double dmin2 = std::numeric_limits<double>::quiet_NaN();  ///< NaN until assigned
    double dmax2 = std::numeric_limits<double>::quiet_NaN();
    std::uint32_t begin = 0, count = 0;  ///< the leaf's range in pool_
  };
  BulkArray<NodeField> nodes_;
  BulkArray<PointId> pool_;
};

extern template class Field<2>;
extern template class Field<3>;

}  // namespace cdf
