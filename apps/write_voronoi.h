/// @file
/// The files of `cdfmesh voronoi` and of the Voronoi cases, staged so that a failure leaves
/// none of them behind.
#pragma once

#include <optional>
#include <string>

#include "algorithms/voronoi_edges_3d.h"
#include "algorithms/voronoi_mesh.h"

namespace cdf::app {

/// Where to write; an empty path is not written.
struct VoronoiPaths {
  std::string edges, svg, vtu, stats;
  bool svg_quadtree = false;     ///< draw the leaves in the SVG
  std::optional<Box<2>> window;  ///< the part of the root the SVG shows (default: all)
};

/// @param input the sites and segments the mesh was made from (input indices)
void write_voronoi(const VoronoiMesh& mesh, const VoronoiInput& input, const VoronoiPaths& paths);

/// The 3D files: edges, tetrahedra VTU and stats (no picture).
void write_voronoi(const VoronoiEdges3d& mesh, std::span<const Vec<3>> sites,
                   const VoronoiPaths& paths);

/// The one-line summary both commands print.
std::string voronoi_summary(const VoronoiMesh& mesh);
std::string voronoi_summary(const VoronoiEdges3d& mesh);

}  // namespace cdf::app
