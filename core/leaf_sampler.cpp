#include "core/leaf_sampler.h"

#include <cassert>
#include <limits>

namespace cdf {

template <int D>
LeafSampler<D>::LeafSampler(const Field<D>& field, int parts) : field_(field), parts_(parts) {
  int corners = 1, subs = 1;
  for (int i = 0; i < D; ++i) {
    edges_[i].resize(parts + 1);
    corner_axis_[i].resize(parts + 1);
    sub_axis_[i].resize(parts);
    corners *= parts + 1;
    subs *= parts;
  }
  corner2_.resize(corners);
  corner_object_.resize(corners);
  sub_min2_.resize(subs);
  // Digits of a flat index in base `per_axis`, axis 0 least significant.
  const auto digits = [](int flat, int per_axis) {
    std::array<int, D> at;
    for (int i = 0; i < D; ++i, flat /= per_axis) at[i] = flat % per_axis;
    return at;
  };
  for (int k = 0; k < corners; ++k) corner_at_.push_back(digits(k, parts + 1));
  for (int s = 0; s < subs; ++s) sub_at_.push_back(digits(s, parts));
}

template <int D>
int LeafSampler<D>::corner(const std::array<int, D>& c) const {
  int k = 0;
  for (int i = D - 1; i >= 0; --i) k = k * (parts_ + 1) + c[i];
  return k;
}

template <int D>
void LeafSampler<D>::sample(NodeId leaf, std::span<const PointId> candidates) {
  assert(!candidates.empty());
  const Node<D>& node = field_.tree().node(leaf);
  for (int i = 0; i < D; ++i) field_.tree().sub_edges(node, i, parts_, edges_[i].data());
  const double inf = std::numeric_limits<double>::infinity();
  std::fill(corner2_.begin(), corner2_.end(), inf);
  std::fill(sub_min2_.begin(), sub_min2_.end(), inf);
  const PointSet<D>& points = field_.points();
  for (const PointId p : candidates) {
    const Vec<D>& x = points[p];
    // The squared distances are sums over axes, so each axis is computed once per edge.
    for (int i = 0; i < D; ++i) {
      for (int t = 0; t <= parts_; ++t) {
        const double d = edges_[i][t] - x[i];
        corner_axis_[i][t] = d * d;
      }
      for (int t = 0; t < parts_; ++t)
        sub_axis_[i][t] = axis_min_dist2(x[i], edges_[i][t], edges_[i][t + 1]);
    }
    const std::uint32_t object = points.object(p);
    for (int k = 0; k < static_cast<int>(corner2_.size()); ++k) {
      double d2 = 0;
      for (int i = 0; i < D; ++i) d2 += corner_axis_[i][corner_at_[k][i]];
      if (d2 < corner2_[k]) {
        corner2_[k] = d2;
        corner_object_[k] = object;
      }
    }
    for (int s = 0; s < sub_count(); ++s) {
      double d2 = 0;
      for (int i = 0; i < D; ++i) d2 += sub_axis_[i][sub_at_[s][i]];
      sub_min2_[s] = std::min(sub_min2_[s], d2);
    }
  }
}

template <int D>
double LeafSampler<D>::sub_corner_max2(int s) const {
  const std::array<int, D> at = sub_index(s);
  double m = 0;
  for (int k = 0; k < Dim<D>::children; ++k) {
    std::array<int, D> c = at;
    for (int i = 0; i < D; ++i) c[i] += (k >> i) & 1;
    m = std::max(m, corner2_[corner(c)]);
  }
  return m;
}

template <int D>
Vec<D> LeafSampler<D>::sub_midpoint(int s) const {
  const std::array<int, D> at = sub_index(s);
  Vec<D> mid;
  for (int i = 0; i < D; ++i) mid[i] = 0.5 * (edges_[i][at[i]] + edges_[i][at[i] + 1]);
  return mid;
}

template <int D>
bool LeafSampler<D>::objects_differ(int s) const {
  const std::array<int, D> at = sub_index(s);
  const std::uint32_t first = corner_object_[corner(at)];
  for (int k = 1; k < Dim<D>::children; ++k) {
    std::array<int, D> c = at;
    for (int i = 0; i < D; ++i) c[i] += (k >> i) & 1;
    if (corner_object_[corner(c)] != first) return true;
  }
  return false;
}

template class LeafSampler<2>;
template class LeafSampler<3>;

}  // namespace cdf
