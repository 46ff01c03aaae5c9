/// @file
/// Point sets of simple planar curves, for cases, tests and benchmarks.
#pragma once

#include <string>
#include <vector>

#include "core/point_set.h"

namespace cdf {

/// n points evenly spaced on a circle, the first at angle 0.
PointSet<2> circle_points(const Vec<2>& centre, double radius, int n);

/// n points evenly spaced in x on y = amplitude * sin(x) for x in [x0, x1].
PointSet<2> sine_points(double x0, double x1, double amplitude, int n);

/// n points evenly spaced in angle on the ellipse with semi-axes a (along x) and b (along y),
/// counter-clockwise from angle 0.
PointSet<2> ellipse_points(const Vec<2>& centre, double a, double b, int n);

/// Points counter-clockwise around the boundary of the box [lo, hi] at spacing at most `spacing`,
/// every corner included, starting at lo.
/// @pre lo < hi componentwise, spacing > 0
PointSet<2> rectangle_points(const Vec<2>& lo, const Vec<2>& hi, double spacing);

/// A NACA 4-digit airfoil MPXX of unit chord from (0, 0) to (1, 0) with a closed trailing edge,
/// sampled with cosine spacing: n points counter-clockwise from the trailing edge along the
/// upper surface to the leading edge and back along the lower one (trailing edge once).
/// @pre n >= 4; digits such as "0012"
/// @throw InputError for digits that are not four decimal digits, or a zero thickness
PointSet<2> naca4_points(const std::string& digits, int n);

/// Benchmark and test sites for Delaunay triangulations, on the integer grid [0, 2^20)^2 so that
/// integer-only oracles (Boost.Polygon) take them: `kind` is "uniform"; "clustered" about five
/// centres; "graded" towards the curve y = 0.5 + 0.3 sin(6x), offsets growing geometrically
/// from 1e-5 to 0.04 (a CFD-like grading); "pairs", sites one unit apart on a grid of 2^30, whose
/// Voronoi edges are shorter than the quadtree's deepest leaf; "circle", all 324 grid points of
/// one circle (co-circular; n ignored); "lattice", a square lattice of about n sites.
/// @throw InputError for another kind
std::vector<Vec<2>> delaunay_sites(const std::string& kind, int n, unsigned seed);

}  // namespace cdf
