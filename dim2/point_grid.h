/// @file
/// A uniform grid of points for nearest-neighbour queries: the k points nearest a query point,
/// found by searching square rings of cells outward until no unvisited cell can hold a nearer
/// point.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <span>
#include <utility>
#include <vector>

#include "core/box.h"
#include "dim2/grid_cells.h"

namespace cdf {

class PointGrid {
 public:
  using Hit = std::pair<double, std::uint32_t>;  ///< (squared distance, id)

  /// Indexes the points xy[id] for id in `ids`.
  PointGrid(std::span<const Vec<2>> xy, std::span<const std::uint32_t> ids)
      : xy_(xy), cells_(cells_for(xy, ids)) {
    index(ids);
  }

  /// Adds the point xy[id] to its cell; once as many were added as were indexed, the cells are
  /// built again for all of them, so that a grid grown from a few points is not one of a few
  /// huge cells (amortised constant time).
  void insert(std::uint32_t id) {
    if (added_.size() >= ids_.size()) {
      std::vector<std::uint32_t> all = ids_;
      for (const Added& a : added_) all.push_back(a.id);
      all.push_back(id);
      cells_ = cells_for(xy_, all);
      index(all);
      return;
    }
    const std::size_t cell = cells_.index(xy_[id]);
    held_ = {held_.lo.cwiseMin(xy_[id]), held_.hi.cwiseMax(xy_[id])};
    added_.push_back({id, head_[cell]});
    head_[cell] = static_cast<std::uint32_t>(added_.size() - 1);
  }

  /// The k points nearest q among those whose id `keep` accepts and whose squared distance is
  /// at most `within2` (all of them if fewer), ordered by (squared distance, id).
  template <class Keep>
  void nearest(const Vec<2>& q, std::size_t k, std::vector<Hit>& hits, Keep&& keep,
               double within2 = HUGE_VAL) const {
    hits.clear();
    const auto consider = [&](std::uint32_t id) {
      const double d2 = dist2<2>(q, xy_[id]);
      if (d2 <= within2 && keep(id)) hits.emplace_back(d2, id);
    };
    search_rings(q, consider, [&](double reach) {
      if (reach * reach > within2) return true;  // no cell left holds a point that near
      if (hits.size() < k) return false;
      std::nth_element(hits.begin(), hits.begin() + long(k - 1), hits.end());
      hits.resize(k);
      return hits.back().first < reach * reach;
    });
    if (hits.size() > k) {
      std::nth_element(hits.begin(), hits.begin() + long(k - 1), hits.end());
      hits.resize(k);
    }
    std::sort(hits.begin(), hits.end());
  }

  /// The point nearest q, lowest id among ties, as (squared distance, id); (HUGE_VAL, none)
  /// for an empty grid. Without the k-list's bookkeeping: one comparison per point.
  [[gnu::always_inline]] Hit nearest(const Vec<2>& q) const {
    // (squared distance, id) as one integer: a squared distance is never negative, so its bits
    // order as it does, and comparing integers compiles to a select, where comparing the pair
    // would be an unpredictable branch (a GNU extension; Debian's compilers have it).
    __extension__ using Key = unsigned __int128;
    const auto key = [](double d2, std::uint32_t id) {
      return Key{std::bit_cast<std::uint64_t>(d2)} << 32 | id;
    };
    Key best = key(HUGE_VAL, none);
    const auto consider = [&](std::uint32_t id) {
      const Key k = key(dist2<2>(q, xy_[id]), id);
      best = k < best ? k : best;
    };
    const auto best_d2 = [&] { return std::bit_cast<double>(std::uint64_t(best >> 32)); };
    search_rings(q, consider, [&](double reach) { return best_d2() < reach * reach; });
    return {best_d2(), std::uint32_t(best)};
  }

