/// @file
/// The exact Delaunay tetrahedralisation of sites in space (the dual of the 3D Voronoi diagram,
/// thesis 6.2): incremental insertion (Bowyer and Watson, with a vertex at infinity) on the
/// exact orientation and in-sphere tests of core/robust_predicates.h, each site found by a
/// visibility walk from the last one inserted.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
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

/// The edges of tetrahedra over sites 0 .. site_count - 1, sorted, i < j.
std::vector<std::array<std::uint32_t, 2>> tetrahedra_edges(
    std::span<const std::array<std::uint32_t, 4>> tetrahedra, std::size_t site_count);

/// Sites inserted in the order given (a spatial order keeps the walks short), starting from the
/// first four that span space. Co-spherical sites get the one tetrahedralisation that the
/// perturbed in-sphere test defines (dim3/perturbed_in_sphere.h), whatever the order: CGAL's.
/// @return nothing when every site lies on one plane (or there are fewer than four)
/// @pre the sites are distinct
std::optional<Tetrahedralization> delaunay_tetrahedralization(std::span<const Vec<3>> sites,
                                                              std::span<const std::uint32_t> order);

}  // namespace cdf
