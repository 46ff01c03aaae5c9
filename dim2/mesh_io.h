/// @file
/// Writers of a polygon mesh in the surface mesh directory's formats (DESIGN.md): nodes, edges
/// and polygons CSV, VTK XML unstructured grid, and Gmsh 4.1 ASCII.
#pragma once

#include <ostream>
#include <span>

#include "dim2/planar_subdivision.h"

namespace cdf {

/// `x,y,level`, one row per node, level -1 for merged-region nodes; %.17g.
void write_nodes_csv(const PolygonMesh& mesh, std::ostream& out);
/// `i,j`, node numbers from 0, i < j.
void write_edges_csv(const PolygonMesh& mesh, std::ostream& out);
/// `n,nodes`, rows `n,i1 i2 ... in`, counter-clockwise.
void write_polygons_csv(const PolygonMesh& mesh, std::ostream& out);
/// Polygons as VTK_POLYGON cells, with point data `level` and `wall_distance`.
/// @pre wall_distance has one value per node
void write_mesh_vtu(const PolygonMesh& mesh, std::span<const double> wall_distance,
                    std::ostream& out);
/// Gmsh 4.1 ASCII: triangles and quadrilaterals as they are, larger polygons split into
/// triangles by ear clipping (Gmsh has no general polygon), all in the physical surface
/// "domain"; the surface edges in the physical curve "surface" and the edges along the
/// outermost level in "outermost".
void write_mesh_msh(const PolygonMesh& mesh, std::ostream& out);

/// Triangles covering a simple counter-clockwise polygon, by ear clipping with exact
/// orientation tests; appended to `out` as node-number triples.
void triangulate_polygon(const PolygonMesh& mesh, std::size_t polygon,
                         std::vector<std::array<std::uint32_t, 3>>& out);

}  // namespace cdf
