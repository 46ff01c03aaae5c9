/// @file
/// Surface-out computation of the field over a given tree (thesis 3.1.3): waves propagate from
/// the leaves holding points to their all-neighbours through a work queue until nothing changes.
#pragma once

#include "core/field.h"

namespace cdf {

/// Computes the field over every leaf of `tree` surface-out.
///
/// Phase 1 is the thesis's propagation carried with one point per leaf: a leaf keeps the point
/// offered by its neighbours whose farthest-corner distance is least, and passes a better one
/// on. Any one point's farthest-corner distance bounds dmax2 from above, so every leaf ends with
/// an upper bound U. (Propagating whole candidate sets, the thesis's way, gives no more: it
/// misses candidates of a large leaf that none of its small neighbours keeps, and merging the
/// sets as the wave passes costs far more.) Phase 2 completes each leaf from the points within
/// sqrt(U) of it, found by a walk down the tree that prunes by distance, so the result equals
/// the root-down field bit for bit.
///
/// @pre points outlive the returned field; 1 <= subsamples <= 64
/// @throw InputError for an empty point set
template <int D>
Field<D> compute_surface_out(const PointSet<D>& points, Tree<D> tree, int subsamples);

extern template Field<2> compute_surface_out(const PointSet<2>&, Tree<2>, int);
extern template Field<3> compute_surface_out(const PointSet<3>&, Tree<3>, int);

}  // namespace cdf
