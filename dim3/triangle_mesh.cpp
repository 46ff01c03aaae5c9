#include "dim3/triangle_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>

#include "core/errors.h"
#include "core/index_pairs.h"
#include "core/text_fields.h"

namespace cdf {
namespace {

/// Equal parts of a length no longer than the spacing; saturates far above any point limit.
std::size_t divisions(double length, double spacing) {
  return std::size_t(std::ceil(std::min(length / spacing, 1e15)));
}

/// Hands `sink` the samples of `mesh` in order: sink.vertex(x), and sink.run(p, q, n) for the
/// points dividing pq into n equal parts (ends excluded). A counting sink that says full() stops
/// the walk, so a spacing is refused before anything is stored or any time is spent.
template <class Sink>
void for_each_sample(const TriangleMesh& mesh, double spacing, Sink& sink) {
  const auto& v = mesh.vertices;
  std::vector<char> used(v.size(), 0);
  std::vector<std::array<std::uint32_t, 2>> edges;
  edges.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    for (int e = 0; e < 3; ++e) {
      used[t[e]] = 1;
      edges.push_back({std::min(t[e], t[(e + 1) % 3]), std::max(t[e], t[(e + 1) % 3])});
    }
  }
  for (std::size_t i = 0; i < v.size(); ++i)
    if (used[i]) sink.vertex(v[i]);
  sort_index_pairs(edges);
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  for (const auto& [a, b] : edges) sink.run(v[a], v[b], divisions((v[b] - v[a]).norm(), spacing));
  for (const auto& t : mesh.triangles) {
    // Rows parallel to the longest edge ab, towards the apex c.
    int longest = 0;
    for (int e = 1; e < 3; ++e)
      if ((v[t[(e + 1) % 3]] - v[t[e]]).squaredNorm() >
          (v[t[(longest + 1) % 3]] - v[t[longest]]).squaredNorm())
        longest = e;
    const Vec<3>& a = v[t[longest]];
    const Vec<3>& b = v[t[(longest + 1) % 3]];
    const Vec<3>& c = v[t[(longest + 2) % 3]];
    const double base = (b - a).norm();
    if (base == 0) continue;
    const std::size_t rows = divisions((b - a).cross(c - a).norm() / base, spacing);
    for (std::size_t r = 1; r < rows && !sink.full(); ++r) {
      const double s = double(r) / double(rows);
      sink.run(a + (c - a) * s, b + (c - b) * s, divisions((1 - s) * base, spacing));
    }
  }
}

struct CountingSink {
  std::size_t limit, count = 0;
  void vertex(const Vec<3>&) { ++count; }
  void run(const Vec<3>&, const Vec<3>&, std::size_t n) {
    count += n > limit ? limit : n - (n > 0);
  }
  bool full() const { return count > limit; }
};

struct StoringSink {
  std::vector<Vec<3>>& points;
  void vertex(const Vec<3>& x) { points.push_back(x); }
  void run(const Vec<3>& p, const Vec<3>& q, std::size_t n) {
    for (std::size_t k = 1; k < n; ++k) points.push_back(p + (q - p) * (double(k) / double(n)));
  }
  static bool full() { return false; }
};

}  // namespace

PointSet<3> sample_surface(const TriangleMesh& mesh, double spacing, std::size_t max_points) {
  if (!(spacing > 0) || !std::isfinite(spacing))
    throw InputError("--spacing: must be a positive number");
  CountingSink counter{max_points};
  for_each_sample(mesh, spacing, counter);
  if (counter.full())
    throw InputError("--spacing " + format_real(spacing, 6) + " would sample more than " +
                     std::to_string(max_points) + " surface points; raise the spacing");
  if (counter.count == 0) throw InputError("the mesh has no triangles to sample");
  std::vector<Vec<3>> points;
  points.reserve(counter.count);
  StoringSink store{points};
  for_each_sample(mesh, spacing, store);
  return PointSet<3>(std::move(points));
}

TriangleMesh read_triangle_mesh_file(const std::string& path) {
  std::string extension = path.substr(std::min(path.size(), path.rfind('.')));
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (extension != ".stl" && extension != ".obj")
    throw InputError(path + ": expected a .stl or .obj triangle mesh");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open for reading");
  return extension == ".stl" ? read_stl(in, path) : read_obj(in, path);
}

}  // namespace cdf
