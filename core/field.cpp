#include "core/field.h"

#include <algorithm>
#include <cassert>
#include <limits>

namespace cdf {

template <int D>
Field<D>::Field(const PointSet<D>& points, Tree<D> tree, int subsamples)
    : points_(&points), tree_(std::move(tree)), subsamples_(subsamples) {
  assert(subsamples >= 1 && subsamples <= CellEvaluator<D>::max_subsamples);
  const std::size_t n = tree_.size();
  dmin2_.assign(n, std::numeric_limits<double>::quiet_NaN());
  dmax2_.assign(n, std::numeric_limits<double>::quiet_NaN());
  begin_.assign(n, 0);
  count_.assign(n, 0);
}

template <int D>
NodeId Field<D>::split(NodeId leaf) {
  const NodeId first = tree_.split(leaf);
  const std::size_t n = tree_.size();
  dmin2_.resize(n, std::numeric_limits<double>::quiet_NaN());
  dmax2_.resize(n, std::numeric_limits<double>::quiet_NaN());
  begin_.resize(n, 0);
  count_.resize(n, 0);
  return first;
}

template <int D>
void Field<D>::assign(NodeId leaf, CellBounds bounds, std::span<const PointId> candidates) {
  assert(tree_.is_leaf(leaf));
  assert(pool_.size() + candidates.size() <= UINT32_MAX);
  const std::uint32_t n = index(leaf);
  dmin2_[n] = bounds.dmin2;
  dmax2_[n] = bounds.dmax2;
  begin_[n] = static_cast<std::uint32_t>(pool_.size());
  count_[n] = static_cast<std::uint32_t>(candidates.size());
  pool_.insert(pool_.end(), candidates.begin(), candidates.end());
}

template <int D>
void Field<D>::finish() {
  // Children always come after their parent in the pool, so one backward sweep aggregates.
  for (std::size_t n = tree_.size(); n-- > 0;) {
    const Node<D>& nd = tree_.node(NodeId(n));
    if (nd.is_leaf()) continue;
    double lo = std::numeric_limits<double>::infinity(), hi = 0;
    for (int k = 0; k < Dim<D>::children; ++k) {
      lo = std::min(lo, dmin2_[nd.first_child + k]);
      hi = std::max(hi, dmax2_[nd.first_child + k]);
    }
    dmin2_[n] = lo;
    dmax2_[n] = hi;
    count_[n] = 0;
  }
}

template <int D>
void Field<D>::reserve(std::size_t nodes, std::size_t candidates) {
  tree_.reserve(nodes);
  dmin2_.reserve(nodes);
  dmax2_.reserve(nodes);
  begin_.reserve(nodes);
  count_.reserve(nodes);
  pool_.reserve(candidates);
}

template <int D>
std::size_t Field<D>::bytes() const {
  const std::size_t per_node = sizeof(Node<D>) + 2 * sizeof(double) + 2 * sizeof(std::uint32_t);
  return tree_.size() * per_node + pool_.size() * sizeof(PointId);
}

template class Field<2>;
template class Field<3>;

}  // namespace cdf
