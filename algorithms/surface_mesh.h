/// @file
/// Surface-oriented meshing (thesis 4.1, steps 1 to 10): a field refined about distance levels,
/// offset contours and merged regions joined by normal correspondences, then polygons.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/field.h"
#include "core/refine.h"
#include "core/stopwatch.h"
#include "dim2/merged_regions.h"
#include "dim2/normal_correspondences.h"
#include "dim2/planar_subdivision.h"
#include "dim2/surface.h"

namespace cdf {

struct SurfaceJob {
  std::vector<double> levels;  ///< distances, ascending; the surface (0) is prepended if missing
  double min_leaf = 0;
  int subsamples = 5;  ///< sub-boxes per axis for node coordinates and the dmax2 bound
  MergeKinds merge;
  double collapse = 0;  ///< edges shorter than this are collapsed; 0 for none
  std::optional<Cube<2>> root;
  std::size_t max_leaves = std::size_t{1} << 26;
  std::function<void(std::size_t)> progress;
};

struct SurfaceMesh {
  std::unique_ptr<PointSet<2>> points;  ///< the surface points with their objects
  std::vector<double> levels;           ///< with the surface first
  Field<2> field;
  CorrespondenceSearch search;
  std::size_t collapsed = 0;
  PolygonMesh mesh;
  PhaseSeconds seconds;
};

/// @throw InputError for an empty surface, levels not increasing from 0 or not finite, a bad
///        minimum leaf, subsamples or root (see validate), or surface points outside the root
/// @throw LimitError when refinement would need more leaves than `max_leaves`
SurfaceMesh mesh_surface(const Surface& surface, const SurfaceJob& job);

/// Correspondence edges between levels by kind (thesis 3.5): 2-1 when the upper node has several
/// correspondences down, else 1-2 when the lower node has several up, else 1-1. The three add
/// up to the level-to-level correspondence edges; `to_merged` counts those of merged nodes.
struct CorrespondenceKinds {
  std::size_t one_to_one = 0, shock = 0, fan = 0, to_merged = 0;
};
CorrespondenceKinds classify_correspondences(const PolygonMesh& mesh);

}  // namespace cdf
