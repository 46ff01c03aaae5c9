/// @file
/// Surface-out computation of the field over a given tree (thesis 3.1.3): waves propagate from
/// the leaves holding points to their all-neighbours through a work queue until nothing changes.
#pragma once

#include "core/field.h"

namespace cdf {

/// Computes the field over every leaf of `tree` surface-out.
///
/// Phase 1 is the thesis's propagation: each leaf keeps the points offered by its neighbours
/// that pass its current candidate test, and passes changes on. It gives every leaf the points
/// closest somewhere in it, hence an upper bound U of dmax2, but not always every candidate: a
/// large leaf can have candidates that none of its small neighbours keeps. Phase 2 completes each
/// leaf from the points within sqrt(U) of it, found by a walk down the tree that prunes by
/// distance, so the result equals the root-down field bit for bit.
///
/// @pre points outlive the returned field; 1 <= subsamples <= 64
/// @throw InputError for an empty point set
template <int D>
Field<D> compute_surface_out(const PointSet<D>& points, Tree<D> tree, int subsamples);

extern template Field<2> compute_surface_out(const PointSet<2>&, Tree<2>, int);
extern template Field<3> compute_surface_out(const PointSet<3>&, Tree<3>, int);

}  // namespace cdf
