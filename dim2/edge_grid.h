/// @file
/// A uniform grid of segments for finding the edges near a segment: the candidates an exact
/// crossing test then decides.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/box.h"
#include "dim2/grid_cells.h"

namespace cdf {

class EdgeGrid {
 public:
  /// @param bounds holds every segment inserted or queried; about `expected` segments
  EdgeGrid(const Box<2>& bounds, double typical_length, std::size_t expected)
      : cells_(bounds, cell_side(bounds, typical_length, expected)), lists_(cells_.size()) {}

  void insert(std::uint32_t id, const Vec<2>& a, const Vec<2>& b) {
    const auto entry = static_cast<std::uint32_t>(ids_.size());
    ids_.push_back(id);
    stamp_.push_back(0);
    cells_.visit_segment(a, b, [&](std::size_t cell) {
      lists_[cell].push_back(entry);
      return false;
    });
  }

  /// Whether pred(id) holds for a segment inserted into a cell the segment [a, b] passes
  /// through; each is tested once, and the walk stops at the first that holds.
  template <class Pred>
  bool any_near(const Vec<2>& a, const Vec<2>& b, Pred&& pred) {
    ++visit_;
    return cells_.visit_segment(a, b, [&](std::size_t cell) {
      for (const std::uint32_t entry : lists_[cell]) {
        if (stamp_[entry] == visit_) continue;
        stamp_[entry] = visit_;
        if (pred(ids_[entry])) return true;
      }
      return false;
    });
  }

  /// Cells about as long as a typical edge, but never more than a few per expected edge, nor
  /// more than 4096 along an axis.
  static double cell_side(const Box<2>& bounds, double typical_length, std::size_t expected) {
    const Vec<2> extent = (bounds.hi - bounds.lo).cwiseMax(0.0);
    const double side = std::max(typical_length, std::sqrt(extent.prod() / (4.0 * (expected + 1))));
    return std::max(side, extent.maxCoeff() / 4096);
  }

 private:
  GridCells cells_;
  std::vector<std::vector<std::uint32_t>> lists_;  ///< per cell, entries
  /// Per entry (one per insert), the id and the last any_near that tested it: stamps sized to
  /// the grid's own entries, not to the largest id, so a small grid costs little.
  std::vector<std::uint32_t> ids_, stamp_;
  std::uint32_t visit_ = 0;
};

}  // namespace cdf
