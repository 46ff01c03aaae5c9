#include "core/cell_field.h"

#include <algorithm>
#include <cassert>
#include <limits>

namespace cdf {

template <int D>
CellEvaluator<D>::CellEvaluator(const PointSet<D>& points, const Tree<D>& tree, int subsamples)
    : points_(points), tree_(tree), parts_(subsamples) {
  assert(subsamples >= 1 && subsamples <= max_subsamples);
  std::size_t boxes = 1;
  for (int i = 0; i < D; ++i) boxes *= std::size_t(parts_);
  best_.resize(boxes);
  edges_.resize(std::size_t(D) * (parts_ + 1));
  terms_.resize(std::size_t(D) * parts_);
  grid_best_.resize(boxes << D);
  grid_edges_.resize(std::size_t(D) * (2 * parts_ + 1));
}

template <int D>
CellBounds CellEvaluator<D>::evaluate(const Node<D>& cell, std::span<const PointId> in,
                                      std::vector<PointId>& out) {
  assert(!in.empty());
  const int stride = parts_ + 1;
  for (int i = 0; i < D; ++i) tree_.sub_edges(cell, i, parts_, &edges_[std::size_t(i) * stride]);
  mind2_.resize(in.size());
  // The common splits get a loop the compiler can unroll; any other count takes the general one.
  CellBounds b;
  switch (parts_) {
    case 1:
      b = bound<1>(in);
      break;
    case 2:
      b = bound<2>(in);
      break;
    case 3:
      b = bound<3>(in);
      break;
    default:
      b = bound<0>(in);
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
  const int n = N > 0 ? N : parts_;
  const int stride = n + 1;
  double* best = best_.data();
  double* terms = terms_.data();
  std::fill(best_.begin(), best_.end(), std::numeric_limits<double>::infinity());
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
  return {dmin2, *std::max_element(best_.begin(), best_.end())};
}

template <int D>
void CellEvaluator<D>::evaluate_children(const Node<D>& parent, std::span<const PointId> in,
                                         std::array<std::vector<PointId>, Dim<D>::children>& out,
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
                                std::array<std::vector<PointId>, Dim<D>::children>& out,
                                std::array<CellBounds, Dim<D>::children>& bounds) {
  const int n = N > 0 ? N : parts_, m = 2 * n;
  const Eigen::Index k = static_cast<Eigen::Index>(in.size());
  // The parent's 2N-part edges are the children's N-part edges: the same lattice positions.
  for (int i = 0; i < D; ++i) tree_.sub_edges(parent, i, m, &grid_edges_[std::size_t(i) * (m + 1)]);
  if (columns_.rows() < k) {
    columns_.resize(k, D + D * m + 2 * D);
    mind_.resize(k);
  }
  // One column per quantity, one row per candidate: every step below is a loop over the
  // candidates that vectorises. Each value is computed as the scalar evaluate() computes it.
  auto coord = [&](int i) { return columns_.col(i).head(k); };
  auto term = [&](int i, int j) { return columns_.col(D + i * m + j).head(k); };
  auto half = [&](int i, int side) { return columns_.col(D + D * m + 2 * i + side).head(k); };
  for (Eigen::Index c = 0; c < k; ++c)
    for (int i = 0; i < D; ++i) columns_(c, i) = points_[in[c]][i];
  for (int i = 0; i < D; ++i) {
    const double* e = &grid_edges_[std::size_t(i) * (m + 1)];
    const auto p = coord(i);
    half(i, 0) = (e[0] - p).max(0.0).max(p - e[n]).square();
    half(i, 1) = (e[n] - p).max(0.0).max(p - e[m]).square();
    for (int j = 0; j < m; ++j) term(i, j) = (p - e[j]).max(e[j + 1] - p).square();
  }
  double* best = grid_best_.data();
  if constexpr (D == 2) {
    for (int j1 = 0; j1 < m; ++j1)
      for (int j0 = 0; j0 < m; ++j0) best[j0 + m * j1] = (term(0, j0) + term(1, j1)).minCoeff();
  } else {
    for (int j2 = 0; j2 < m; ++j2)
      for (int j1 = 0; j1 < m; ++j1)
        for (int j0 = 0; j0 < m; ++j0)
          best[j0 + m * (j1 + m * j2)] = (term(0, j0) + term(1, j1) + term(2, j2)).minCoeff();
  }
  for (int c = 0; c < Dim<D>::children; ++c) {
    // Child c's sub-boxes are the block of the 2N grid on its side of each axis.
    double dmax2 = 0;
    const int o0 = (c & 1) * n, o1 = (c >> 1 & 1) * n, o2 = D == 3 ? (c >> 2 & 1) * n : 0;
    for (int j2 = 0; j2 < (D == 3 ? n : 1); ++j2)
      for (int j1 = 0; j1 < n; ++j1)
        for (int j0 = 0; j0 < n; ++j0)
          dmax2 = std::max(dmax2, best[(o0 + j0) + m * ((o1 + j1) + m * (o2 + j2))]);
    auto mind = mind_.head(k);
    if constexpr (D == 2)
      mind = half(0, c & 1) + half(1, c >> 1 & 1);
    else
      mind = half(0, c & 1) + half(1, c >> 1 & 1) + half(2, c >> 2 & 1);
    // Branch-free filter: whether a candidate stays is close to a coin toss near a boundary.
    std::vector<PointId>& kept = out[c];
    kept.resize(in.size());
    std::size_t count = 0;
    for (Eigen::Index r = 0; r < k; ++r) {
      kept[count] = in[r];
      count += within_bound(mind[r], dmax2);
    }
    kept.resize(count);
    bounds[c] = {mind.minCoeff(), dmax2};
  }
}

template class CellEvaluator<2>;
template class CellEvaluator<3>;

}  // namespace cdf
