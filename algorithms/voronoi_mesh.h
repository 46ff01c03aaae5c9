/// @file
/// Voronoi-dual meshing (thesis 4.2, steps 1 to 8), exact: the Delaunay triangulation of the
/// sites from a field refined where leaves have many candidates, each leaf deciding its pairs
/// with exact predicates, the outside of the root decided from the sites whose cells reach it,
/// and holes blocked by ghost points.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "core/stopwatch.h"
#include "core/tree.h"
#include "dim2/ghost_points.h"
#include "dim2/poly_io.h"

namespace cdf {

struct VoronoiJob {
  std::optional<Cube<2>> root;  ///< default: around the sites and ghosts
  /// Oriented boundary segments between input site indices, the domain to their left; their
  /// holes get ghost points. Empty: no holes.
  std::vector<BoundarySegment> segments;
  /// Leaves with more candidates than this are split (until the tree's deepest level).
  std::size_t candidate_limit = 6;
  std::size_t max_leaves = std::size_t{1} << 26;
  std::function<void(std::size_t)> progress;
};

struct VoronoiCounts {
  std::size_t duplicates = 0;           ///< input sites merged into an earlier one
  std::size_t ghosts = 0;               ///< ghost points added for holes
  std::size_t pair_tests = 0;           ///< pairs decided in leaves and outside the root
  std::size_t triangulated_leaves = 0;  ///< leaves whose lists were cut by a triangulation
  std::size_t outside_sites = 0;        ///< sites whose cells may reach outside the root
  std::size_t missing_segments = 0;     ///< boundary segments that are no Delaunay edge
  std::size_t hole_triangles = 0;       ///< triangles of sites found inside a hole, left out
};

struct VoronoiMesh {
  /// The distinct sites in input order, then the ghosts: the sites of the search.
  std::unique_ptr<PointSet<2>> points;
  std::size_t site_count = 0;
  std::vector<std::uint32_t> input_index;           ///< per distinct site, its index in the input
  Tree<2> tree;                                     ///< the quadtree the search refined
  std::vector<std::array<std::uint32_t, 2>> edges;  ///< input indices, i < j, sorted
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< input indices, counter-clockwise
  VoronoiCounts counts;
  PhaseSeconds seconds;
};

/// Sites and oriented boundary segments from a point set and a .poly: a vertex at a site's
/// position is that site (the first, if several), any other vertex a new site after them. The
/// .poly's hole points are not needed: the segments' orientation says where the holes are.
struct VoronoiInput {
  std::vector<Vec<2>> sites;
  std::vector<BoundarySegment> segments;
};
VoronoiInput with_boundary(std::vector<Vec<2>> sites, const PolyFile& poly);

/// @throw InputError for fewer than 3 distinct sites, segments to missing sites, segments that
///        cross or overlap, holes in a set of collinear sites, or sites outside the root
/// @throw LimitError when refinement would need more leaves than `max_leaves`
VoronoiMesh mesh_voronoi(std::span<const Vec<2>> sites, const VoronoiJob& job);

}  // namespace cdf
