/// @file
/// The thesis's figure of a surface-oriented mesh: quadtree red, surface green, body-fitting
/// curves blue, correspondences purple (merged regions orange, repair joins grey).
#pragma once

#include <optional>
#include <ostream>

#include "core/field.h"
#include "dim2/planar_subdivision.h"

namespace cdf {

/// Writes a standalone SVG, 800 px on its longer side, y up; `window` zooms to a part of the
/// root (thesis close views), else the whole root is drawn.
void write_mesh_svg(const Field<2>& field, const PolygonMesh& mesh,
                    const std::optional<Box<2>>& window, std::ostream& out);

}  // namespace cdf
