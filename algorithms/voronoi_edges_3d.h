/// @file
/// Voronoi-dual meshing in 3D (thesis 6.2): the exact Delaunay edges and tetrahedra of sites in
/// space. By default as the thesis finds them, from an octree refined where leaves have many
/// candidates, each leaf deciding the tetrahedra whose circumcentre it holds and the outside of
/// the root decided from the sites whose cells reach it; or by incremental insertion, the
/// standard method, kept as the baseline the benchmarks and tests compare with.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "core/box.h"
#include "core/stopwatch.h"

namespace cdf {

enum class Voronoi3dMethod { octree, incremental };

struct VoronoiJob3d {
  /// Every site must lie in it; default: around the sites (octree) or none (incremental).
  std::optional<Cube<3>> root;
  Voronoi3dMethod method = Voronoi3dMethod::octree;
  /// Leaves with more candidates than this are split (until the tree's deepest level).
  std::size_t candidate_limit = 8;
  std::size_t max_leaves = std::size_t{1} << 26;
  std::function<void(std::size_t)> progress;
};

struct VoronoiEdges3d {
  std::size_t site_count = 0;                            ///< distinct sites
  std::size_t duplicates = 0;                            ///< input sites merged into an earlier one
  std::vector<std::array<std::uint32_t, 2>> edges;       ///< input indices, i < j, sorted
  std::vector<std::array<std::uint32_t, 4>> tetrahedra;  ///< input indices, positively oriented
  std::size_t leaves = 0;                                ///< of the octree (0 for incremental)
  std::size_t triangulated_leaves = 0;                   ///< leaves whose lists stayed long
  /// Sites of the one tetrahedralisation that decides those leaves and the outside of the root:
  /// the sites nearest in them and along the root's boundary.
  std::size_t shared_sites = 0;
  PhaseSeconds seconds;
};

/// Both methods give the same result: co-spherical sites get the tetrahedralisation of the
/// perturbed in-sphere test (CGAL's); duplicates are merged (the first input index kept).
/// @throw InputError for fewer than 4 distinct sites, sites all on one plane, or a site
///        outside the root
/// @throw LimitError when the octree would need more leaves than `max_leaves`
VoronoiEdges3d voronoi_edges_3d(std::span<const Vec<3>> sites, const VoronoiJob3d& job = {});

}  // namespace cdf
