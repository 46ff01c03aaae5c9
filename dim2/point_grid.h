/// @file
/// A uniform grid of points for nearest-neighbour queries: the k points nearest a query point,
/// found by searching square rings of cells outward until no unvisited cell can hold a nearer
/// point.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <span>
#include <utility>
#include <vector>

#include "core/box.h"

namespace cdf {

class PointGrid {
 public:
  using Hit = std::pair<double, std::uint32_t>;  ///< (squared distance, id)

  /// Indexes the points xy[id] for id in `ids`.
  PointGrid(std::span<const Vec<2>> xy, std::span<const std::uint32_t> ids) : xy_(xy) {
    Box<2> b{Vec<2>::Constant(HUGE_VAL), Vec<2>::Constant(-HUGE_VAL)};
    for (const std::uint32_t id : ids) {
      b.lo = b.lo.cwiseMin(xy[id]);
      b.hi = b.hi.cwiseMax(xy[id]);
    }
    if (ids.empty()) b = {Vec<2>::Zero(), Vec<2>::Ones()};
    lo_ = b.lo;
    const Vec<2> extent = b.hi - b.lo;
    // At most 1024 cells along an axis; one cell if every point is the same.
    const double span = extent.maxCoeff();
    cell_ = span > 0 ? std::max(std::sqrt(extent.prod() / double(ids.size() + 1)), span / 1024) : 1;
    for (int i = 0; i < 2; ++i) cells_[i] = 1 + static_cast<int>(extent[i] / cell_);
    begin_.assign(std::size_t(cells_[0]) * cells_[1] + 1, 0);
    for (const std::uint32_t id : ids) ++begin_[cell_index(xy[id]) + 1];
    std::partial_sum(begin_.begin(), begin_.end(), begin_.begin());
    ids_.resize(ids.size());
    std::vector<std::uint32_t> fill(begin_.begin(), begin_.end() - 1);
    for (const std::uint32_t id : ids) ids_[fill[cell_index(xy[id])]++] = id;
  }

  /// The k points nearest q among those whose id `keep` accepts (all of them if fewer),
  /// ordered by (squared distance, id).
  template <class Keep>
  void nearest(const Vec<2>& q, std::size_t k, std::vector<Hit>& hits, Keep&& keep) const {
    hits.clear();
    const int cx = cell_of(q.x(), 0), cy = cell_of(q.y(), 1);
    for (int r = 0;; ++r) {
      // Ring r: its top and bottom rows whole, between them its two end cells.
      for (int y = std::max(0, cy - r); y <= std::min(cells_[1] - 1, cy + r); ++y) {
        const std::size_t row = std::size_t(y) * cells_[0];
        if (y == cy - r || y == cy + r) {
          for (int x = std::max(0, cx - r); x <= std::min(cells_[0] - 1, cx + r); ++x)
            collect(q, row + x, hits, keep);
        } else {
          if (cx - r >= 0) collect(q, row + (cx - r), hits, keep);
          if (cx + r < cells_[0]) collect(q, row + (cx + r), hits, keep);
        }
      }
      const double reach = unvisited_distance(q, cx, cy, r);
      if (hits.size() >= k) {
        std::nth_element(hits.begin(), hits.begin() + long(k - 1), hits.end());
        hits.resize(k);
        if (hits.back().first < reach * reach) break;
      }
      if (reach == HUGE_VAL) break;
    }
    std::sort(hits.begin(), hits.end());
  }

 private:
  int cell_of(double x, int axis) const {
    const int c = static_cast<int>(std::min((x - lo_[axis]) / cell_, 1e9));
    return std::clamp(c, 0, cells_[axis] - 1);
  }
  std::size_t cell_index(const Vec<2>& p) const {
    return std::size_t(cell_of(p.y(), 1)) * cells_[0] + cell_of(p.x(), 0);
  }
  template <class Keep>
  void collect(const Vec<2>& q, std::size_t cell, std::vector<Hit>& hits, Keep& keep) const {
    for (std::uint32_t i = begin_[cell]; i < begin_[cell + 1]; ++i)
      if (keep(ids_[i])) hits.emplace_back(dist2<2>(q, xy_[ids_[i]]), ids_[i]);
  }
  /// A lower bound of q's distance to every cell outside the (2r + 1)^2 block about (cx, cy),
  /// less a margin for the rounding of cell_of; HUGE_VAL once the block covers the grid.
  double unvisited_distance(const Vec<2>& q, int cx, int cy, int r) const {
    double reach = HUGE_VAL;
    const int c[2] = {cx, cy};
    for (int i = 0; i < 2; ++i) {
      if (c[i] - r > 0) reach = std::min(reach, q[i] - (lo_[i] + (c[i] - r) * cell_));
      if (c[i] + r < cells_[i] - 1) reach = std::min(reach, lo_[i] + (c[i] + r + 1) * cell_ - q[i]);
    }
    return reach == HUGE_VAL ? reach : std::max(0.0, reach - 1e-6 * cell_);
  }

  std::span<const Vec<2>> xy_;
  Vec<2> lo_;
  double cell_;
  int cells_[2];
  std::vector<std::uint32_t> begin_, ids_;
};

}  // namespace cdf
