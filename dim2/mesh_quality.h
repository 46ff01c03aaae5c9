/// @file
/// Polygon quality as Verdict defines it for triangles and quadrilaterals, extended to n-gons:
/// interior angles, and the aspect ratio L_max * perimeter / (4 tan(pi / n) * area), which is 1
/// for a regular n-gon and Verdict's triangle and quadrilateral aspect ratio for n = 3 and 4.
#pragma once

#include <cstddef>

#include "dim2/planar_subdivision.h"

namespace cdf {

struct MeshQuality {
  double min_angle = 0;  ///< degrees, over every polygon's interior angles
  double max_angle = 0;
  double min_aspect_ratio = 0;
  double max_aspect_ratio = 0;
  std::size_t max_edges_per_polygon = 0;
};

/// @pre the mesh has at least one polygon, each counter-clockwise and of positive area
MeshQuality mesh_quality(const PolygonMesh& mesh);

/// The signed area of a polygon given by its node ring.
double polygon_area(const PolygonMesh& mesh, std::size_t polygon);

}  // namespace cdf
