#include "core/cell_field.h"

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <limits>
#include <utility>

namespace cdf {

template <int D>
CellEvaluator<D>::CellEvaluator(const PointSet<D>& points, const Tree<D>& tree, int subsamples)
    : points_(points), tree_(tree), parts_(subsamples) {
  assert(subsamples >= 1 && subsamples <= max_subsamples);
  edges_.resize(std::size_t(D) * (parts_ + 1));
  grid_edges_.resize(std::size_t(D) * (2 * parts_ + 1));
}

template <int D>
CellBounds CellEvaluator<D>::evaluate(const Node<D>& cell, std::span<const PointId> in,
                                      std::vector<PointId>& out) {
  assert(!in.empty());
  const int stride = parts_ + 1;
  for (int i = 0; i < D; ++i) tree_.sub_edges(cell, i, parts_, &edges_[std::size_t(i) * stride]);
  mind2_.resize(in.size());
  // One or two parts: every sub-box, in a loop the compiler unrolls. From three on, most
  // sub-boxes cannot hold the maximum and are skipped, as in a split (pruned_bound).
  CellBounds b;
  switch (parts_) {
    case 1:
      b = bound<1>(in);
      break;
    case 2:
      b = bound<2>(in);
      break;
    default:
      b = pruned_cell_bounds(in);
      break;
  }
  const std::size_t start = out.size();
  out.resize(start + in.size());
  std::size_t count = start;
  for (std::size_t c = 0; c < in.size(); ++c) {
    out[count] = in[c];
    count += within_bound(mind2_[c], b.dmax2);
  }
  out.resize(count);
  return b;
}

template <int D>
template <int N>
CellBounds CellEvaluator<D>::bound(std::span<const PointId> in) {
  constexpr int n = N, stride = n + 1;
  // Per sub-box, the smallest farthest-corner distance so far; per axis and part, a point's term.
  constexpr std::size_t boxes = D == 2 ? std::size_t{n} * n : std::size_t{n} * n * n;
  std::array<double, boxes> best;
  best.fill(std::numeric_limits<double>::infinity());
  std::array<double, std::size_t{D} * n> terms;
  double dmin2 = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < in.size(); ++c) {
    const Vec<D>& p = points_[in[c]];
    double m = 0;
    for (int i = 0; i < D; ++i) {
      const double* e = &edges_[std::size_t(i) * stride];
      m += axis_min_dist2(p[i], e[0], e[n]);
      for (int j = 0; j < n; ++j) terms[i * n + j] = axis_max_dist2(p[i], e[j], e[j + 1]);
    }
    mind2_[c] = m;
    dmin2 = std::min(dmin2, m);
    // Sub-box (j0, j1[, j2]) is best[j0 + n * (j1 + n * j2)]; its terms are summed in axis
    // order, as max_dist2 does, so a one-part split reproduces the loose bound bit for bit.
    if constexpr (D == 2) {
      for (int j1 = 0; j1 < n; ++j1) {
        for (int j0 = 0; j0 < n; ++j0) {
          double& b = best[j0 + n * j1];
          b = std::min(b, terms[j0] + terms[n + j1]);
        }
      }
    } else {
      for (int j2 = 0; j2 < n; ++j2) {
        for (int j1 = 0; j1 < n; ++j1) {
          for (int j0 = 0; j0 < n; ++j0) {
            double& b = best[j0 + n * (j1 + n * j2)];
            b = std::min(b, terms[j0] + terms[n + j1] + terms[2 * n + j2]);
          }
        }
      }
    }
  }
  return {dmin2, *std::max_element(best.begin(), best.end())};
}

template <int D>
void CellEvaluator<D>::evaluate_children(const Node<D>& parent, std::span<const PointId> in,
                                         ChildLists<D>& out,
                                         std::array<CellBounds, Dim<D>::children>& bounds) {
  assert(!in.empty());
  switch (parts_) {
    case 1:
      children<1>(parent, in, out, bounds);
      break;
    case 2:
      children<2>(parent, in, out, bounds);
      break;
    case 3:
      children<3>(parent, in, out, bounds);
      break;
    default:
      children<0>(parent, in, out, bounds);
      break;
  }
}

