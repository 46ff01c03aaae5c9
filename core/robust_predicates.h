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

/// The orientation of a, b, c, d in space (orientation<3>), inline with Shewchuk's first error
/// bound for orient3d; what it cannot certify goes to orientation<3>.
inline int orient(const Vec<3>& a, const Vec<3>& b, const Vec<3>& c, const Vec<3>& d) {
  const double adx = a.x() - d.x(), ady = a.y() - d.y(), adz = a.z() - d.z();
  const double bdx = b.x() - d.x(), bdy = b.y() - d.y(), bdz = b.z() - d.z();
  const double cdx = c.x() - d.x(), cdy = c.y() - d.y(), cdz = c.z() - d.z();
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double permanent = (std::abs(bdxcdy) + std::abs(cdxbdy)) * std::abs(adz) +
                           (std::abs(cdxady) + std::abs(adxcdy)) * std::abs(bdz) +
                           (std::abs(adxbdy) + std::abs(bdxady)) * std::abs(cdz);
  const double bound = 7.771561172376103e-16 * permanent;  // (7 + 56 eps) eps
  if (permanent > 1e-280) {
    if (det > bound) return 1;
    if (-det > bound) return -1;
  }
  return orientation<3>({a, b, c, d});
}

/// lifted_sign<3>({a, b, c, d}, e), inline with Shewchuk's first error bound for insphere:
/// positive when e lies inside the sphere of the positively oriented a, b, c, d.
inline int lifted(const Vec<3>& a, const Vec<3>& b, const Vec<3>& c, const Vec<3>& d,
                  const Vec<3>& e) {
  const double aex = a.x() - e.x(), aey = a.y() - e.y(), aez = a.z() - e.z();
  const double bex = b.x() - e.x(), bey = b.y() - e.y(), bez = b.z() - e.z();
  const double cex = c.x() - e.x(), cey = c.y() - e.y(), cez = c.z() - e.z();
  const double dex = d.x() - e.x(), dey = d.y() - e.y(), dez = d.z() - e.z();
  const double aexbey = aex * bey, bexaey = bex * aey, ab = aexbey - bexaey;
  const double bexcey = bex * cey, cexbey = cex * bey, bc = bexcey - cexbey;
  const double cexdey = cex * dey, dexcey = dex * cey, cd = cexdey - dexcey;
  const double dexaey = dex * aey, aexdey = aex * dey, da = dexaey - aexdey;
  const double aexcey = aex * cey, cexaey = cex * aey, ac = aexcey - cexaey;
  const double bexdey = bex * dey, dexbey = dex * bey, bd = bexdey - dexbey;
  const double abc = aez * bc - bez * ac + cez * ab;
  const double bcd = bez * cd - cez * bd + dez * bc;
  const double cda = cez * da + dez * ac + aez * cd;
  const double dab = dez * ab + aez * bd + bez * da;
  const double alift = aex * aex + aey * aey + aez * aez;
  const double blift = bex * bex + bey * bey + bez * bez;
  const double clift = cex * cex + cey * cey + cez * cez;
  const double dlift = dex * dex + dey * dey + dez * dez;
  const double det = (dlift * abc - clift * dab) + (blift * cda - alift * bcd);
  const double az = std::abs(aez), bz = std::abs(bez), cz = std::abs(cez), dz = std::abs(dez);
  const double ab_plus = std::abs(aexbey) + std::abs(bexaey),
               bc_plus = std::abs(bexcey) + std::abs(cexbey);
  const double cd_plus = std::abs(cexdey) + std::abs(dexcey),
               da_plus = std::abs(dexaey) + std::abs(aexdey);
  const double ac_plus = std::abs(aexcey) + std::abs(cexaey),
               bd_plus = std::abs(bexdey) + std::abs(dexbey);
  const double permanent = (cd_plus * bz + bd_plus * cz + bc_plus * dz) * alift +
                           (da_plus * cz + ac_plus * dz + cd_plus * az) * blift +
                           (ab_plus * dz + bd_plus * az + da_plus * bz) * clift +
                           (bc_plus * az + ac_plus * bz + ab_plus * cz) * dlift;
  const double bound = 1.7763568394002532e-15 * permanent;  // (16 + 224 eps) eps
  if (permanent > 1e-280) {
    if (det > bound) return 1;
    if (-det > bound) return -1;
  }
  return lifted_sign<3>({a, b, c, d}, e);
}

extern template int orientation<2>(const std::array<Vec<2>, 3>&);
extern template int orientation<3>(const std::array<Vec<3>, 4>&);
extern template int in_sphere<2>(const std::array<Vec<2>, 3>&, const Vec<2>&);
extern template int in_sphere<3>(const std::array<Vec<3>, 4>&, const Vec<3>&);
extern template int lifted_sign<2>(const std::array<Vec<2>, 3>&, const Vec<2>&);
extern template int lifted_sign<3>(const std::array<Vec<3>, 4>&, const Vec<3>&);

}  // namespace cdf
