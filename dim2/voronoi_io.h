/// @file
/// Writers of a Voronoi-dual mesh (DESIGN.md): the edges CSV, the triangles as a VTK XML
/// unstructured grid, and the thesis's picture of sites, ghost points, edges and quadtree.
#pragma once

#include <array>
#include <cstdint>
#include <ostream>
#include <span>
#include <vector>

#include "core/tree.h"
#include "dim2/ghost_points.h"

namespace cdf {

/// Triangles as VTK_TRIANGLE cells over every input site (duplicates stay, unused).
void write_triangles_vtu(std::span<const Vec<2>> sites,
                         std::span<const std::array<std::uint32_t, 3>> triangles,
                         std::ostream& out);

/// What the picture shows: the sites and edges by input index, the hole boundaries, ghosts.
struct VoronoiPicture {
  std::span<const Vec<2>> sites;
  std::span<const Vec<2>> ghosts;
  std::span<const std::array<std::uint32_t, 2>> edges;
  std::span<const BoundarySegment> boundary;
  const Tree<2>* quadtree = nullptr;  ///< leaves drawn when given
};

/// Standalone SVG of `view` (the root, or a close view), 800 px on its longer side, y up: quadtree
/// red, edges blue, hole boundaries green, sites black, ghost points grey.
void write_voronoi_svg(const VoronoiPicture& picture, const Box<2>& view, std::ostream& out);

}  // namespace cdf
