/// @file
/// A cell's candidates cut to those that may be nearest somewhere in it: the points of the plane
/// (or space) nearer to s than to r form an open half-space, so when it holds every corner of
/// the box it holds the box, and r is nearest nowhere in it. The Voronoi-dual meshing refines
/// and decides on these shorter lists.
#pragma once

#include <limits>
#include <span>
#include <vector>

#include "core/box.h"
#include "core/point_set.h"

namespace cdf {

/// Appends to `out` the candidates that no other candidate is certainly nearer to at every
/// corner of `box` (certainly: by more than the rounding of the squared distances), in their
/// order. A superset of the points nearest somewhere in the box, if `candidates` is one.
/// @param corner_dist2 scratch space
/// @param enough       stop once this many are out (a count that answers "more than N?")
template <int D>
void undominated(const PointSet<D>& points, const Box<D>& box, std::span<const PointId> candidates,
                 std::vector<PointId>& out, std::vector<double>& corner_dist2,
                 std::size_t enough = std::numeric_limits<std::size_t>::max()) {
  constexpr int corners = 1 << D;
  const std::size_t k = candidates.size();
  if (k < 2) {
    out.insert(out.end(), candidates.begin(), candidates.end());
    return;
  }
  corner_dist2.resize(k * corners);
  std::size_t best = 0;
  double best_sum = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < k; ++i) {
    double sum = 0;
    for (int c = 0; c < corners; ++c) {
      Vec<D> corner;
      for (int a = 0; a < D; ++a) corner[a] = (c >> a) & 1 ? box.hi[a] : box.lo[a];
      sum += corner_dist2[i * corners + c] = dist2<D>(points[candidates[i]], corner);
    }
    if (sum < best_sum) best_sum = sum, best = i;
  }
  // Each squared distance is within (D + 2) units of rounding of its value: 8 units of the sum
  // of the two compared certifies the order for D <= 3.
  constexpr double margin = 8 * std::numeric_limits<double>::epsilon();
  auto dominates = [&](std::size_t s, std::size_t r) {
    for (int c = 0; c < corners; ++c) {
      const double ds = corner_dist2[s * corners + c], dr = corner_dist2[r * corners + c];
      if (!(dr - ds > margin * (dr + ds))) return false;
    }
    return true;
  };
  for (std::size_t r = 0, found = 0; r < k && found < enough; ++r) {
    // The candidate nearest the corners overall is tried first: it dominates most others.
    bool dominated = r != best && dominates(best, r);
    for (std::size_t s = 0; s < k && !dominated; ++s)
      dominated = s != r && s != best && dominates(s, r);
    if (!dominated) {
      out.push_back(candidates[r]);
      ++found;
    }
  }
}

}  // namespace cdf