template <int D>
template <int N>
void CellEvaluator<D>::children(const Node<D>& parent, std::span<const PointId> in,
                                ChildLists<D>& out,
                                std::array<CellBounds, Dim<D>::children>& bounds) {
  constexpr int children = Dim<D>::children;
  using PerChild = Eigen::Array<double, children, 1>;
  const int n = N > 0 ? N : parts_, m = 2 * n;
  const std::size_t k = in.size();
  // The parent's 2N-part edges are the children's N-part edges: the same lattice positions.
  for (int i = 0; i < D; ++i) tree_.sub_edges(parent, i, m, &grid_edges_[std::size_t(i) * (m + 1)]);
  const auto edge = [&](int i, int j) { return grid_edges_[std::size_t(i) * (m + 1) + j]; };
  // Per candidate and axis, its squared distances to the lower and the upper half of the parent.
  constexpr std::size_t halves = std::size_t{2} * D;
  if (halves_.size() < halves * k) halves_.resize(halves * k);  // grown only: no zero-filling
  // Each value below is computed as the scalar evaluate() computes it, up to the sign of a zero
  // before squaring (e - p is -(p - e) exactly); sums over the axes run in axis order.
  PerChild best = PerChild::Constant(std::numeric_limits<double>::infinity());
  // From three parts per axis on, most sub-boxes need not be computed (see pruned_bounds); that
  // needs each child's loose bound and its minimiser, which cost more than they save for two.
  constexpr bool pruned = N == 0 || N >= 3;
  // With two parts the parent's 4^D-box grid is filled in this pass, a candidate at a time:
  // one row of the grid per (j1[, j2]), so every step is a fixed-size array operation.
  constexpr bool grid = N == 2;
  constexpr int grid_parts = grid ? 2 * N : 1;
  using GridRow = Eigen::Array<double, grid_parts, 1>;
  using Grid = Eigen::Array<double, grid_parts, D == 2 ? grid_parts : grid_parts * grid_parts>;
  std::array<GridRow, D> part_lo, part_hi;
  if constexpr (grid) {
    for (int i = 0; i < D; ++i) {
      for (int j = 0; j < m; ++j) {
        part_lo[i][j] = edge(i, j);
        part_hi[i][j] = edge(i, j + 1);
      }
    }
  }
  Grid sub = Grid::Constant(std::numeric_limits<double>::infinity());
  // Locals, not members: the stores into halves_ would make the compiler reload members.
  std::array<Eigen::Array2d, D> low_ends, high_ends;  // per axis: both halves' lower, upper ends
  for (int i = 0; i < D; ++i) {
    low_ends[i] = Eigen::Array2d(edge(i, 0), edge(i, n));
    high_ends[i] = Eigen::Array2d(edge(i, n), edge(i, m));
  }
  const std::span<const Vec<D>> coords = points_.coords();
  double* const halves_of = halves_.data();
  std::array<PointId, children> seeds{};
  for (std::size_t r = 0; r < k; ++r) {
    const PointId id = in[r];
    const Vec<D>& p = coords[index(id)];
    std::array<Eigen::Array2d, D> term;
    for (int i = 0; i < D; ++i) {
      // p's offsets from the lower and the upper end of either half of the parent.
      const Eigen::Array2d lower = p[i] - low_ends[i], upper = p[i] - high_ends[i];
      Eigen::Map<Eigen::Array2d> half(halves_of + halves * r + std::size_t{2} * i);
      half = (-lower).max(0.0).max(upper).square();
      if constexpr (!grid) term[i] = lower.max(-upper).square();
    }
    if constexpr (grid) {
      // Sub-box (j0, j1[, j2]) of the grid: its farthest-corner distance summed in axis order.
      std::array<GridRow, D> far;
      for (int i = 0; i < D; ++i) far[i] = (p[i] - part_lo[i]).max(part_hi[i] - p[i]).square();
      for (int j1 = 0; j1 < m; ++j1) {
        const GridRow two = far[0] + far[1][j1];
        if constexpr (D == 2)
          sub.col(j1) = sub.col(j1).min(two);
        else
          for (int j2 = 0; j2 < m; ++j2)
            sub.col(j1 + m * j2) = sub.col(j1 + m * j2).min(two + far[2][j2]);
      }
      continue;
    }
    // The loose bound of child c is its own farthest-corner distance: children 2q and
    // 2q + 1 differ along the first axis only.
    for (int q = 0; q < children / 2; ++q) {
      Eigen::Array2d sum = term[0] + term[1][q & 1];
      if constexpr (D == 3) sum += term[2][q >> 1];
      // The first minimiser, selected without a branch (a new minimum is hard to predict).
      if constexpr (pruned)
        for (int l = 0; l < 2; ++l)
          seeds[2 * q + l] = sum[l] < best[2 * q + l] ? id : seeds[2 * q + l];
      best.template segment<2>(2 * q) = best.template segment<2>(2 * q).min(sum);
    }
  }
  if constexpr (pruned) seeds_ = seeds;
  PerChild dmax2;
  if constexpr (N == 1) {
    dmax2 = best;
  } else if constexpr (grid) {
    // Child c's sub-boxes are the block of the grid on its side of each axis.
    for (int c = 0; c < children; ++c) {
      const int o0 = (c & 1) * N, o1 = (c >> 1 & 1) * N, o2 = D == 3 ? (c >> 2 & 1) * N : 0;
      double b = 0;
      for (int j2 = 0; j2 < (D == 3 ? N : 1); ++j2)
        b = std::max(b, sub.template block<N, N>(o0, o1 + m * (o2 + j2)).maxCoeff());
      dmax2[c] = b;
    }
  } else {
    const std::array<double, children> bounds = pruned_bounds(in, n);
    for (int c = 0; c < children; ++c) dmax2[c] = bounds[c];
  }
  PerChild limit;
  // Child c's list starts at c * k in one buffer; end[c] is one past its last candidate.
  PointId* const lists = out.prepare(k);
  std::array<std::size_t, children> end;
  for (int c = 0; c < children; ++c) {
    limit[c] = rounded_bound(dmax2[c]);
    end[c] = c * k;
  }
  // Every candidate against all children at once: children 2q and 2q + 1 differ only along
  // the first axis, so their distances are one pair of the first axis's halves plus the rest.
  PerChild dmin2 = PerChild::Constant(std::numeric_limits<double>::infinity());
  for (std::size_t r = 0; r < k; ++r) {
    const double* h = &halves_[halves * r];
    const Eigen::Array2d first = Eigen::Map<const Eigen::Array2d>(h);
    PerChild mind2;
    for (int q = 0; q < children / 2; ++q) {
      if constexpr (D == 2)
        mind2.template segment<2>(2 * q) = first + h[2 + q];
      else
        mind2.template segment<2>(2 * q) = first + h[2 + (q & 1)] + h[4 + (q >> 1)];
    }
    dmin2 = dmin2.min(mind2);
    // Branch-free: whether a candidate stays is close to a coin toss near a boundary.
    const PointId id = in[r];
    for (int c = 0; c < children; ++c) {
      lists[end[c]] = id;
      end[c] += mind2[c] <= limit[c];
    }
  }
  for (int c = 0; c < children; ++c) {
    out.size_[c] = end[c] - c * k;
    bounds[c] = {dmin2[c], dmax2[c]};
  }
}

