#include "apps/write_voronoi.h"

#include <ostream>

#include "apps/staged_output.h"
#include "core/edges_io.h"
#include "dim2/voronoi_io.h"
#include "dim3/tetrahedra_vtu.h"

namespace cdf::app {

void write_voronoi(const VoronoiMesh& mesh, const VoronoiInput& input, const VoronoiPaths& paths) {
  StagedOutput staged;
  if (!paths.edges.empty()) write_edges_csv(mesh.edges, staged.open(paths.edges));
  if (!paths.vtu.empty()) write_triangles_vtu(input.sites, mesh.triangles, staged.open(paths.vtu));
  if (!paths.svg.empty()) {
    const auto ghosts = mesh.points->coords().subspan(mesh.site_count);
    const VoronoiPicture picture{input.sites, ghosts, mesh.edges, input.segments,
                                 paths.svg_quadtree ? &mesh.tree : nullptr};
    write_voronoi_svg(picture, paths.window ? *paths.window : mesh.tree.root_box(),
                      staged.open(paths.svg));
  }
  if (!paths.stats.empty()) {
    std::ostream& out = staged.open(paths.stats);
    const VoronoiCounts& c = mesh.counts;
    out << "{\n  \"sites\": " << input.sites.size() << ",\n  \"duplicates\": " << c.duplicates
        << ",\n  \"ghosts\": " << c.ghosts << ",\n  \"leaves\": " << mesh.tree.leaf_count()
        << ",\n  \"pair_tests\": " << c.pair_tests
        << ",\n  \"triangulated_leaves\": " << c.triangulated_leaves
        << ",\n  \"outside_sites\": " << c.outside_sites << ",\n  \"edges\": " << mesh.edges.size()
        << ",\n  \"triangles\": " << mesh.triangles.size()
        << ",\n  \"boundary_segments\": " << input.segments.size()
        << ",\n  \"missing_segments\": " << c.missing_segments
        << ",\n  \"hole_triangles\": " << c.hole_triangles << ",\n  \"seconds\": ";
    write_seconds_json(mesh.seconds, out);
    out << "\n}\n";
  }
  staged.commit();
}

void write_voronoi(const VoronoiEdges3d& mesh, std::span<const Vec<3>> sites,
                   const VoronoiPaths& paths) {
  StagedOutput staged;
  if (!paths.edges.empty()) write_edges_csv(mesh.edges, staged.open(paths.edges));
  if (!paths.vtu.empty()) write_tetrahedra_vtu(sites, mesh.tetrahedra, staged.open(paths.vtu));
  if (!paths.stats.empty()) {
    std::ostream& out = staged.open(paths.stats);
    out << "{\n  \"sites\": " << sites.size() << ",\n  \"duplicates\": " << mesh.duplicates
        << ",\n  \"leaves\": " << mesh.leaves
        << ",\n  \"triangulated_leaves\": " << mesh.triangulated_leaves
        << ",\n  \"shared_sites\": " << mesh.shared_sites << ",\n  \"edges\": " << mesh.edges.size()
        << ",\n  \"tetrahedra\": " << mesh.tetrahedra.size() << ",\n  \"seconds\": ";
    write_seconds_json(mesh.seconds, out);
    out << "\n}\n";
  }
  staged.commit();
}

std::string voronoi_summary(const VoronoiEdges3d& mesh) {
  std::string s = std::to_string(mesh.site_count) + " sites, " + std::to_string(mesh.edges.size()) +
                  " edges, " + std::to_string(mesh.tetrahedra.size()) + " tetrahedra";
  if (mesh.duplicates) s += ", " + std::to_string(mesh.duplicates) + " duplicates merged";
  return s;
}

std::string voronoi_summary(const VoronoiMesh& mesh) {
  std::string s = std::to_string(mesh.site_count) + " sites, " +
                  std::to_string(mesh.counts.ghosts) + " ghosts, " +
                  std::to_string(mesh.tree.leaf_count()) + " leaves, " +
                  std::to_string(mesh.edges.size()) + " edges, " +
                  std::to_string(mesh.triangles.size()) + " triangles";
  if (mesh.counts.duplicates)
    s += ", " + std::to_string(mesh.counts.duplicates) + " duplicates merged";
  return s;
}

}  // namespace cdf::app
