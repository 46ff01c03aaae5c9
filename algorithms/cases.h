/// @file
/// The registry of named cases (`cdfmesh case NAME`): built-in inputs with the thesis's
/// parameters, so that a figure can be reproduced by name.
#pragma once

#include <string>
#include <vector>

#include "algorithms/field_job.h"
#include "algorithms/surface_mesh.h"
#include "algorithms/voronoi_mesh.h"
#include "core/point_set.h"
#include "dim2/png_io.h"
#include "dim2/poly_io.h"
#include "dim3/offset_surfaces.h"
#include "dim3/triangle_mesh.h"

namespace cdf {

/// A 2D field case: points, the job, and where in the thesis it comes from.
struct FieldCase {
  std::string name;
  std::string description;
  PointSet<2> points;
  FieldJob<2> job;
};

/// A surface-oriented meshing case (thesis Chapter 5): the surface, the job, the close view the
/// thesis shows, and the image or segments it came from, if any.
struct SurfaceCase {
  std::string name;
  std::string description;
  Surface surface;
  SurfaceJob job;
  std::optional<Box<2>> window;
  std::optional<GrayImage> image;
  std::optional<PolyFile> poly;  ///< the segments the surface was sampled from, if any
};

/// A Voronoi-dual meshing case (thesis 5.2): sites and hole boundaries, the job, and the
/// boundaries as a .poly file.
struct VoronoiCase {
  std::string name;
  std::string description;
  VoronoiInput input;
  VoronoiJob job;
  PolyFile poly;
  std::optional<Box<2>> window;  ///< the close view the picture shows, if not the root
};

/// A 3D point-generation case (thesis 6.1): surface points, the job, and the triangle mesh they
/// were sampled from, if any (written as input.obj, so `surface --dim 3 --mesh` can redo it).
struct OffsetCase {
  std::string name;
  std::string description;
  PointSet<3> points;
  OffsetSurfaceJob job;
  std::optional<TriangleMesh> mesh;
};

/// Names and one-line descriptions of every case, in listing order.
std::vector<std::pair<std::string, std::string>> list_cases();

/// @throw InputError naming the unknown case
FieldCase field_case(const std::string& name);

bool is_surface_case(const std::string& name);
/// Names and descriptions of the surface cases, in listing order.
std::vector<std::pair<std::string, std::string>> list_surface_cases();
/// @throw InputError naming the unknown case
SurfaceCase surface_case(const std::string& name);

bool is_voronoi_case(const std::string& name);
std::vector<std::pair<std::string, std::string>> list_voronoi_cases();
/// @throw InputError naming the unknown case
VoronoiCase voronoi_case(const std::string& name);

bool is_offset_case(const std::string& name);
std::vector<std::pair<std::string, std::string>> list_offset_cases();
/// @throw InputError naming the unknown case
OffsetCase offset_case(const std::string& name);

}  // namespace cdf
