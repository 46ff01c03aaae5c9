/// @file
/// A uniform grid of boxes for point location: the boxes that may hold a point, without
/// testing every box.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "core/box.h"

namespace cdf {

class BoxGrid {
 public:
  /// @param bounds holds every point queried; about `expected` boxes of similar size
  BoxGrid(const Box<2>& bounds, std::size_t expected) : lo_(bounds.lo) {
    const Vec<2> extent = (bounds.hi - bounds.lo).cwiseMax(0.0);
    // At most 1024 cells along an axis; one cell if every point is the same.
    const double span = extent.maxCoeff();
    const double cell =
        span > 0 ? std::max(std::sqrt(extent.prod() / double(expected + 1)), span / 1024) : 1;
    inverse_ = 1 / cell;
    for (int i = 0; i < 2; ++i) cells_[i] = 1 + static_cast<int>(extent[i] * inverse_);
    lists_.resize(std::size_t(cells_[0]) * cells_[1]);
  }

  /// Registers the box in every cell it overlaps; ids inserted in increasing order are listed
  /// in that order.
  void insert(std::uint32_t id, const Box<2>& box) {
    const int x0 = cell_of(box.lo.x(), 0), x1 = cell_of(box.hi.x(), 0);
    const int y0 = cell_of(box.lo.y(), 1), y1 = cell_of(box.hi.y(), 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) lists_[std::size_t(y) * cells_[0] + x].push_back(id);
  }

  /// The boxes of q's cell: a superset of the boxes holding q, if q lies in the bounds.
  std::span<const std::uint32_t> near(const Vec<2>& q) const {
    return lists_[std::size_t(cell_of(q.y(), 1)) * cells_[0] + cell_of(q.x(), 0)];
  }

 private:
  int cell_of(double x, int axis) const {
    const int c = static_cast<int>((x - lo_[axis]) * inverse_);
    return std::clamp(c, 0, cells_[axis] - 1);
  }

  Vec<2> lo_;
  double inverse_;
  int cells_[2];
  std::vector<std::vector<std::uint32_t>> lists_;
};

}  // namespace cdf