  /// Calls fn(id) for the points of the cells the box overlaps: every point in the box, and
  /// some near it.
  template <class Fn>
  void for_each_near(const Box<2>& box, Fn&& fn) const {
    const int x0 = cells_.of(box.lo.x(), 0), x1 = cells_.of(box.hi.x(), 0);
    for (int y = cells_.of(box.lo.y(), 1); y <= cells_.of(box.hi.y(), 1); ++y)
      visit_row(x0, x1, y, fn);
  }

  static constexpr std::uint32_t none = UINT32_MAX;

 private:
  void index(std::span<const std::uint32_t> ids) {
    begin_.assign(cells_.size() + 1, 0);
    for (const std::uint32_t id : ids) ++begin_[cells_.index(xy_[id]) + 1];
    std::partial_sum(begin_.begin(), begin_.end(), begin_.begin());
    std::vector<std::uint32_t> sorted(ids.size());
    std::vector<std::uint32_t> fill(begin_.begin(), begin_.end() - 1);
    for (const std::uint32_t id : ids) sorted[fill[cells_.index(xy_[id])]++] = id;
    ids_ = std::move(sorted);
    const int rows = cells_.count(1);
    column_begin_.assign(std::size_t(cells_.count(0)) * (rows + 1), 0);
    for (int x = 0; x < cells_.count(0); ++x) {
      for (int y = 0; y < rows; ++y) {
        const std::size_t cell = cells_.index(x, y), at = std::size_t(x) * (rows + 1) + y;
        column_begin_[at + 1] = column_begin_[at] + (begin_[cell + 1] - begin_[cell]);
      }
    }
    head_.assign(cells_.size(), none);
    added_.clear();
    held_ = ids.empty() ? Box<2>{Vec<2>::Zero(), Vec<2>::Zero()} : Box<2>::around(xy_, ids);
  }

