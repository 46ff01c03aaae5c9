/// @file
/// Point sets of simple surfaces, for cases, tests and benchmarks.
#pragma once

#include "core/point_set.h"

namespace cdf {

/// n points spread evenly over a sphere (a Fibonacci spiral).
PointSet<3> sphere_points(const Vec<3>& centre, double radius, int n);

/// About n points on a torus about the z axis: major radius R, minor radius r, on a grid of
/// angles in proportion to the two radii.
PointSet<3> torus_points(const Vec<3>& centre, double major, double minor, int n);

}  // namespace cdf
