#include "core/leaf_sampler.h"

#include <algorithm>
#include <cassert>
#include <limits>
#include <type_traits>

namespace cdf {
namespace {

/// Calls visit(k, sum) for every point k of an n^D grid, axis 0 fastest, where sum adds
/// axis[i][digit i of k] over the axes in axis order; N, when not 0, is n known statically.
template <int D, int N = 0, class Axes, class Visit>
void for_each_grid_sum(const Axes& axis, int dynamic_n, Visit&& visit) {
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

/// grid[k] = min(grid[k], sum) for every point k of an M^D grid, as for_each_grid_sum visits
/// them, a row along axis 0 at a time: fixed-size array operations the compiler vectorises.
/// With `assign`, grid[k] = sum: the first candidate's values, so no grid is filled first.
template <int D, int M, bool assign = false>
void min_into_grid(const std::array<std::array<double, M>, D>& axis, double* grid) {
  using Row = Eigen::Array<double, M, 1>;
  const Eigen::Map<const Row> first(axis[0].data());
  const auto into = [](Eigen::Map<Row> row, const auto& sums) {
    if constexpr (assign)
      row = sums;
    else
      row = row.min(sums);
  };
  for (int j1 = 0; j1 < M; ++j1) {
    if constexpr (D == 2) {
      into(Eigen::Map<Row>(grid + std::ptrdiff_t{j1} * M), first + axis[1][j1]);
    } else {
      for (int j2 = 0; j2 < M; ++j2)
        into(Eigen::Map<Row>(grid + std::ptrdiff_t{j1 + j2 * M} * M),
             first + axis[1][j1] + axis[2][j2]);
    }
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
  sub_max2_.resize(subs);
  // Digits of a flat index in base `per_axis`, axis 0 least significant.
  const auto digits = [](int flat, int per_axis) {
    std::array<int, D> at;
    for (int i = 0; i < D; ++i, flat /= per_axis) at[i] = flat % per_axis;
    return at;
  };
  for (int s = 0; s < subs; ++s) {
    sub_at_.push_back(digits(s, parts));
    sub_corner_.push_back(corner(sub_at_.back()));
  }
  for (int k = 0; k < Dim<D>::children; ++k) {
    std::array<int, D> c;
    for (int i = 0; i < D; ++i) c[i] = (k >> i) & 1;
    corner_offset_[k] = corner(c);
  }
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
  node_ = field_.tree().node(leaf);
  for (int i = 0; i < D; ++i) field_.tree().sub_edges(node_, i, parts_, edges_[i].data());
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
  if constexpr (N == 0) {
    const double inf = std::numeric_limits<double>::infinity();
    std::fill(corner2_.begin(), corner2_.end(), inf);
    std::fill(sub_min2_.begin(), sub_min2_.end(), inf);
  }
  const PointSet<D>& points = field_.points();
  double* corner2 = corner2_.data();
  double* sub_min2 = sub_min2_.data();
  // With N known, one candidate's axis terms are local arrays the compiler keeps at hand.
  using CornerAxes = std::conditional_t<(N > 0), std::array<std::array<double, N + 1>, D>,
                                        std::array<std::vector<double>, D>>;
  using SubAxes = std::conditional_t<(N > 0), std::array<std::array<double, std::max(N, 1)>, D>,
                                     std::array<std::vector<double>, D>>;
  CornerAxes local_corner_axis;
  SubAxes local_sub_axis;
  CornerAxes& corner_axis = [&]() -> CornerAxes& {
    if constexpr (N > 0)
      return local_corner_axis;
    else
      return corner_axis_;
  }();
  SubAxes& sub_axis = [&]() -> SubAxes& {
    if constexpr (N > 0)
      return local_sub_axis;
    else
      return sub_axis_;
  }();
  if constexpr (N > 0) {
    axis_terms<N>(points[candidates.front()], corner_axis, sub_axis);
    min_into_grid<D, N + 1, true>(corner_axis, corner2);
    min_into_grid<D, N, true>(sub_axis, sub_min2);
  }
  for (const PointId p : candidates.subspan(N > 0 ? 1 : 0)) {
    axis_terms<N>(points[p], corner_axis, sub_axis);
    if constexpr (N > 0) {
      min_into_grid<D, N + 1>(corner_axis, corner2);
      min_into_grid<D, N>(sub_axis, sub_min2);
    } else {
      for_each_grid_sum<D>(corner_axis, parts_ + 1,
                           [&](int k, double d2) { corner2[k] = std::min(corner2[k], d2); });
      for_each_grid_sum<D>(sub_axis, parts_,
                           [&](int s, double d2) { sub_min2[s] = std::min(sub_min2[s], d2); });
    }
  }
  // Each sub-box's largest corner value, once: every level tested against it reads it. In 2D,
  // with the parts known, the larger of neighbouring corners along x and then along y, as
  // fixed-size array operations (corner (i, j) at i + (N + 1) j, sub-box (i, j) at i + N j).
  if constexpr (D == 2 && N > 0) {
    const Eigen::Map<const Eigen::Array<double, N + 1, N + 1>> at(corner2);
    const Eigen::Array<double, N, N + 1> along_x =
        at.template topRows<N>().max(at.template bottomRows<N>());
    Eigen::Map<Eigen::Array<double, N, N>>(sub_max2_.data()) =
        along_x.template leftCols<N>().max(along_x.template rightCols<N>());
  } else {
    for (std::size_t s = 0; s < sub_max2_.size(); ++s) {
      double m = 0;
      for (const int offset : corner_offset_) m = std::max(m, corner2[sub_corner_[s] + offset]);
      sub_max2_[s] = m;
    }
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
    axis_terms<N>(points[p], corner_axis, sub_axis);
    const std::uint32_t object = points.object(p);
    for_each_grid_sum<D, corners_per_axis>(corner_axis, parts_ + 1, [&](int k, double d2) {
      if (corner_found_[k] || d2 != corner2[k]) return;
      corner_found_[k] = 1;
      corner_object_[k] = object;
    });
  }
}

template <int D>
template <int N, class CornerAxes, class SubAxes>
void LeafSampler<D>::axis_terms(const Vec<D>& x, CornerAxes& corner_axis, SubAxes& sub_axis) const {
  const int parts = N > 0 ? N : parts_;
  // The squared distances are sums over axes, so each axis is computed once per edge.
  for (int i = 0; i < D; ++i) {
    const double* e = edges_[i].data();
    if constexpr (N > 0) {
      // The same values as fixed-size arrays, which vectorise: for sub-range t, d[t] = e[t] - x
      // is lo - x, and -d[t + 1] is x - hi exactly.
      using Edges = Eigen::Array<double, N + 1, 1>;
      const Edges d = Eigen::Map<const Edges>(e) - x[i];
      Eigen::Map<Edges>(corner_axis[i].data()) = d.square();
      Eigen::Map<Eigen::Array<double, N, 1>>(sub_axis[i].data()) =
          d.template head<N>().max(-d.template tail<N>()).max(0.0).square();
    } else {
      for (int t = 0; t <= parts; ++t) {
        const double d = e[t] - x[i];
        corner_axis[i][t] = d * d;
      }
      for (int t = 0; t < parts; ++t) sub_axis[i][t] = axis_min_dist2(x[i], e[t], e[t + 1]);
    }
  }
}

template <int D>
Vec<D> LeafSampler<D>::sub_midpoint(int s) const {
  std::array<std::uint64_t, D> odd;
  for (int i = 0; i < D; ++i) odd[i] = 2 * std::uint64_t(sub_at_[s][i]) + 1;
  return mean_midpoint(odd, 1);
}

template <int D>
Vec<D> LeafSampler<D>::mean_midpoint(const std::array<std::uint64_t, D>& odd_sum,
                                     std::uint64_t count) const {
  Vec<D> x;
  for (int i = 0; i < D; ++i)
    x[i] = field_.tree().sub_coord(node_, i, odd_sum[i], 2 * std::uint64_t(parts_) * count);
  return x;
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
