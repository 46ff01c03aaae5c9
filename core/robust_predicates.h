/// @file
/// Exact geometric predicates in any dimension D: the orientation of a simplex and whether a
/// point lies inside its circumsphere. The Voronoi-dual meshing decides edges with them, never
/// with a tolerance (thesis 4.2; the exactness is this project's addition).
///
/// Two stages, as adaptive-precision predicates do: the determinant is evaluated in double with a
/// forward error bound, and only when the bound cannot certify its sign is it recomputed exactly
/// in integers (every double is an integer times a power of two); core/exact_sign.h does both.
#pragma once

#include <array>
#include <cmath>

#include "core/types.h"

namespace cdf {

/// Sign of det[p_i - p_D], i = 0..D-1: +1, 0 or -1. In 2D, +1 when p0, p1, p2 turn
/// counter-clockwise.
template <int D>
int orientation(const std::array<Vec<D>, D + 1>& p);

/// +1 if x lies strictly inside the circumsphere of the simplex, 0 on it, -1 outside.
/// @pre orientation(simplex) != 0
template <int D>
int in_sphere(const std::array<Vec<D>, D + 1>& simplex, const Vec<D>& x);

/// The sign of the lifted determinant det[(p_i - x, |p_i - x|^2)], i = 0..D, exactly: positive
/// when x is inside the circumsphere of a positively oriented simplex (Shewchuk's incircle and,
/// up to his orientation convention, insphere).
template <int D>
int lifted_sign(const std::array<Vec<D>, D + 1>& simplex, const Vec<D>& x);

/// The planar orientation of a, b, c: +1 counter-clockwise, 0 collinear, -1 clockwise. Inline
/// with Shewchuk's first error bound, for hot loops; what the bound cannot certify (and tiny
/// magnitudes, where products could underflow) goes to orientation<2>.
inline int orient(const Vec<2>& a, const Vec<2>& b, const Vec<2>& c) {
  const double left = (a.x() - c.x()) * (b.y() - c.y());
  const double right = (a.y() - c.y()) * (b.x() - c.x());
  const double det = left - right;
  const double sum = std::abs(left) + std::abs(right);
  const double bound = 3.3306690738754716e-16 * sum;  // (3 + 16 eps) eps
  if (sum > 1e-280) {
    if (det > bound) return 1;
    if (-det > bound) return -1;
  }
  return orientation<2>({a, b, c});
}

extern template int orientation<2>(const std::array<Vec<2>, 3>&);
extern template int orientation<3>(const std::array<Vec<3>, 4>&);
extern template int in_sphere<2>(const std::array<Vec<2>, 3>&, const Vec<2>&);
extern template int in_sphere<3>(const std::array<Vec<3>, 4>&, const Vec<3>&);
extern template int lifted_sign<2>(const std::array<Vec<2>, 3>&, const Vec<2>&);
extern template int lifted_sign<3>(const std::array<Vec<3>, 4>&, const Vec<3>&);

}  // namespace cdf
