/// @file
/// Nearest-point search over a uniform bucket grid, by shells of buckets: the independent
/// ground truth the distance benchmarks check every method against.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/point_set.h"

namespace cdf::bench {

template <int D>
class BucketGrid {
 public:
  explicit BucketGrid(const PointSet<D>& points) : points_(points) {
    const Box<D> b = points.bounds();
    lo_ = b.lo;
    const double extent = std::max((b.hi - b.lo).maxCoeff(), 1e-300);
    cells_ = std::max(1, int(std::pow(double(points.size()), 1.0 / D)));
    side_ = extent / cells_ * (1 + 1e-12);
    std::size_t total = 1;
    for (int i = 0; i < D; ++i) total *= cells_;
    begin_.assign(total + 1, 0);
    std::vector<std::size_t> home(points.size());
    for (std::size_t k = 0; k < points.size(); ++k) {
      home[k] = flat(bucket(points[PointId(k)]));
      ++begin_[home[k] + 1];
    }
    for (std::size_t c = 0; c < total; ++c) begin_[c + 1] += begin_[c];
    items_.resize(points.size());
    std::vector<std::size_t> fill(begin_.begin(), begin_.end() - 1);
    for (std::size_t k = 0; k < points.size(); ++k) items_[fill[home[k]]++] = PointId(k);
  }

  /// The exact nearest squared distance at x.
  double nearest2(const Vec<D>& x) const {
    const std::array<int, D> c = bucket(x);
    double best = std::numeric_limits<double>::infinity();
    for (int r = 0;; ++r) {
      // Every point not yet seen lies outside the box of shells 0..r-1; stop once that box's
      // nearest face is farther than the best so far.
      if (r > 0) {
        double gap = std::numeric_limits<double>::infinity();
        for (int i = 0; i < D; ++i) {
          const double lower = lo_[i] + (c[i] - (r - 1)) * side_;
          const double upper = lo_[i] + (c[i] + r) * side_;
          gap = std::min({gap, x[i] - lower, upper - x[i]});
        }
        if (gap > 0 && gap * gap >= best) return best;
        if (r > cells_ + 1) return best;
      }
      visit_shell(c, r, [&](std::size_t b) {
        for (std::size_t k = begin_[b]; k < begin_[b + 1]; ++k)
          best = std::min(best, dist2(points_[items_[k]], x));
      });
    }
  }

 private:
  std::array<int, D> bucket(const Vec<D>& x) const {
    std::array<int, D> c;
    for (int i = 0; i < D; ++i)
      c[i] = std::clamp(int(std::floor((x[i] - lo_[i]) / side_)), 0, cells_ - 1);
    return c;
  }
  std::size_t flat(const std::array<int, D>& c) const {
    std::size_t f = 0;
    for (int i = D - 1; i >= 0; --i) f = f * cells_ + c[i];
    return f;
  }
  /// Calls fn for every bucket whose Chebyshev distance from c is exactly r.
  template <class Fn>
  void visit_shell(const std::array<int, D>& c, int r, Fn&& fn) const {
    std::array<int, D> o;
    o.fill(-r);
    while (true) {
      int far = 0;
      bool inside = true;
      std::array<int, D> b;
      for (int i = 0; i < D; ++i) {
        far = std::max(far, std::abs(o[i]));
        b[i] = c[i] + o[i];
        inside = inside && b[i] >= 0 && b[i] < cells_;
      }
      if (far == r && inside) fn(flat(b));
      int i = 0;
      while (i < D && ++o[i] > r) o[i++] = -r;
      if (i == D) return;
    }
  }

  const PointSet<D>& points_;
  Vec<D> lo_;
  double side_;
  int cells_;
  std::vector<std::size_t> begin_;
  std::vector<PointId> items_;
};

}  // namespace cdf::bench
