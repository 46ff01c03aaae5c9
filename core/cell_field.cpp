#include "core/cell_field.h"

#include <algorithm>
#include <cassert>
#include <limits>

namespace cdf {

template <int D>
CellEvaluator<D>::CellEvaluator(const PointSet<D>& points, const Tree<D>& tree, int subsamples)
    : points_(points), tree_(tree), parts_(subsamples) {
  assert(subsamples >= 1 && subsamples <= max_subsamples);
  int boxes = 1;
  for (int i = 0; i < D; ++i) boxes *= parts_;
  best_.resize(boxes);
  edges_.resize(D * (parts_ + 1));
  terms_.resize(D * parts_);
}

template <int D>
CellBounds CellEvaluator<D>::evaluate(const Node<D>& cell, std::span<const PointId> in,
                                      std::vector<PointId>& out) {
  assert(!in.empty());
  const int n = parts_;
  const int stride = n + 1;
  for (int i = 0; i < D; ++i) tree_.sub_edges(cell, i, n, &edges_[i * stride]);
  std::fill(best_.begin(), best_.end(), std::numeric_limits<double>::infinity());
  mind2_.resize(in.size());

  double dmin2 = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < in.size(); ++c) {
    const Vec<D>& p = points_[in[c]];
    double m = 0;
    for (int i = 0; i < D; ++i) {
      const double* e = &edges_[i * stride];
      m += axis_min_dist2(p[i], e[0], e[n]);
      for (int j = 0; j < n; ++j) terms_[i * n + j] = axis_max_dist2(p[i], e[j], e[j + 1]);
    }
    mind2_[c] = m;
    dmin2 = std::min(dmin2, m);
    // Sub-box (j0, j1[, j2]) is best_[j0 + n * (j1 + n * j2)]; its terms are summed in axis
    // order, as max_dist2 does, so a one-part split reproduces the loose bound bit for bit.
    if constexpr (D == 2) {
      for (int j1 = 0; j1 < n; ++j1)
        for (int j0 = 0; j0 < n; ++j0) {
          double& b = best_[j0 + n * j1];
          b = std::min(b, terms_[j0] + terms_[n + j1]);
        }
    } else {
      for (int j2 = 0; j2 < n; ++j2)
        for (int j1 = 0; j1 < n; ++j1)
          for (int j0 = 0; j0 < n; ++j0) {
            double& b = best_[j0 + n * (j1 + n * j2)];
            b = std::min(b, terms_[j0] + terms_[n + j1] + terms_[2 * n + j2]);
          }
    }
  }
  const double dmax2 = *std::max_element(best_.begin(), best_.end());
  for (std::size_t c = 0; c < in.size(); ++c)
    if (mind2_[c] <= dmax2) out.push_back(in[c]);
  return {dmin2, dmax2};
}

template class CellEvaluator<2>;
template class CellEvaluator<3>;

}  // namespace cdf
