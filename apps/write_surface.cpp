#include "apps/write_surface.h"

#include <cmath>
#include <filesystem>

#include "algorithms/surface_stats.h"
#include "apps/staged_output.h"
#include "core/errors.h"
#include "core/query.h"
#include "core/text_fields.h"
#include "dim2/mesh_io.h"
#include "dim2/mesh_svg.h"

namespace cdf::app {

void write_surface(const SurfaceMesh& result, const std::string& dir,
                   const std::optional<Box<2>>& window) {
  const std::filesystem::path d = dir;
  std::error_code ec;
  std::filesystem::create_directories(d, ec);
  if (ec) throw InputError(dir + ": cannot create: " + ec.message());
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

Box<2> parse_window(const std::string& text) {
  const std::vector<double> v = parse_real_list(text, "--window");
  if (v.size() != 4) throw InputError("--window: expected X0,Y0,X1,Y1, got '" + text + "'");
  if (!(v[0] < v[2] && v[1] < v[3]))
    throw InputError("--window: needs X0 < X1 and Y0 < Y1, got '" + text + "'");
  return {Vec<2>(v[0], v[1]), Vec<2>(v[2], v[3])};
}

}  // namespace cdf::app
