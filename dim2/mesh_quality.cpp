#include "dim2/mesh_quality.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cdf {

double polygon_area(const PolygonMesh& mesh, std::size_t polygon) {
  return ring_area(mesh.nodes,
                   std::span(mesh.polygon_nodes)
                       .subspan(mesh.polygon_begin[polygon],
                                mesh.polygon_begin[polygon + 1] - mesh.polygon_begin[polygon]));
}

MeshQuality mesh_quality(const PolygonMesh& mesh) {
  MeshQuality q{HUGE_VAL, 0, HUGE_VAL, 0, 0};
  for (std::size_t p = 0; p < mesh.polygon_count(); ++p) {
    const std::uint32_t b = mesh.polygon_begin[p], e = mesh.polygon_begin[p + 1];
    const std::uint32_t n = e - b;
    q.max_edges_per_polygon = std::max<std::size_t>(q.max_edges_per_polygon, n);
    double perimeter = 0, longest = 0;
    for (std::uint32_t i = 0; i < n; ++i) {
      const Vec<2>& u = mesh.nodes[mesh.polygon_nodes[b + (i + n - 1) % n]];
      const Vec<2>& v = mesh.nodes[mesh.polygon_nodes[b + i]];
      const Vec<2>& w = mesh.nodes[mesh.polygon_nodes[b + (i + 1) % n]];
      const Vec<2> out = w - v, back = u - v;
      double angle = std::atan2(out.x() * back.y() - out.y() * back.x(), out.dot(back));
      if (angle < 0) angle += 2 * std::numbers::pi;
      angle *= 180 / std::numbers::pi;
      q.min_angle = std::min(q.min_angle, angle);
      q.max_angle = std::max(q.max_angle, angle);
      perimeter += out.norm();
      longest = std::max(longest, out.norm());
    }
    const double aspect =
        longest * perimeter / (4 * std::tan(std::numbers::pi / n) * polygon_area(mesh, p));
    q.min_aspect_ratio = std::min(q.min_aspect_ratio, aspect);
    q.max_aspect_ratio = std::max(q.max_aspect_ratio, aspect);
  }
  return q;
}

}  // namespace cdf