  /// About one point per cell, at most 1024 cells along an axis.
  static GridCells cells_for(std::span<const Vec<2>> xy, std::span<const std::uint32_t> ids) {
    if (ids.empty()) return {{Vec<2>::Zero(), Vec<2>::Ones()}, 1};
    const Box<2> b = Box<2>::around(xy, ids);
    const Vec<2> extent = b.hi - b.lo;
    return {b,
            std::max(std::sqrt(extent.prod() / double(ids.size() + 1)), extent.maxCoeff() / 1024)};
  }
  /// Calls fn(id) for the points of cells x0 to x1 of row y: their indexed points are
  /// contiguous, so one loop reads them (a loop per cell would end unpredictably in each).
  template <class Fn>
  void visit_row(int x0, int x1, int y, Fn& fn) const {
    const std::size_t first = cells_.index(x0, y), last = cells_.index(x1, y);
    for (std::uint32_t i = begin_[first]; i < begin_[last + 1]; ++i) fn(ids_[i]);
    if (added_.empty()) return;
    for (std::size_t cell = first; cell <= last; ++cell)
      for (std::uint32_t a = head_[cell]; a != none; a = added_[a].next) fn(added_[a].id);
  }
  /// The same for the cells of column x from row y0 to y1, none if y0 > y1. An empty run is
  /// skipped at once: the sides of the rings about a query far from the points (inside a ring of
  /// them, say) are empty for most of the search.
  template <class Fn>
  void visit_column(int x, int y0, int y1, Fn& fn) const {
    if (y0 > y1) return;
    const std::size_t at = std::size_t(x) * (cells_.count(1) + 1);
    if (added_.empty() && column_begin_[at + y1 + 1] == column_begin_[at + y0]) return;
    for (int y = y0; y <= y1; ++y) visit_row(x, x, y, fn);
  }
  /// Calls consider(id) for the points of square rings of cells about q's, ring 0 first, until
  /// enough(reach) holds for the distance `reach` below which every point has been considered.
  /// Forced inline, as nearest() is: GCC stopped inlining them once the bound for far queries
  /// was added, and the calls cost the correspondence search 4% more instructions.
  template <class Consider, class Enough>
  [[gnu::always_inline]] void search_rings(const Vec<2>& q, Consider& consider,
                                           Enough&& enough) const {
    const int cx = cells_.of(q.x(), 0), cy = cells_.of(q.y(), 1);
    const int columns = cells_.count(0), rows = cells_.count(1);
    for (int r = 0;; ++r) {
      // Ring r: its bottom and top rows whole, between them its two end columns.
      const int x0 = std::max(0, cx - r), x1 = std::min(columns - 1, cx + r);
      if (cy - r >= 0) visit_row(x0, x1, cy - r, consider);
      if (r > 0 && cy + r < rows) visit_row(x0, x1, cy + r, consider);
      const int y0 = std::max(0, cy - r + 1), y1 = std::min(rows - 1, cy + r - 1);
      if (cx - r >= 0) visit_column(cx - r, y0, y1, consider);
      if (r > 0 && cx + r < columns) visit_column(cx + r, y0, y1, consider);
      // Most searches end within a few rings, where the bound of the block's sides will do.
      const double reach = r < few_rings ? unvisited_distance(q, cx, cy, r)
                                         : unvisited_distance_from_afar(q, cx, cy, r);
      if (enough(reach) || reach == HUGE_VAL) return;
    }
  }
  /// A lower bound of q's distance to every point outside the (2r + 1)^2 block about (cx, cy),
  /// less a margin for the rounding of GridCells::of; HUGE_VAL once the block covers the grid:
  /// such a point lies beyond one of the block's sides.
  double unvisited_distance(const Vec<2>& q, int cx, int cy, int r) const {
    double reach = HUGE_VAL;
    const int c[2] = {cx, cy};
    for (int i = 0; i < 2; ++i) {
      if (c[i] - r > 0) reach = std::min(reach, q[i] - cells_.start(c[i] - r, i));
      if (c[i] + r < cells_.count(i) - 1)
        reach = std::min(reach, cells_.start(c[i] + r + 1, i) - q[i]);
    }
    return reach == HUGE_VAL ? reach : std::max(0.0, reach - 1e-6 * cells_.side());
  }
  /// The same, no smaller, for q far outside the points (a query far from a level's nodes),
  /// where the sides' distance stays small while every cell is searched: the point also lies in
  /// the box of the points held, so q's distance from that box along the other axis adds.
  /// Out of line: only long searches reach it.
  [[gnu::noinline]] double unvisited_distance_from_afar(const Vec<2>& q, int cx, int cy,
                                                        int r) const {
    const Vec<2> outside = (held_.lo - q).cwiseMax(q - held_.hi).cwiseMax(0.0);
    const int c[2] = {cx, cy};
    double reach2 = HUGE_VAL;
    for (int i = 0; i < 2; ++i) {
      const double across = outside[1 - i] * outside[1 - i];
      const auto beyond = [&](double d) {
        const double t = std::max({d, outside[i], 0.0});
        reach2 = std::min(reach2, t * t + across);
      };
      if (c[i] - r > 0) beyond(q[i] - cells_.start(c[i] - r, i));
      if (c[i] + r < cells_.count(i) - 1) beyond(cells_.start(c[i] + r + 1, i) - q[i]);
    }
    return reach2 == HUGE_VAL ? reach2 : std::max(0.0, std::sqrt(reach2) - 1e-6 * cells_.side());
  }

  /// Rings searched with the sides' bound before the one that adds the points' box.
  static constexpr int few_rings = 4;

  struct Added {
    std::uint32_t id, next;  ///< the point, and the one added before it to its cell
  };

  std::span<const Vec<2>> xy_;
  GridCells cells_;
  std::vector<std::uint32_t> begin_, ids_;
  /// Per column x, from x * (rows + 1): how many indexed points lie in its rows below y.
  std::vector<std::uint32_t> column_begin_;
  std::vector<std::uint32_t> head_;  ///< per cell, the last point added to it since indexing
  std::vector<Added> added_;
  Box<2> held_;  ///< the box of every point held, indexed or added
};

}  // namespace cdf
