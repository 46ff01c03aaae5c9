/// @file
/// Writing a surface mesh directory (DESIGN.md) through one staged commit.
#pragma once

#include <optional>
#include <string>

#include "algorithms/surface_mesh.h"
#include "dim3/offset_surfaces.h"

namespace cdf::app {

/// Creates `dir` if missing and writes nodes.csv, edges.csv, polygons.csv, mesh.vtu, mesh.msh,
/// figure.svg (zoomed to `window` when given) and stats.json.
/// @throw InputError if the directory or a file cannot be written
void write_surface(const SurfaceMesh& result, const std::string& dir,
                   const std::optional<Box<2>>& window);

/// The 3D directory: nodes.csv (x,y,z,level), edges.csv, surface.vtu and stats.json.
/// @throw InputError if the directory or a file cannot be written
void write_surface(const OffsetSurfaces& result, const std::string& dir);

/// Parses `X0,Y0,X1,Y1` with X0 < X1 and Y0 < Y1.
/// @throw InputError otherwise
Box<2> parse_window(const std::string& text);

}  // namespace cdf::app
