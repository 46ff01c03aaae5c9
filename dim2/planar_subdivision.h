/// @file
/// Edges to polygons (thesis 3.6, step 10 of 4.1), made a valid planar subdivision: where the
/// thesis's rules leave crossing edges, hanging edges, non-simple faces or faces with holes, the
/// graph is repaired before faces are traced, and every repair is counted.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "dim2/mesh_graph.h"

namespace cdf {

struct Repairs {
  std::size_t coincident = 0;  ///< nodes merged into another at the same coordinates
  std::size_t crossing = 0;    ///< edges left out for crossing or overlapping a stronger one
  std::size_t hanging = 0;     ///< edges removed that bounded no face (a free end)
  std::size_t bridge = 0;      ///< edges removed with the same face on both sides
  std::size_t pinch = 0;       ///< edges removed where a face met itself at a node
  std::size_t sliver = 0;      ///< edges removed where a face's corner was a rounding wide
  std::size_t hole = 0;        ///< edges added to join a nested component to the face around it
  std::size_t island = 0;      ///< edges removed with a nested component no edge could join
                               ///< (or after 16 joining passes without progress)
  std::size_t isolated = 0;    ///< nodes dropped for having no edge left

  std::size_t total() const {
    return coincident + crossing + hanging + bridge + pinch + sliver + hole + island + isolated;
  }
};

/// A valid planar subdivision: no two edges cross or overlap, no node lies on an edge it does not
/// end, every bounded face is a simple counter-clockwise polygon of positive area without holes,
/// and every edge bounds one or two of them.
struct PolygonMesh {
  std::vector<Vec<2>> nodes;
  std::vector<int> levels;
  std::vector<MeshEdge> edges;               ///< a < b, no duplicates
  std::vector<std::uint32_t> polygon_begin;  ///< polygon p is polygon_nodes[begin[p], begin[p+1])
  std::vector<std::uint32_t> polygon_nodes;  ///< counter-clockwise
  Repairs repairs;

  std::size_t polygon_count() const { return polygon_begin.size() - 1; }
};

/// Repairs the graph and traces its bounded faces. Where edges conflict, the kind that comes
/// first in EdgeKind wins, then the shorter edge. Exact predicates decide every crossing and
/// every angular order.
PolygonMesh planar_subdivision(const MeshGraph& graph);

/// The signed area of the polygon through xy[ring[0]], xy[ring[1]], ..., computed relative to
/// its first node so that coordinates far from the origin do not cancel.
double ring_area(const std::vector<Vec<2>>& xy, std::span<const std::uint32_t> ring);

/// The exact contribution of the directed segment a -> b to the winding number about q: +1 where
/// it crosses the horizontal line through q upwards with q on its left, -1 downwards with q on
/// its right, else 0. Summed over a closed curve that q is not on, the winding number.
int winding(const Vec<2>& a, const Vec<2>& b, const Vec<2>& q);

}  // namespace cdf
