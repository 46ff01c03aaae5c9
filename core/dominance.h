/// @file
/// A cell's candidates cut to those that may be nearest somewhere in it: the points of the plane
/// (or space) nearer to s than to r form an open half-space, so when it holds every corner of
/// the box it holds the box, and r is nearest nowhere in it. The Voronoi-dual meshing refines
/// and decides on these shorter lists.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "core/box.h"
#include "core/point_set.h"

namespace cdf {

/// Cuts candidate lists with reusable scratch space, so that cutting allocates nothing once
/// warm.
template <int D>
class Undominated {
 public:
  /// Appends to `out` the candidates that no other candidate is certainly nearer to at every
  /// corner of `box` (certainly: by more than the rounding of the squared distances), nearest
  /// to the corners first. A superset of the points nearest somewhere in the box, if
  /// `candidates` is one.
  /// @param enough stop once this many are out (a count that answers "more than N?")
  void cut(const PointSet<D>& points, const Box<D>& box, std::span<const PointId> candidates,
           std::vector<PointId>& out,
           std::size_t enough = std::numeric_limits<std::size_t>::max()) {
    const std::size_t k = candidates.size();
    if (k < 2) {
      out.insert(out.end(), candidates.begin(), candidates.end());
      return;
    }
    rows_.resize(k * row);
    std::uint32_t best = 0;
    for (std::size_t i = 0; i < k; ++i) {
      double* r = &rows_[i * row];
      r[corners] = 0;
      for (int c = 0; c < corners; ++c) {
        Vec<D> corner;
        for (int a = 0; a < D; ++a) corner[a] = (c >> a) & 1 ? box.hi[a] : box.lo[a];
        r[corners] += r[c] = dist2<D>(points[candidates[i]], corner);
      }
      if (r[corners] < rows_[best * row + corners]) best = static_cast<std::uint32_t>(i);
    }
    // The candidate nearest the corners in sum dominates most of a list; the few it leaves are
    // tried in order of the sum, each against those kept before it: a dominator is nearer in
    // sum, and dominance is transitive (the margins adding up).
    order_.clear();
    for (std::uint32_t i = 0; i < k; ++i)
      if (i == best || !dominates(best, i)) order_.push_back(i);
    std::sort(order_.begin(), order_.end(), [&](std::uint32_t a, std::uint32_t b) {
      return rows_[a * row + corners] < rows_[b * row + corners];
    });
    kept_.clear();
    for (std::size_t i = 0; i < order_.size() && kept_.size() < enough; ++i) {
      const std::uint32_t r = order_[i];
      bool dominated = false;
      for (std::size_t j = 0; j < kept_.size() && !dominated; ++j)
        dominated = dominates(kept_[j], r);
      if (!dominated) kept_.push_back(r);
    }
    for (const std::uint32_t r : kept_) out.push_back(candidates[r]);
  }

 private:
  static constexpr int corners = 1 << D;
  static constexpr int row = corners + 1;  ///< the corner distances and their sum

  bool dominates(std::uint32_t s, std::uint32_t r) const {
    // Each squared distance is within (D + 2) units of rounding of its value: 8 units of the
    // sum of the two compared certifies the order for D <= 3.
    constexpr double margin = 8 * std::numeric_limits<double>::epsilon();
    for (int c = 0; c < corners; ++c) {
      const double ds = rows_[s * row + c], dr = rows_[r * row + c];
      if (!(dr - ds > margin * (dr + ds))) return false;
    }
    return true;
  }

  std::vector<double> rows_;
  std::vector<std::uint32_t> order_, kept_;
};

}  // namespace cdf