template <int D>
void CellEvaluator<D>::grid_coordinates(std::span<const PointId> in, int m) {
  const Eigen::Index k = static_cast<Eigen::Index>(in.size()), columns = D + D * m;
  if (columns_.rows() < k || columns_.cols() < columns)
    columns_.resize(std::max(k, columns_.rows()), std::max(columns, columns_.cols()));
  // One column per quantity, one row per candidate: every step on them is a loop over the
  // candidates that vectorises.
  for (Eigen::Index c = 0; c < k; ++c)
    for (int i = 0; i < D; ++i) columns_(c, i) = points_[in[c]][i];
}

namespace {

/// The candidates' farthest-end distances to each part of each axis of an m-part grid, as
/// columns after their coordinates (CellEvaluator::grid_coordinates), each filled when first
/// asked for: only the sub-boxes computed exactly need theirs.
template <int D>
class GridTerms {
 public:
  /// @param edges D rows of m + 1 part edges
  GridTerms(Eigen::ArrayXXd& columns, const double* edges, int m, Eigen::Index k)
      : columns_(columns), edges_(edges), m_(m), k_(k) {}

  /// The edges of axis i, from part `first` on.
  const double* edges(int i, int first) const { return edges_ + std::size_t(i) * (m_ + 1) + first; }

