/// @file
/// An SVG picture of a 2D field: leaves coloured by distance (sqrt of dmin2), points on top.
#pragma once

#include <ostream>

#include "core/field.h"

namespace cdf {

/// Writes a standalone SVG, 800 px on its longer side, y pointing up as in the thesis's figures.
void write_quadtree_svg(const Field<2>& field, std::ostream& out);

}  // namespace cdf
