/// @file
/// The numbers a surface-oriented mesh is judged by (stats.json in the mesh directory).
#pragma once

#include <ostream>

#include "algorithms/surface_mesh.h"

namespace cdf {

/// Counts (surface points, objects, leaves, nodes, edges, polygons, maximum edges per polygon),
/// correspondences by kind with vanishing fronts, repairs by kind, quality (angles in degrees,
/// aspect ratios) and seconds per phase, as one JSON object.
void write_surface_stats(const SurfaceMesh& result, std::ostream& out);

}  // namespace cdf
