/// @file
/// The square cells of a uniform grid over a box, numbered row by row: the geometry that
/// EdgeGrid, PointGrid and the crossing test share.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "core/box.h"

namespace cdf {

class GridCells {
 public:
  /// Cells of the given side over `bounds`; one cell of side 1 if the side is not positive
  /// (every point the same).
  GridCells(const Box<2>& bounds, double side) : lo_(bounds.lo) {
    inverse_ = side > 0 ? 1 / side : 1;
    side_ = 1 / inverse_;
    pad_ = 1e-9 * side_;
    const Vec<2> extent = (bounds.hi - bounds.lo).cwiseMax(0.0);
    for (int i = 0; i < 2; ++i)
      count_[i] = 1 + static_cast<int>(std::min(extent[i] * inverse_, 1e9));
  }

  /// The column (axis 0) or row (axis 1) holding coordinate x, clamped to the grid.
  int of(double x, int axis) const {
    const int c = static_cast<int>(std::clamp((x - lo_[axis]) * inverse_, -1.0, 1e9));
    return std::clamp(c, 0, count_[axis] - 1);
  }
  std::size_t index(int column, int row) const { return std::size_t(row) * count_[0] + column; }
  std::size_t index(const Vec<2>& p) const { return index(of(p.x(), 0), of(p.y(), 1)); }
  std::size_t size() const { return std::size_t(count_[0]) * count_[1]; }
  int count(int axis) const { return count_[axis]; }
  double side() const { return side_; }
  /// Where column or row c begins along the axis.
  double start(int c, int axis) const { return lo_[axis] + c / inverse_; }

  /// Visits the cells the segment [a, b] passes through: column by column, the rows its
  /// y-range within the column covers, padded so that rounding cannot lose a cell two segments
  /// share. Stops, and returns true, once fn(cell) returns true.
  template <class Fn>
  bool visit_segment(const Vec<2>& a, const Vec<2>& b, Fn&& fn) const {
    const Vec<2>& p = a.x() <= b.x() ? a : b;
    const Vec<2>& q = a.x() <= b.x() ? b : a;
    const int first = of(p.x(), 0), last = of(q.x(), 0);
    // Within one column (most short segments) its y-range is its ends': no slope to find.
    if (first == last) return visit_rows(first, std::min(p.y(), q.y()), std::max(p.y(), q.y()), fn);
    // A column's right edge is the next one's left: one division per column, not two.
    const double slope = slope_of(p, q);
    double left = std::max(p.x(), start(first, 0));
    for (int x = first; x <= last; ++x) {
      const double next = start(x + 1, 0);
      const auto [ya, yb] = ys_within(p, q, slope, left, std::min(q.x(), next));
      if (visit_rows(x, std::min(ya, yb), std::max(ya, yb), fn)) return true;
      left = std::max(p.x(), next);
    }
    return false;
  }

  /// Visits the cells the triangle abc overlaps: column by column, the rows between the lowest
  /// and the highest point of its edges within the column, padded as for a segment.
  template <class Fn>
  bool visit_triangle(const Vec<2>& a, const Vec<2>& b, const Vec<2>& c, Fn&& fn) const {
    const double x_lo = std::min({a.x(), b.x(), c.x()}), x_hi = std::max({a.x(), b.x(), c.x()});
    const std::array<std::array<const Vec<2>*, 2>, 3> edges{{{&a, &b}, {&b, &c}, {&c, &a}}};
    for (int x = of(x_lo, 0); x <= of(x_hi, 0); ++x) {
      const double left = std::max(x_lo, start(x, 0)), right = std::min(x_hi, start(x + 1, 0));
      double y_lo = HUGE_VAL, y_hi = -HUGE_VAL;
      for (auto [p, q] : edges) {
        if (p->x() > q->x()) std::swap(p, q);
        const double l = std::max(left, p->x()), r = std::min(right, q->x());
        if (l > r) continue;
        const auto [ya, yb] = ys_within(*p, *q, slope_of(*p, *q), l, r);
        y_lo = std::min({y_lo, ya, yb});
        y_hi = std::max({y_hi, ya, yb});
      }
      if (visit_rows(x, y_lo, y_hi, fn)) return true;
    }
    return false;
  }

 private:
  /// The slope of segment pq, p.x <= q.x; zero if it is vertical.
  static double slope_of(const Vec<2>& p, const Vec<2>& q) {
    const double dx = q.x() - p.x();
    return dx > 0 ? (q.y() - p.y()) / dx : 0;
  }
  /// The y of segment pq (p.x <= q.x) of that slope at l and at r, p.x <= l <= r <= q.x: exact at
  /// its ends.
  static std::array<double, 2> ys_within(const Vec<2>& p, const Vec<2>& q, double slope, double l,
                                         double r) {
    const auto inside = [&](double x) { return p.y() + slope * (x - p.x()); };
    return {l == p.x() ? p.y() : inside(l), r == q.x() ? q.y() : inside(r)};
  }
  /// Calls fn on the cells of column x from row y_lo to y_hi, widened by a rounding's worth.
  template <class Fn>
  bool visit_rows(int x, double y_lo, double y_hi, Fn& fn) const {
    // Bounds and stride taken first: fn may write anywhere, so the compiler would read the
    // grid again for every cell.
    const int first = of(y_lo - pad_, 1), last = of(y_hi + pad_, 1);
    const std::size_t stride = std::size_t(count_[0]);
    std::size_t cell = index(x, first);
    for (int y = first; y <= last; ++y, cell += stride)
      if (fn(cell)) return true;
    return false;
  }

  Vec<2> lo_;
  double inverse_;
  // Both follow from inverse_; kept so that the visits and the point grid's queries divide less.
  double side_;
  double pad_;  ///< how far a segment's rows are widened: a rounding's worth
  int count_[2];
};

}  // namespace cdf
