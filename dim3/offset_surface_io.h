/// @file
/// Writers of the 3D offset surfaces (DESIGN.md): nodes CSV `x,y,z,level`, and the nodes as a
/// VTK XML unstructured grid with point data `level` and `wall_distance`, each node a vertex cell
/// and each join a line cell.
#pragma once

#include <ostream>

#include "dim3/offset_surfaces.h"

namespace cdf {

void write_offset_nodes_csv(const OffsetSurfaces& s, std::ostream& out);

void write_offset_surfaces_vtu(const OffsetSurfaces& s, std::ostream& out);

}  // namespace cdf
