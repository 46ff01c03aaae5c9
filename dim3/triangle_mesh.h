/// @file
/// Triangle meshes as 3D input (STL and Wavefront OBJ), and their sampling to the discrete
/// surface points the field is built to.
#pragma once

#include <array>
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "core/point_set.h"

namespace cdf {

struct TriangleMesh {
  std::vector<Vec<3>> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< vertex indices
};

/// Points on the triangles no farther apart than `spacing`: every vertex a triangle uses, once;
/// every edge divided evenly, once however many triangles share it; then rows parallel to each
/// triangle's longest edge. Coincident vertices of a mesh stay separate points.
/// @throw InputError for a non-positive or non-finite spacing, or one that would make more than
///        `max_points` points (the message says how many)
PointSet<3> sample_surface(const TriangleMesh& mesh, double spacing,
                           std::size_t max_points = std::size_t{1} << 27);

/// STL, ASCII or binary (told apart by the binary header's triangle count matching the size).
/// Vertices at the same position are merged, since STL repeats them in every facet.
/// @param name the file name in error messages
/// @throw InputError naming the file (and line, in ASCII): a truncated record, a bad number,
///        NaN or infinity, a facet without three vertices, no facets
TriangleMesh read_stl(std::istream& in, const std::string& name);

/// Wavefront OBJ: `v` and `f` lines (indices 1-based or negative, with or without /vt/vn);
/// polygons are fanned into triangles; other keywords are ignored. Non-manifold meshes are fine.
/// @throw InputError naming the file and line: a face index out of range, a face of fewer than
///        three vertices, a bad number, NaN or infinity, no faces
TriangleMesh read_obj(std::istream& in, const std::string& name);

/// Writes `v` and `f` lines (1-based) that read_obj reads back to the same mesh, exactly.
void write_obj(const TriangleMesh& mesh, std::ostream& out);

/// Reads `path` as STL or OBJ by its extension (.stl, .obj, any case).
/// @throw InputError also for another extension or a file that cannot be opened
TriangleMesh read_triangle_mesh_file(const std::string& path);

}  // namespace cdf
