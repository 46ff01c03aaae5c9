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
  for (std::size_t c = 0; c < in.size(); ++c)
    if (mind2_[c] <= b.dmax2) out.push_back(in[c]);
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

template class CellEvaluator<2>;
template class CellEvaluator<3>;

}  // namespace cdf