  /// The candidates' farthest-end distances to part j of axis i. Forced inline: GCC left it out
  /// of line, which cost a split a tenth more.
  [[gnu::always_inline]] auto operator()(int i, int j) {
    if (!filled_[i * m_ + j]) {
      const double* e = edges(i, 0);
      const auto p = columns_.col(i).head(k_);
      columns_.col(D + i * m_ + j).head(k_) = (p - e[j]).max(e[j + 1] - p).square();
      filled_[i * m_ + j] = true;
    }
    return columns_.col(D + i * m_ + j).head(k_);
  }

 private:
  Eigen::ArrayXXd& columns_;
  const double* edges_;
  int m_;
  Eigen::Index k_;
  std::array<bool, std::size_t{D} * 2 * CellEvaluator<D>::max_subsamples> filled_{};
};

/// The subsampled bound of the box made of parts offset[i] to offset[i] + n - 1 along each axis
/// i of the grid: the largest of its sub-boxes' bounds, each a minimum over the candidates.
/// Any one candidate's farthest-corner distance bounds a sub-box's from above, so `seed`, one of
/// the candidates, gives every sub-box an upper bound; sub-boxes are computed exactly from the
/// largest upper bound down, and once the largest exact value so far reaches the next upper
/// bound, no remaining sub-box can raise the maximum. Whatever the order, the result is the
/// largest exact value: the order only decides how soon the search stops. `frontier` is scratch.
template <int D>
double pruned_bound(GridTerms<D>& terms, const std::array<int, D>& offset, int n,
                    const Vec<D>& seed, std::vector<std::pair<double, std::uint32_t>>& frontier) {
  assert(n >= 2 && n <= 255);
  // Per axis, the seed's terms, and the parts of its two largest.
  constexpr int most = CellEvaluator<D>::max_subsamples;
  std::array<std::array<double, most>, D> to_seed;
  std::array<int, D> first, second;
  for (int i = 0; i < D; ++i) {
    const double* e = terms.edges(i, offset[i]);
    first[i] = 0;
    second[i] = -1;
    for (int j = 0; j < n; ++j) {
      to_seed[i][j] = axis_max_dist2(seed[i], e[j], e[j + 1]);
      if (j == 0) continue;
      if (to_seed[i][j] > to_seed[i][first[i]]) {
        second[i] = first[i];
        first[i] = j;
      } else if (second[i] < 0 || to_seed[i][j] > to_seed[i][second[i]]) {
        second[i] = j;
      }
    }
  }
  // Summed in axis order, as the exact pass sums the seed's own row.
  const auto upper = [&](const std::array<int, D>& part) {
    double u = to_seed[0][part[0]] + to_seed[1][part[1]];
    if constexpr (D == 3) u += to_seed[2][part[2]];
    return u;
  };
  const auto exact = [&](const std::array<int, D>& part) {
    if constexpr (D == 2)
      return (terms(0, offset[0] + part[0]) + terms(1, offset[1] + part[1])).minCoeff();
    else
      return (terms(0, offset[0] + part[0]) + terms(1, offset[1] + part[1]) +
              terms(2, offset[2] + part[2]))
          .minCoeff();
  };
  // The sub-box of every axis's largest term has the largest upper bound (rounding is
  // monotonic), and the next largest is that box moved to one axis's second largest term:
  // usually the first exact value already reaches it.
  double largest = exact(first);
  double next = 0;
  for (int i = 0; i < D; ++i) {
    std::array<int, D> part = first;
    part[i] = second[i];
    next = std::max(next, upper(part));
  }
  if (!(next > largest)) return largest;
  // Otherwise the sub-boxes in decreasing order of their upper bounds, from a heap of their
  // ranks along the axes (a byte each; rank r of axis i is its part by_term[i][r]). Raising a
  // rank keeps the bound or lowers it, so a sub-box enters when the one before it along its
  // first nonzero rank leaves: each enters once, never before one with a larger bound. Ranks
  // all zero are the sub-box computed first (both orders put the lowest of equal terms first).
  std::array<std::array<std::uint8_t, most>, D> by_term;
  for (int i = 0; i < D; ++i) {
    for (int j = 0; j < n; ++j) {
      int at = j;  // an insertion sort: a few parts
      for (; at > 0 && to_seed[i][by_term[i][at - 1]] < to_seed[i][j]; --at)
        by_term[i][at] = by_term[i][at - 1];
      by_term[i][at] = static_cast<std::uint8_t>(j);
    }
    assert(by_term[i][0] == first[i]);
  }
  const auto rank = [](std::uint32_t ranks, int i) { return int(ranks >> (8 * i) & 255); };
  const auto parts = [&](std::uint32_t ranks) {
    std::array<int, D> part;
    for (int i = 0; i < D; ++i) part[i] = by_term[i][rank(ranks, i)];
    return part;
  };
  const auto enter_after = [&](std::uint32_t ranks) {
    for (int i = 0; i < D; ++i) {
      if (rank(ranks, i) + 1 < n) {
        const std::uint32_t after = ranks + (std::uint32_t{1} << (8 * i));
        frontier.emplace_back(upper(parts(after)), after);
        std::push_heap(frontier.begin(), frontier.end());
      }
      if (rank(ranks, i) != 0) break;
    }
  };
  frontier.clear();
  enter_after(0);
  while (!frontier.empty() && frontier.front().first > largest) {
    std::pop_heap(frontier.begin(), frontier.end());
    const std::uint32_t ranks = frontier.back().second;
    frontier.pop_back();
    largest = std::max(largest, exact(parts(ranks)));
    enter_after(ranks);
  }
  return largest;
}

}  // namespace

