/// @file
/// The exact Delaunay tetrahedralisation of sites in space (the dual of the 3D Voronoi diagram,
/// thesis 6.2): incremental insertion (Bowyer and Watson, with a vertex at infinity) on the
/// exact orientation and in-sphere tests of core/robust_predicates.h, each site found by a
/// visibility walk from the last one inserted.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/types.h"

namespace cdf {

struct Tetrahedralization {
  /// Finite tetrahedra by site index, each positively oriented.
  std::vector<std::array<std::uint32_t, 4>> tetrahedra;
  /// Their edges, sorted, i < j.
  std::vector<std::array<std::uint32_t, 2>> edges;
};

/// Sites inserted in the order given (a spatial order keeps the walks short). Co-spherical
/// sites get one valid Delaunay tetrahedralisation: a site on a circumsphere does not conflict
/// with it.
/// @pre the sites are distinct and not all on one plane (see first_spanning_sites)
Tetrahedralization delaunay_tetrahedralization(std::span<const Vec<3>> sites,
                                               std::span<const std::uint32_t> order);

/// Positions in `order` of four sites spanning space, the first three not on one line; none
/// (an empty result) when every site lies on one plane.
std::vector<std::size_t> first_spanning_sites(std::span<const Vec<3>> sites,
                                              std::span<const std::uint32_t> order);

}  // namespace cdf
