/// @file
/// The exact tests behind the 3D Voronoi-dual search (thesis 6.2, made exact): where the
/// circumcentre of a tetrahedron, a Voronoi vertex, lies, and which Delaunay tetrahedra of a
/// leaf's candidates have it in the leaf. Where the candidates hold every site nearest
/// somewhere in a region, the Voronoi vertices of the candidates in it are those of all the
/// sites: each Delaunay tetrahedron is found where its circumcentre is, and only tetrahedra of
/// the whole tetrahedralisation are. Co-spherical sites are decided by the perturbed in-sphere
/// test, so every leaf around a sphere picks the same tetrahedra.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/box.h"

namespace cdf {

/// The circumcentre of a positively oriented tetrahedron, compared exactly with planes
/// x_axis = bound: the few comparisons double precision cannot certify are redone in integers.
class Circumcentre {
 public:
  /// @pre the tetrahedron is positively oriented
  explicit Circumcentre(const std::array<Vec<3>, 4>& tetrahedron);
  /// The sign of c_axis - bound.
  int side(int axis, double bound) const;
  /// Whether it lies in the closed box.
  bool in(const Box<3>& box) const;

 private:
  std::array<Vec<3>, 4> t_;
  // With u, v, w the edges from t[3]: c - t[3] = n / (2 det), and the permanents bounding the
  // rounding of n and det.
  Vec<3> n_, n_permanent_;
  double det_, det_permanent_;
  bool certified_;
};

/// Lists up to this long are searched by their quadruples; longer ones (only where refinement
/// cannot shorten them) are left to a tetrahedralisation of all such lists together.
inline constexpr std::size_t quadruple_limit = 8;

/// Appends to `out` every quadruple of candidates that spans space, has its circumcentre in the
/// closed box and no other candidate inside its perturbed sphere, as sorted site indices.
/// @pre the candidates are distinct sites, at most quadruple_limit of them
void centred_quadruples(std::span<const Vec<3>> sites, std::span<const PointId> candidates,
                        const Box<3>& box, std::vector<std::array<std::uint32_t, 4>>& out);

}  // namespace cdf
