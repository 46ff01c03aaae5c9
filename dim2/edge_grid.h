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
    const Vec<2> extent = (bounds.hi - bounds.lo).cwiseMax(1e-300);
    // Cells about as long as a typical edge, but never more than a few per expected edge.
    double cell = std::max(typical_length, std::sqrt(extent.prod() / (4.0 * (expected + 1))));
    cell = std::max(cell, extent.maxCoeff() / 4096);
    inverse_ = 1 / cell;
    for (int i = 0; i < 2; ++i) cells_[i] = 1 + static_cast<int>(extent[i] * inverse_);
    lists_.resize(std::size_t(cells_[0]) * cells_[1]);
  }

  void insert(std::uint32_t id, const Vec<2>& a, const Vec<2>& b) {
    visit_cells(a, b, [&](std::vector<std::uint32_t>& l) { l.push_back(id); });
  }

  /// Calls fn(id) once for every segment inserted into a cell the box of [a, b] meets.
  template <class Fn>
  void for_each_near(const Vec<2>& a, const Vec<2>& b, Fn&& fn) {
    ++visit_;
    visit_cells(a, b, [&](std::vector<std::uint32_t>& l) {
      for (const std::uint32_t id : l) {
        if (id >= stamp_.size()) stamp_.resize(id + 1, 0);
        if (stamp_[id] == visit_) continue;
        stamp_[id] = visit_;
        fn(id);
      }
    });
  }

 private:
  int cell_of(double x, int axis) const {
    const int c = static_cast<int>((x - lo_[axis]) * inverse_);
    return std::clamp(c, 0, cells_[axis] - 1);
  }
  template <class Fn>
  void visit_cells(const Vec<2>& a, const Vec<2>& b, Fn&& fn) {
    const int x0 = cell_of(std::min(a.x(), b.x()), 0), x1 = cell_of(std::max(a.x(), b.x()), 0);
    const int y0 = cell_of(std::min(a.y(), b.y()), 1), y1 = cell_of(std::max(a.y(), b.y()), 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) fn(lists_[std::size_t(y) * cells_[0] + x]);
  }

  Vec<2> lo_;
  double inverse_;
  int cells_[2];
  std::vector<std::vector<std::uint32_t>> lists_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t visit_ = 0;
};

}  // namespace cdf
