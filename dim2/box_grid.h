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
#include "dim2/grid_cells.h"

namespace cdf {

class BoxGrid {
 public:
  /// @param bounds holds every point queried; about `expected` boxes of similar size
  BoxGrid(const Box<2>& bounds, std::size_t expected)
      : cells_(bounds, cell_side(bounds, expected)), lists_(cells_.size()) {}

  /// Registers the box in every cell it overlaps; ids inserted in increasing order are listed
  /// in that order.
  void insert(std::uint32_t id, const Box<2>& box) {
    const int x0 = cells_.of(box.lo.x(), 0), x1 = cells_.of(box.hi.x(), 0);
    const int y0 = cells_.of(box.lo.y(), 1), y1 = cells_.of(box.hi.y(), 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) lists_[cells_.index(x, y)].push_back(id);
  }

  /// The boxes of q's cell: a superset of the boxes holding q, if q lies in the bounds.
  std::span<const std::uint32_t> near(const Vec<2>& q) const { return lists_[cells_.index(q)]; }

 private:
  /// About one box per cell, at most 1024 cells along an axis.
  static double cell_side(const Box<2>& bounds, std::size_t expected) {
    const Vec<2> extent = (bounds.hi - bounds.lo).cwiseMax(0.0);
    return std::max(std::sqrt(extent.prod() / double(expected + 1)), extent.maxCoeff() / 1024);
  }

  GridCells cells_;
  std::vector<std::vector<std::uint32_t>> lists_;
};

}  // namespace cdf
