#include "dim2/ghost_points.h"

#include <algorithm>
#include <cmath>

#include "dim2/edge_grid.h"
#include "dim2/segment_conflict.h"

namespace cdf {
namespace {

/// The segments in a grid covering them and a margin of twice their mean length beyond, where
/// ghost rays reach.
EdgeGrid segment_grid(std::span<const Vec<2>> sites, std::span<const BoundarySegment> segments) {
  Box<2> box{sites[segments[0][0]], sites[segments[0][0]]};
  double mean_length = 0;
  for (const auto& s : segments) {
    for (const std::uint32_t v : s) box = {box.lo.cwiseMin(sites[v]), box.hi.cwiseMax(sites[v])};
    mean_length += (sites[s[1]] - sites[s[0]]).norm();
  }
  mean_length /= double(segments.size());
  const double margin = 2 * mean_length + (box.hi - box.lo).maxCoeff();
  box.lo -= Vec<2>::Constant(margin);
  box.hi += Vec<2>::Constant(margin);
  EdgeGrid grid(box, mean_length, segments.size());
  for (std::uint32_t k = 0; k < segments.size(); ++k)
    grid.insert(k, sites[segments[k][0]], sites[segments[k][1]]);
  return grid;
}

}  // namespace

std::vector<Vec<2>> ghost_points(std::span<const Vec<2>> sites,
                                 std::span<const BoundarySegment> segments) {
  std::vector<Vec<2>> ghosts;
  if (segments.empty()) return ghosts;
  EdgeGrid grid = segment_grid(sites, segments);
  for (std::uint32_t k = 0; k < segments.size(); ++k) {
    const Vec<2>& a = sites[segments[k][0]];
    const Vec<2>& b = sites[segments[k][1]];
    const Vec<2> mid = (a + b) / 2, d = b - a;
    const double length = d.norm();
    const Vec<2> normal = Vec<2>(d.y(), -d.x()) / length;  // to the right: into the hole
    const double depth = std::sqrt(3.0) / 2 * length;
    // Where the boundary across is nearer than twice that, the hole is thin: its own sites
    // block edges across it, and a ghost would sit inside the segments' circles.
    const bool thin = grid.any_near(mid, mid + 2 * depth * normal, [&](std::uint32_t f) {
      if (f == k) return false;
      const Vec<2>& c = sites[segments[f][0]];
      const Vec<2> e = sites[segments[f][1]] - c;
      const double den = normal.x() * e.y() - normal.y() * e.x();
      if (den == 0) return false;
      const Vec<2> w = c - mid;
      const double s = (w.x() * e.y() - w.y() * e.x()) / den;
      const double r = (w.x() * normal.y() - w.y() * normal.x()) / den;
      return s > 0 && s < 2 * depth && r >= 0 && r <= 1;
    });
    if (!thin) ghosts.push_back(mid + depth * normal);
  }
  return ghosts;
}

std::array<long, 2> first_conflicting_segments(std::span<const Vec<2>> sites,
                                               std::span<const BoundarySegment> segments) {
  if (segments.empty()) return {-1, -1};
  EdgeGrid grid = segment_grid(sites, segments);
  for (std::uint32_t k = 0; k < segments.size(); ++k) {
    const Vec<2>& a = sites[segments[k][0]];
    const Vec<2>& b = sites[segments[k][1]];
    long found = -1;
    grid.any_near(a, b, [&](std::uint32_t f) {
      if (f <= k || !segments_conflict(a, b, sites[segments[f][0]], sites[segments[f][1]]))
        return false;
      found = f;
      return true;
    });
    if (found >= 0) return {long(k), found};
  }
  return {-1, -1};
}

}  // namespace cdf
