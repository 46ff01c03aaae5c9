/// @file
/// One exact query without a field built beforehand: the field is refined only along the path
/// to the position, until the leaf holding it keeps a short list, so the cost is a few levels
/// of candidate filtering whatever the point set looks like elsewhere.
#pragma once

#include "core/point_set.h"
#include "core/query.h"

namespace cdf {

/// The exact nearest squared distance at x and every closest point.
/// @pre root contains x
/// @throw InputError for an empty point set or a non-finite x
template <int D>
Closest query_point(const PointSet<D>& points, const Cube<D>& root,
                    const std::type_identity_t<Vec<D>>& x, std::size_t short_limit = 8);

extern template Closest query_point(const PointSet<2>&, const Cube<2>&, const Vec<2>&, std::size_t);
extern template Closest query_point(const PointSet<3>&, const Cube<3>&, const Vec<3>&, std::size_t);

}  // namespace cdf
