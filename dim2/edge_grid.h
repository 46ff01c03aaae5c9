/// @file
/// A uniform grid of segments for finding the edges near a segment: the candidates an exact
/// crossing test then decides.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/box.h"

namespace cdf {

class EdgeGrid {
 public:
  /// @param bounds holds every segment inserted or queried; about `expected` segments
  EdgeGrid(const Box<2>& bounds, double typical_length, std::size_t expected) : lo_(bounds.lo) {
    const Vec<2> extent = (bounds.hi - bounds.lo).cwiseMax(0.0);
    // Cells about as long as a typical edge, but never more than a few per expected edge, nor
    // more than 4096 along an axis; one cell if every end is the same point.
    double cell = std::max(typical_length, std::sqrt(extent.prod() / (4.0 * (expected + 1))));
    cell = std::max(cell, extent.maxCoeff() / 4096);
    if (!(cell > 0)) cell = 1;
    inverse_ = 1 / cell;
    for (int i = 0; i < 2; ++i) cells_[i] = 1 + static_cast<int>(extent[i] * inverse_);
    lists_.resize(std::size_t(cells_[0]) * cells_[1]);
  }

  void insert(std::uint32_t id, const Vec<2>& a, const Vec<2>& b) {
    visit_cells(a, b, [&](std::size_t cell) {
      lists_[cell].push_back(id);
      return false;
    });
  }

  std::size_t cell_count() const { return lists_.size(); }

  /// Calls fn(cell) for every cell number the segment [a, b] passes through.
  template <class Fn>
  void for_each_cell(const Vec<2>& a, const Vec<2>& b, Fn&& fn) const {
    visit_cells(a, b, [&](std::size_t cell) {
      fn(cell);
      return false;
    });
  }

  /// Whether pred(id) holds for a segment inserted into a cell the segment [a, b] passes
  /// through; each is tested once, and the walk stops at the first that holds.
  template <class Pred>
  bool any_near(const Vec<2>& a, const Vec<2>& b, Pred&& pred) {
    ++visit_;
    return visit_cells(a, b, [&](std::size_t cell) {
      for (const std::uint32_t id : lists_[cell]) {
        if (id >= stamp_.size()) stamp_.resize(id + 1, 0);
        if (stamp_[id] == visit_) continue;
        stamp_[id] = visit_;
        if (pred(id)) return true;
      }
      return false;
    });
  }

 private:
  int cell_of(double x, int axis) const {
    const int c = static_cast<int>((x - lo_[axis]) * inverse_);
    return std::clamp(c, 0, cells_[axis] - 1);
  }
  /// Visits the cells the segment passes through: column by column, the rows its y-range
  /// within the column covers, padded so that rounding cannot lose a cell two segments share.
  /// Stops, and returns true, once fn(cell) returns true.
  template <class Fn>
  bool visit_cells(const Vec<2>& a, const Vec<2>& b, Fn&& fn) const {
    const Vec<2>& p = a.x() <= b.x() ? a : b;
    const Vec<2>& q = a.x() <= b.x() ? b : a;
    const int x0 = cell_of(p.x(), 0), x1 = cell_of(q.x(), 0);
    const double dx = q.x() - p.x(), slope = dx > 0 ? (q.y() - p.y()) / dx : 0;
    const double pad = 1e-9 / inverse_;
    for (int x = x0; x <= x1; ++x) {
      double ya = p.y(), yb = q.y();
      if (x0 != x1) {
        const double left = std::max(p.x(), lo_.x() + x / inverse_);
        const double right = std::min(q.x(), lo_.x() + (x + 1) / inverse_);
        ya = p.y() + slope * (left - p.x());
        yb = p.y() + slope * (right - p.x());
      }
      const int y0 = cell_of(std::min(ya, yb) - pad, 1), y1 = cell_of(std::max(ya, yb) + pad, 1);
      for (int y = y0; y <= y1; ++y)
        if (fn(std::size_t(y) * cells_[0] + x)) return true;
    }
    return false;
  }

  Vec<2> lo_;
  double inverse_;
  int cells_[2];
  std::vector<std::vector<std::uint32_t>> lists_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t visit_ = 0;
};

}  // namespace cdf
