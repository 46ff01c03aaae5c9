/// @file
/// A Delaunay triangulation of a few sites, exact: where the quadtree cannot shorten a leaf's
/// candidate list (co-circular sites, the deepest level) and outside the root, the Voronoi-dual
/// meshing cuts each pair's list of other sites to the two apexes of its triangles.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/types.h"

namespace cdf {

/// An edge of a Delaunay triangulation and the third vertices of the (one or two) triangles on
/// its sides; none on a collinear chain.
struct DelaunayEdge {
  PointId a, b;  ///< a < b
  std::array<PointId, 2> apex;
  int apexes;
};

/// The edges of a Delaunay triangulation of `subset` (indices into `sites`, all at distinct
/// positions), by incremental insertion (Bowyer and Watson, with a vertex at infinity) on exact
/// orientation and in-circle tests. Co-circular sites get some Delaunay triangulation; collinear
/// sites their chain. Sorted by (a, b).
std::vector<DelaunayEdge> delaunay_edges(std::span<const Vec<2>> sites,
                                         std::span<const PointId> subset);

}  // namespace cdf
