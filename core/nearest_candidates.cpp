#include "core/nearest_candidates.h"

#include <algorithm>
#include <cassert>

namespace cdf {

template <int D>
std::size_t narrow_to_nearest(const PointSet<D>& points, const Box<D>& box,
                              std::span<const PointId> in, PointId* out,
                              std::optional<PointId> against) {
  assert(!in.empty());
  PointId q = against.value_or(in.front());
  if (!against) {
    const Vec<D> centre = 0.5 * (box.lo + box.hi);
    double best = dist2<D>(centre, points[q]);
    for (const PointId p : in) {
      const double d2 = dist2<D>(centre, points[p]);
      if (d2 < best) {
        best = d2;
        q = p;
      }
    }
  }
  // Corners 2j and 2j + 1 differ along axis 0 only, so they are compared as a pair.
  constexpr int pairs = Dim<D>::children / 2;
  constexpr double no_underflow = 1e-290;
  std::array<Eigen::Array2d, pairs> to_q;
  for (int j = 0; j < pairs; ++j) {
    for (int t = 0; t < 2; ++t) {
      const int k = 2 * j + t;
      Vec<D> corner;
      for (int i = 0; i < D; ++i) corner[i] = (k >> i) & 1 ? box.hi[i] : box.lo[i];
      to_q[j][t] = std::max(dist2<D>(corner, points[q]) * (1 + 1e-12), no_underflow);
    }
  }
  std::size_t count = 0;
  for (const PointId p : in) {
    // A corner's squared distance is a sum of squared distances to the box's faces, one per
    // axis, added in axis order as dist2 adds them.
    const Vec<D>& x = points[p];
    const Eigen::Array2d first = (Eigen::Array2d(box.lo[0], box.hi[0]) - x[0]).square();
    std::array<std::array<double, 2>, D - 1> rest;  // axes 1 to D - 1
    for (int i = 1; i < D; ++i) {
      const double lo = box.lo[i] - x[i], hi = box.hi[i] - x[i];
      rest[i - 1] = {lo * lo, hi * hi};
    }
    bool nearer = false;
    for (int j = 0; j < pairs; ++j) {
      Eigen::Array2d d2 = first;
      for (int i = 1; i < D; ++i) d2 += rest[i - 1][(j >> (i - 1)) & 1];
      nearer |= (d2 <= to_q[j]).any();
    }
    // Branch-free: whether a point stays is unpredictable. out[count] is at or before the
    // point read, so an in-place narrowing overwrites only points already read.
    out[count] = p;
    count += nearer;
  }
  return count;
}

template <int D>
void narrow_candidates(const Field<D>& field, NodeId leaf, std::vector<PointId>& out) {
  const auto candidates = field.candidates(leaf);
  if (candidates.empty()) return;
  const std::size_t start = out.size();
  out.resize(start + candidates.size());
  out.resize(start + narrow_to_nearest(field.points(), field.tree().box(leaf), candidates,
                                       out.data() + start));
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
template std::size_t narrow_to_nearest(const PointSet<2>&, const Box<2>&, std::span<const PointId>,
                                       PointId*, std::optional<PointId>);
template std::size_t narrow_to_nearest(const PointSet<3>&, const Box<3>&, std::span<const PointId>,
                                       PointId*, std::optional<PointId>);
template void narrow_candidates(const Field<2>&, NodeId, std::vector<PointId>&);
template void narrow_candidates(const Field<3>&, NodeId, std::vector<PointId>&);

}  // namespace cdf
