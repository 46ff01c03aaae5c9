#include "core/nearest_candidates.h"

namespace cdf {

template <int D>
void narrow_candidates(const Field<D>& field, NodeId leaf, std::vector<PointId>& out) {
  const auto candidates = field.candidates(leaf);
  if (candidates.empty()) return;
  const PointSet<D>& points = field.points();
  const Box<D> box = field.tree().box(leaf);
  const Vec<D> centre = 0.5 * (box.lo + box.hi);
  PointId q = candidates.front();
  double best = dist2<D>(centre, points[q]);
  for (const PointId p : candidates) {
    const double d2 = dist2<D>(centre, points[p]);
    if (d2 < best) {
      best = d2;
      q = p;
    }
  }
  std::array<Vec<D>, Dim<D>::children> corners;
  std::array<double, Dim<D>::children> to_q;
  for (int k = 0; k < Dim<D>::children; ++k) {
    for (int i = 0; i < D; ++i) corners[k][i] = (k >> i) & 1 ? box.hi[i] : box.lo[i];
    to_q[k] = dist2<D>(corners[k], points[q]) * (1 + 1e-12);
  }
  for (const PointId p : candidates) {
    for (int k = 0; k < Dim<D>::children; ++k) {
      if (dist2<D>(corners[k], points[p]) <= to_q[k]) {
        out.push_back(p);
        break;
      }
    }
  }
}

template <int D>
NearestCandidates<D>::NearestCandidates(const Field<D>& field, const LeafAdjacency<D>& adjacency,
                                        const std::function<bool(NodeId)>& wanted)
    : begin_{0} {
  begin_.reserve(adjacency.size() + 1);
  for (const NodeId leaf : adjacency.leaves()) {
    if (!wanted || wanted(leaf)) narrow_candidates(field, leaf, pool_);
    begin_.push_back(static_cast<std::uint32_t>(pool_.size()));
  }
}

template class NearestCandidates<2>;
template class NearestCandidates<3>;
template void narrow_candidates(const Field<2>&, NodeId, std::vector<PointId>&);
template void narrow_candidates(const Field<3>&, NodeId, std::vector<PointId>&);

}  // namespace cdf
