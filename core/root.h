/// @file
/// The default root: the smallest cube around the points' bounding box, grown by 10% and by the
/// largest distance level, so that every level within reach of the points lies inside it; and
/// the scales a root must keep: squared distances that stay normal doubles, leaves its
/// coordinates resolve.
#pragma once

#include <cmath>
#include <string>

#include "core/point_set.h"

namespace cdf {

/// @param max_level the largest distance level (0 when there are none)
/// @pre !points.empty()
/// @throw InputError when the points span more than a finite cube can hold
template <int D>
Cube<D> default_root(const PointSet<D>& points, double max_level);

/// @throw InputError saying how many of the surface points lie outside the root, if any do
template <int D>
void require_inside(const PointSet<D>& points, const Cube<D>& root);

/// The fields' bounds and the predicates' fast stages need squared distances to be normal
/// doubles: across the root (below about 1e308) and between points a finest leaf apart (above
/// about 1e-300). Beyond these the squares overflow or underflow, bounds stop pruning, and every
/// predicate falls to its slowest exact stage.
inline constexpr double largest_root_side = 1e153;
inline constexpr double smallest_leaf = 1e-150;

/// @throw InputError for a root side above largest_root_side or a finest leaf below
///        smallest_leaf, naming `what` sets the finest leaf
void require_normal_squares(double root_side, double finest_leaf, const std::string& what);

/// @throw InputError for points spanning more than largest_root_side: for checks that square
///        lengths across them before any root is made
void require_finite_squares(double extent);

/// The largest absolute coordinate of the root's corners.
template <int D>
double magnitude(const Cube<D>& root) {
  return root.lo.cwiseAbs().cwiseMax((root.lo.array() + root.side).abs().matrix()).maxCoeff();
}

/// The finest leaf doubles resolve at coordinates of this magnitude: 4,096 times their spacing
/// there. Finer leaves round to boxes of no width, or to boxes their subsamples cannot split.
inline double finest_leaf_at(double magnitude) {
  return 4096 * std::ldexp(magnitude, -52);
}

/// Parses `X0,Y0[,Z0],SIDE`.
/// @throw InputError for the wrong count, a non-finite value or a side that is not positive
template <int D>
Cube<D> parse_root(const std::string& text);

extern template Cube<2> default_root(const PointSet<2>&, double);
extern template Cube<3> default_root(const PointSet<3>&, double);
extern template void require_inside(const PointSet<2>&, const Cube<2>&);
extern template void require_inside(const PointSet<3>&, const Cube<3>&);
extern template Cube<2> parse_root(const std::string&);
extern template Cube<3> parse_root(const std::string&);

}  // namespace cdf
