#include "algorithms/surface_stats.h"

#include <cmath>
#include <set>

#include "core/text_fields.h"
#include "dim2/mesh_quality.h"

namespace cdf {
namespace {

/// JSON has no infinity: a polygon whose area doubles cannot resolve has an unbounded aspect
/// ratio, written as null.
std::string short_real(double v) {
  return std::isfinite(v) ? format_real(v, 6) : "null";
}

}  // namespace

void write_surface_stats(const SurfaceMesh& r, std::ostream& out) {
  const PolygonMesh& m = r.mesh;
  std::set<std::uint32_t> objects;
  for (std::uint32_t p = 0; p < r.points->size(); ++p) objects.insert(r.points->object(PointId{p}));
  const CorrespondenceKinds kinds = classify_correspondences(m);
  const Repairs& rep = m.repairs;
  out << "{\n  \"surface_points\": " << r.points->size() << ",\n  \"objects\": " << objects.size()
      << ",\n  \"levels\": " << r.levels.size()
      << ",\n  \"leaves\": " << r.field.tree().leaf_count() << ",\n  \"nodes\": " << m.nodes.size()
      << ",\n  \"edges\": " << m.edges.size() << ",\n  \"polygons\": " << m.polygon_count();
  if (m.polygon_count() > 0) {
    const MeshQuality q = mesh_quality(m);
    out << ",\n  \"max_edges_per_polygon\": " << q.max_edges_per_polygon
        << ",\n  \"quality\": {\"min_angle\": " << short_real(q.min_angle)
        << ", \"max_angle\": " << short_real(q.max_angle)
        << ", \"min_aspect_ratio\": " << short_real(q.min_aspect_ratio)
        << ", \"max_aspect_ratio\": " << short_real(q.max_aspect_ratio) << "}";
  } else {
    out << ",\n  \"max_edges_per_polygon\": 0,\n  \"quality\": null";
  }
  out << ",\n  \"correspondences\": {\"1-1\": " << kinds.one_to_one << ", \"2-1\": " << kinds.shock
      << ", \"1-2\": " << kinds.fan << ", \"to_merged\": " << kinds.to_merged
      << ", \"vanishing_fronts\": " << r.search.vanishing
      << ", \"unmatched\": " << r.search.unmatched << "}"
      << ",\n  \"collapsed\": " << r.collapsed
      << ",\n  \"repairs\": {\"coincident\": " << rep.coincident
      << ", \"crossing\": " << rep.crossing << ", \"hanging\": " << rep.hanging
      << ", \"bridge\": " << rep.bridge << ", \"pinch\": " << rep.pinch
      << ", \"sliver\": " << rep.sliver << ", \"hole\": " << rep.hole
      << ", \"island\": " << rep.island << ", \"isolated\": " << rep.isolated
      << ", \"total\": " << rep.total() << "}"
      << ",\n  \"seconds\": ";
  write_seconds_json(r.seconds, out);
  out << "\n}\n";
}

}  // namespace cdf