template <int D>
std::array<double, Dim<D>::children> CellEvaluator<D>::pruned_bounds(std::span<const PointId> in,
                                                                     int n) {
  const int m = 2 * n;
  grid_coordinates(in, m);
  // The children share the parent's grid, and children on one side of an axis its columns there.
  GridTerms<D> terms(columns_, grid_edges_.data(), m, static_cast<Eigen::Index>(in.size()));
  std::array<double, Dim<D>::children> dmax2;
  for (int c = 0; c < Dim<D>::children; ++c) {
    std::array<int, D> offset;
    for (int i = 0; i < D; ++i) offset[i] = (c >> i & 1) * n;
    dmax2[c] = pruned_bound<D>(terms, offset, n, points_[seeds_[c]], frontier_);
  }
  return dmax2;
}

template <int D>
CellBounds CellEvaluator<D>::pruned_cell_bounds(std::span<const PointId> in) {
  const int n = parts_, stride = n + 1;
  // mind2_ and dmin2 as bound() computes them, and the first minimiser of the loose bound.
  double dmin2 = std::numeric_limits<double>::infinity();
  double loose = std::numeric_limits<double>::infinity();
  PointId seed = in.front();
  for (std::size_t c = 0; c < in.size(); ++c) {
    const Vec<D>& p = points_[in[c]];
    double near = 0, far = 0;
    for (int i = 0; i < D; ++i) {
      const double* e = &edges_[std::size_t(i) * stride];
      near += axis_min_dist2(p[i], e[0], e[n]);
      far += axis_max_dist2(p[i], e[0], e[n]);
    }
    mind2_[c] = near;
    dmin2 = std::min(dmin2, near);
    seed = far < loose ? in[c] : seed;
    loose = std::min(loose, far);
  }
  grid_coordinates(in, n);
  GridTerms<D> terms(columns_, edges_.data(), n, static_cast<Eigen::Index>(in.size()));
  return {dmin2, pruned_bound<D>(terms, std::array<int, D>{}, n, points_[seed], frontier_)};
}

template class CellEvaluator<2>;
template class CellEvaluator<3>;

}  // namespace cdf
