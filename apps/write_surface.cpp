#include "apps/write_surface.h"

#include <cmath>
#include <filesystem>

#include "algorithms/surface_stats.h"
#include "apps/staged_output.h"
#include "core/edges_io.h"
#include "core/errors.h"
#include "core/query.h"
#include "core/stopwatch.h"
#include "core/text_fields.h"
#include "dim2/mesh_io.h"
#include "dim2/mesh_svg.h"
#include "dim3/offset_surface_io.h"

namespace cdf::app {

namespace {

std::filesystem::path output_directory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir + ": cannot create: " + ec.message());
  return dir;
}

void write_offset_stats(const OffsetSurfaces& s, std::ostream& out) {
  std::vector<std::size_t> per_level(s.levels.size(), 0);
  for (const int level : s.level) ++per_level[std::size_t(level)];
  out << "{\n  \"surface_points\": " << s.points->size()
      << ",\n  \"leaves\": " << s.field.tree().leaf_count()
      << ",\n  \"candidates\": " << s.field.candidate_count() << ",\n  \"levels\": [";
  for (std::size_t k = 0; k < s.levels.size(); ++k)
    out << (k ? ", " : "") << real_text(s.levels[k]);
  out << "],\n  \"nodes\": " << s.nodes.size() << ",\n  \"nodes_per_level\": [";
  for (std::size_t k = 0; k < per_level.size(); ++k) out << (k ? ", " : "") << per_level[k];
  out << "],\n  \"edges\": " << s.edges.size() << ",\n  \"seconds\": ";
  write_seconds_json(s.seconds, out);
  out << "\n}\n";
}

}  // namespace

void write_surface(const SurfaceMesh& result, const std::string& dir,
                   const std::optional<Box<2>>& window) {
  const std::filesystem::path d = output_directory(dir);
  std::vector<double> wall;
  for (const Vec<2>& x : result.mesh.nodes)
    wall.push_back(std::sqrt(nearest_dist2(result.field, x)));
  StagedOutput staged;
  const auto at = [&](const char* name) -> std::ostream& {
    return staged.open((d / name).string());
  };
  write_nodes_csv(result.mesh, at("nodes.csv"));
  write_edges_csv(result.mesh, at("edges.csv"));
  write_polygons_csv(result.mesh, at("polygons.csv"));
  write_mesh_vtu(result.mesh, wall, at("mesh.vtu"));
  write_mesh_msh(result.mesh, at("mesh.msh"));
  write_mesh_svg(result.field, result.mesh, window, at("figure.svg"));
  write_surface_stats(result, at("stats.json"));
  staged.commit();
}

void write_surface(const OffsetSurfaces& result, const std::string& dir) {
  const std::filesystem::path d = output_directory(dir);
  StagedOutput staged;
  const auto at = [&](const char* name) -> std::ostream& {
    return staged.open((d / name).string());
  };
  write_offset_nodes_csv(result, at("nodes.csv"));
  write_edges_csv(result.edges, at("edges.csv"));
  write_offset_surfaces_vtu(result, at("surface.vtu"));
  write_offset_stats(result, at("stats.json"));
  staged.commit();
}

Box<2> parse_window(const std::string& text) {
  const std::vector<double> v = parse_real_list(text, "--window");
  if (v.size() != 4) throw InputError("--window: expected X0,Y0,X1,Y1, got " + quote_input(text));
  if (!(v[0] < v[2] && v[1] < v[3]))
    throw InputError("--window: needs X0 < X1 and Y0 < Y1, got " + quote_input(text));
  return {Vec<2>(v[0], v[1]), Vec<2>(v[2], v[3])};
}

}  // namespace cdf::app
