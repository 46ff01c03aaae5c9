#include "core/field.h"

#include <algorithm>
#include <cassert>
#include <limits>

namespace cdf {

template <int D>
Field<D>::Field(const PointSet<D>& points, Tree<D> tree, int subsamples, bool narrowed)
    : points_(&points), tree_(std::move(tree)), subsamples_(subsamples), narrowed_(narrowed) {
  assert(subsamples >= 1 && subsamples <= CellEvaluator<D>::max_subsamples);
  nodes_.resize(tree_.size());
}

template <int D>
void Field<D>::finish() {
  // Children always come after their parent in the pool, so one backward sweep aggregates.
  for (std::size_t n = tree_.size(); n-- > 0;) {
    const Node<D>& nd = tree_.node(NodeId(n));
    if (nd.is_leaf()) continue;
    double lo = std::numeric_limits<double>::infinity(), hi = 0;
    for (int k = 0; k < Dim<D>::children; ++k) {
      lo = std::min(lo, nodes_[nd.first_child + k].dmin2);
      hi = std::max(hi, nodes_[nd.first_child + k].dmax2);
    }
    nodes_[n] = {lo, hi, 0, 0};
  }
}

template <int D>
void Field<D>::reserve(std::size_t nodes, std::size_t candidates) {
  tree_.reserve(nodes);
  reserve_what_fits(nodes_, nodes);
  reserve_what_fits(pool_, candidates);
}

template <int D>
std::size_t Field<D>::bytes() const {
  return tree_.bytes() + nodes_.size() * sizeof(NodeField) + pool_.size() * sizeof(PointId);
}

template class Field<2>;
template class Field<3>;

}  // namespace cdf
