/// @file
/// Nearest-distance and closest-point queries answered from the containing leaf's candidates
/// only (invariant 3: every nearest point of x is a candidate of the leaf holding x).
#pragma once

#include <type_traits>
#include <vector>

#include "core/field.h"

namespace cdf {

struct Closest {
  double dist2;                 ///< exact nearest squared distance, as |x - p|^2 rounds
  std::vector<PointId> points;  ///< every point at that distance, ascending
};

/// @throw InputError if x is not finite or lies outside the root
template <int D>
Closest closest(const Field<D>& field, const std::type_identity_t<Vec<D>>& x);

/// The exact nearest squared distance alone, without collecting ties (no allocation).
/// @pre x is finite and inside the root
template <int D>
double nearest_dist2(const Field<D>& field, const std::type_identity_t<Vec<D>>& x);

extern template Closest closest(const Field<2>&, const Vec<2>&);
extern template Closest closest(const Field<3>&, const Vec<3>&);
extern template double nearest_dist2(const Field<2>&, const Vec<2>&);
extern template double nearest_dist2(const Field<3>&, const Vec<3>&);

}  // namespace cdf
