/// @file
/// Voronoi-dual meshing in 3D (thesis 6.2): the exact Delaunay edges of sites in space, from
/// the exact tetrahedralisation of the distinct sites inserted along the Morton curve.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/box.h"
#include "core/stopwatch.h"

namespace cdf {

struct VoronoiEdges3d {
  std::size_t site_count = 0;                            ///< distinct sites
  std::size_t duplicates = 0;                            ///< input sites merged into an earlier one
  std::vector<std::array<std::uint32_t, 2>> edges;       ///< input indices, i < j, sorted
  std::vector<std::array<std::uint32_t, 4>> tetrahedra;  ///< input indices, positively oriented
  PhaseSeconds seconds;
};

/// Co-spherical sites get the edges of one valid tetrahedralisation; duplicates are merged
/// (the first input index kept).
/// @param root when given, every site must lie in it (the 2D command's contract)
/// @throw InputError for fewer than 4 distinct sites, sites all on one plane, or a site
///        outside the root
VoronoiEdges3d voronoi_edges_3d(std::span<const Vec<3>> sites,
                                const std::optional<Cube<3>>& root = std::nullopt);

}  // namespace cdf
