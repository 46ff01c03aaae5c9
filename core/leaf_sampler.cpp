#include "core/leaf_sampler.h"

#include <cassert>
#include <limits>

namespace cdf {
namespace {

/// Calls visit(k, sum) for every point k of an n^D grid, axis 0 fastest, where sum adds
/// axis[i][digit i of k] over the axes in axis order; N, when not 0, is n known statically.
template <int D, int N = 0, class Visit>
void for_each_grid_sum(const std::array<std::vector<double>, D>& axis, int dynamic_n,
                       Visit&& visit) {
  const int n = N > 0 ? N : dynamic_n;
  std::array<int, D> at{};
  std::array<double, D> held{};  // axis[i][at[i]] for the outer axes, fixed along axis 0
  for (int i = 1; i < D; ++i) held[i] = axis[i][0];
  const double* first = axis[0].data();
  for (int k = 0;;) {
    for (int t = 0; t < n; ++t, ++k) {
      double sum = first[t];
      for (int i = 1; i < D; ++i) sum += held[i];
      visit(k, sum);
    }
    int i = 1;
    while (i < D && ++at[i] == n) {
      at[i] = 0;
      held[i] = axis[i][0];
      ++i;
    }
    if (i == D) return;
    held[i] = axis[i][at[i]];
  }
}

}  // namespace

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
  corner_found_.resize(corners);
  sub_min2_.resize(subs);
  // Digits of a flat index in base `per_axis`, axis 0 least significant.
  const auto digits = [](int flat, int per_axis) {
    std::array<int, D> at;
    for (int i = 0; i < D; ++i, flat /= per_axis) at[i] = flat % per_axis;
    return at;
  };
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
  // The grids' rows are a few values long: with their length known statically they unroll.
  switch (parts_) {
    case 1:
      evaluate<1>(candidates);
      break;
    case 2:
      evaluate<2>(candidates);
      break;
    case 3:
      evaluate<3>(candidates);
      break;
    case 5:
      evaluate<5>(candidates);
      break;
    default:
      evaluate<0>(candidates);
      break;
  }
}

template <int D>
template <int N>
void LeafSampler<D>::evaluate(std::span<const PointId> candidates) {
  constexpr int corners_per_axis = N > 0 ? N + 1 : 0;
  const double inf = std::numeric_limits<double>::infinity();
  std::fill(corner2_.begin(), corner2_.end(), inf);
  std::fill(sub_min2_.begin(), sub_min2_.end(), inf);
  const PointSet<D>& points = field_.points();
  double* corner2 = corner2_.data();
  double* sub_min2 = sub_min2_.data();
  for (const PointId p : candidates) {
    axis_terms<N>(points[p]);
    for_each_grid_sum<D, corners_per_axis>(
        corner_axis_, parts_ + 1, [&](int k, double d2) { corner2[k] = std::min(corner2[k], d2); });
    for_each_grid_sum<D, N>(sub_axis_, parts_,
                            [&](int s, double d2) { sub_min2[s] = std::min(sub_min2[s], d2); });
  }
  // A corner's object is that of the first candidate at its minimum, as a running minimum
  // would keep it; found in a second pass, and only where the candidates' objects differ.
  const std::uint32_t first = points.object(candidates.front());
  std::fill(corner_object_.begin(), corner_object_.end(), first);
  if (std::all_of(candidates.begin(), candidates.end(),
                  [&](PointId p) { return points.object(p) == first; }))
    return;
  std::fill(corner_found_.begin(), corner_found_.end(), 0);
  for (const PointId p : candidates) {
    axis_terms<N>(points[p]);
    const std::uint32_t object = points.object(p);
    for_each_grid_sum<D, corners_per_axis>(corner_axis_, parts_ + 1, [&](int k, double d2) {
      if (corner_found_[k] || d2 != corner2[k]) return;
      corner_found_[k] = 1;
      corner_object_[k] = object;
    });
  }
}

template <int D>
template <int N>
void LeafSampler<D>::axis_terms(const Vec<D>& x) {
  const int parts = N > 0 ? N : parts_;
  // The squared distances are sums over axes, so each axis is computed once per edge.
  for (int i = 0; i < D; ++i) {
    for (int t = 0; t <= parts; ++t) {
      const double d = edges_[i][t] - x[i];
      corner_axis_[i][t] = d * d;
    }
    for (int t = 0; t < parts; ++t)
      sub_axis_[i][t] = axis_min_dist2(x[i], edges_[i][t], edges_[i][t + 1]);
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
