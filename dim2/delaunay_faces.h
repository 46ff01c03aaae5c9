/// @file
/// Triangles from the edges of a Delaunay graph (thesis 4.2, step 8): its bounded faces, traced
/// in exact angular order, are triangles or convex polygons of co-circular sites; those are split
/// by a fan, which gives one of their Delaunay triangulations.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/types.h"

namespace cdf {

struct Triangulated {
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< counter-clockwise
  std::vector<std::array<std::uint32_t, 2>> diagonals;  ///< fan edges added, i < j
};

/// @param edges the Delaunay graph of `points` (every pair sharing a Voronoi edge of positive
///        length), i < j; it is planar and connected
Triangulated delaunay_faces(std::span<const Vec<2>> points,
                            std::span<const std::array<std::uint32_t, 2>> edges);

}  // namespace cdf
