/// @file
/// Point generation in 3D (thesis 6.1): the field refined about distance levels, and each
/// offset surface as a point set, one node per octree leaf per level (thesis 3.3.1 carried to
/// octants), joined across faces of neighbouring leaves. These points are the batch of vertices
/// a tetrahedral mesher takes.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "core/field.h"
#include "core/stopwatch.h"

namespace cdf {

struct OffsetSurfaceJob {
  std::vector<double> levels;  ///< distances, ascending; the surface (0) is prepended if missing
  double min_leaf = 0;
  int subsamples = 5;  ///< sub-boxes per axis for node positions and the dmax2 bound
  std::optional<Cube<3>> root;
  std::size_t max_leaves = std::size_t{1} << 26;
  std::function<void(std::size_t)> progress;
};

struct OffsetSurfaces {
  std::unique_ptr<PointSet<3>> points;  ///< the surface points the field is built to
  std::vector<double> levels;           ///< with the surface first
  Field<3> field;
  std::vector<Vec<3>> nodes;                        ///< level 0 first, then leaf by leaf
  std::vector<int> level;                           ///< index into levels
  std::vector<double> wall_distance;                ///< exact distance from each node to the points
  std::vector<std::array<std::uint32_t, 2>> edges;  ///< face joins on one level, sorted, i < j
  PhaseSeconds seconds;
};

/// Level-0 nodes at the mean of the points in each leaf holding some (the leaf `locate` gives),
/// joined between face neighbours; the offset nodes of core/offset_nodes.h for the others.
/// @throw InputError for an empty point set, bad levels, minimum leaf, subsamples or root, or
///        points outside the root
/// @throw LimitError when refinement would need more leaves than `max_leaves`
OffsetSurfaces offset_surfaces(const PointSet<3>& points, const OffsetSurfaceJob& job);

}  // namespace cdf
