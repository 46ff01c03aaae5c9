/// @file
/// Point sets of simple planar curves, for cases, tests and benchmarks.
#pragma once

#include "core/point_set.h"

namespace cdf {

/// n points evenly spaced on a circle, the first at angle 0.
PointSet<2> circle_points(const Vec<2>& centre, double radius, int n);

/// n points evenly spaced in x on y = amplitude * sin(x) for x in [x0, x1].
PointSet<2> sine_points(double x0, double x1, double amplitude, int n);

}  // namespace cdf
