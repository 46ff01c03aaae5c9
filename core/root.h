/// @file
/// The default root: the smallest cube around the points' bounding box, grown by 10% and by the
/// largest distance level, so that every level within reach of the points lies inside it.
#pragma once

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
