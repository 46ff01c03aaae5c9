/// @file
/// Point sets of simple surfaces, for cases, tests and benchmarks.
#pragma once

#include "core/point_set.h"
#include "dim3/triangle_mesh.h"

namespace cdf {

/// n points spread evenly over a sphere (a Fibonacci spiral).
PointSet<3> sphere_points(const Vec<3>& centre, double radius, int n);

/// About n points on a torus about the z axis: major radius R, minor radius r, on a grid of
/// angles in proportion to the two radii.
PointSet<3> torus_points(const Vec<3>& centre, double major, double minor, int n);

/// The surface of the box [lo, hi] as twelve triangles.
/// @pre lo < hi componentwise
TriangleMesh box_mesh(const Vec<3>& lo, const Vec<3>& hi);

/// A NACA 00tt wing of unit chord along x from (0, 0) to (1, 0), thickness along z, spanning
/// y in [0, span], with flat tips: `sections` profile points per tip (cosine spacing, closed
/// trailing edge), the sides as two triangles per profile panel, the tips as fans.
/// @pre 0 < thickness < 1, span > 0, sections >= 8
TriangleMesh naca_wing_mesh(double thickness, double span, int sections);

}  // namespace cdf
