/// @file
/// The surface points of a 3D command: a points file, or an STL or OBJ mesh sampled at a
/// spacing (`--points FILE | --mesh FILE [--spacing S]`).
#pragma once

#include "apps/command_line.h"
#include "core/point_set.h"

namespace cdf::app {

/// @param default_spacing the sampling spacing when --spacing is not given
/// @throw InputError for neither or both sources, --spacing without --mesh, or bad input
PointSet<3> read_spatial_points(const po::variables_map& vm, double default_spacing);

}  // namespace cdf::app
