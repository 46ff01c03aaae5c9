#include <iostream>

#include "algorithms/voronoi_edges_3d.h"
#include "algorithms/voronoi_mesh.h"
#include "apps/command_line.h"
#include "apps/commands.h"
#include "apps/write_voronoi.h"
#include "core/errors.h"
#include "core/point_io.h"
#include "core/root.h"
#include "core/text_fields.h"
#include "dim2/poly_io.h"

namespace cdf::app {
namespace {

constexpr const char* voronoi_usage =
    "usage: cdfmesh voronoi --points FILE [--dim 2] [--poly FILE] [--root X0,Y0,SIDE]\n"
    "                       --out-edges FILE [--out-svg FILE [--svg-quadtree]]\n"
    "                       [--out-vtu FILE] [--out-stats FILE] [--max-leaves N]\n"
    "       cdfmesh voronoi --points FILE --dim 3 [--root X0,Y0,Z0,SIDE] --out-edges FILE\n"
    "                       [--out-vtu FILE] [--out-stats FILE] [--max-leaves N]\n"
    "                       [--method octree|incremental]\n"
    "Voronoi-dual meshing (thesis 4.2): the exact Delaunay triangulation of the sites, found\n"
    "by an adaptive search for Voronoi edges. With --poly, oriented boundary segments (the\n"
    "domain on their left) make holes, blocked by ghost points; .poly vertices at a site's\n"
    "position are that site, others are new sites numbered after the points. In 3D (thesis\n"
    "6.2), the exact Delaunay edges and tetrahedra of the sites, from the octree's search\n"
    "(default) or by incremental insertion (the baseline; the same result).";

std::size_t max_leaves(const po::variables_map& vm) {
  return std::size_t(get_whole(vm, "max-leaves", 1L << 26, 1, 1L << 31));
}

/// The 3D edges (thesis 6.2): no holes or pictures in space.
int run_voronoi_3d(const po::variables_map& vm) {
  for (const char* planar : {"poly", "out-svg", "svg-quadtree"})
    if (vm.count(planar))
      throw InputError(std::string("--") + planar + ": not available with --dim 3");
  VoronoiJob3d job;
  if (vm.count("root")) job.root = parse_root<3>(get(vm, "root"));
  job.max_leaves = max_leaves(vm);
  const std::string method = vm.count("method") ? get(vm, "method") : "octree";
  if (method != "octree" && method != "incremental")
    throw InputError("--method: expected octree or incremental, got " + quote_input(method));
  job.method = method == "octree" ? Voronoi3dMethod::octree : Voronoi3dMethod::incremental;
  const PointSet<3> points = read_points_file<3>(get(vm, "points"));
  Progress progress("voronoi");
  job.progress = [&](std::size_t n) { progress(n); };
  const VoronoiEdges3d mesh = voronoi_edges_3d(points.coords(), job);
  progress.finish(mesh.leaves);
  write_voronoi(
      mesh, points.coords(),
      {get(vm, "out-edges"), "", get(vm, "out-vtu"), get(vm, "out-stats"), false, std::nullopt});
  std::cout << voronoi_summary(mesh) << " -> " << get(vm, "out-edges") << "\n";
  return 0;
}

}  // namespace

int run_voronoi(const std::vector<std::string>& args) {
  po::options_description o("voronoi options");
  o.add_options()("points", po::value<std::string>()->required(), "sites file")(
      "dim", po::value<std::string>(), "2 (default) or 3")(
      "poly", po::value<std::string>(), "Triangle .poly file of oriented hole boundaries")(
      "root", po::value<std::string>(), "root X0,Y0[,Z0],SIDE (default: around the sites)")(
      "out-edges", po::value<std::string>()->required(), "Delaunay edges CSV (i,j)")(
      "out-svg", po::value<std::string>(), "picture of sites, ghosts and edges")(
      "svg-quadtree", "with --out-svg: draw the quadtree's leaves too")(
      "out-vtu", po::value<std::string>(), "triangles (3D: tetrahedra) as a VTK unstructured grid")(
      "out-stats", po::value<std::string>(), "counts and seconds per phase (JSON)")(
      "max-leaves", po::value<std::string>(), "fail beyond this many leaves (67108864)")(
      "method", po::value<std::string>(), "3D: octree (default) or incremental");
  po::variables_map vm;
  if (!parse(args, o, vm, voronoi_usage)) return 0;
  if (get_dim(vm) == 3) return run_voronoi_3d(vm);
  if (vm.count("method")) throw InputError("--method: only with --dim 3");
  VoronoiJob job;
  if (vm.count("root")) job.root = parse_root<2>(get(vm, "root"));
  job.max_leaves = max_leaves(vm);
  const PointSet<2> points = read_points_file<2>(get(vm, "points"));
  std::vector<Vec<2>> sites(points.coords().begin(), points.coords().end());
  const VoronoiInput input = vm.count("poly")
                                 ? with_boundary(std::move(sites), read_poly_file(get(vm, "poly")))
                                 : VoronoiInput{std::move(sites), {}};
  job.segments = input.segments;
  Progress progress("voronoi");
  job.progress = [&](std::size_t n) { progress(n); };
  const VoronoiMesh mesh = mesh_voronoi(input.sites, job);
  progress.finish(mesh.tree.leaf_count());
  write_voronoi(mesh, input,
                {get(vm, "out-edges"), get(vm, "out-svg"), get(vm, "out-vtu"), get(vm, "out-stats"),
                 vm.count("svg-quadtree") > 0, std::nullopt});
  if (mesh.counts.missing_segments)
    std::cerr << "cdfmesh voronoi: warning: " << mesh.counts.missing_segments
              << " boundary segments are no Delaunay edge (sites too near them)\n";
  std::cout << voronoi_summary(mesh) << " -> " << get(vm, "out-edges") << "\n";
  return 0;
}

}  // namespace cdf::app
