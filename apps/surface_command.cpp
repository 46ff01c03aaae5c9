#include <iostream>

#include "algorithms/surface_mesh.h"
#include "apps/command_line.h"
#include "apps/commands.h"
#include "apps/spatial_input.h"
#include "apps/write_surface.h"
#include "core/errors.h"
#include "core/levels.h"
#include "core/point_io.h"
#include "core/root.h"
#include "core/text_fields.h"
#include "dim2/image_surface.h"
#include "dim2/poly_io.h"
#include "dim3/offset_surfaces.h"

namespace cdf::app {
namespace {

constexpr const char* surface_usage =
    "usage: cdfmesh surface (--points FILE | --poly FILE [--per-segment N] |\n"
    "                        --image FILE.png [--threshold T] [--thick])\n"
    "                       --levels SPEC --min-leaf H [--subsamples N]\n"
    "                       [--merge interior,between] [--collapse TOL] [--root X0,Y0,SIDE]\n"
    "                       [--window X0,Y0,X1,Y1] [--max-leaves N] --out DIR\n"
    "       cdfmesh surface --dim 3 (--points FILE | --mesh FILE.stl|FILE.obj [--spacing S])\n"
    "                       --levels SPEC --min-leaf H [--subsamples N]\n"
    "                       [--root X0,Y0,Z0,SIDE] [--max-leaves N] --out DIR\n"
    "Surface-oriented meshing (thesis 4.1): offset contours, normal correspondences, merged\n"
    "regions and polygons, written as nodes/edges/polygons CSV, mesh.vtu, mesh.msh, figure.svg\n"
    "and stats.json in DIR. In 3D (thesis 6.1), the offset surfaces as points joined across\n"
    "octree faces: nodes.csv (x,y,z,level), edges.csv, surface.vtu and stats.json in DIR.";

MergeKinds parse_merge(const std::string& text) {
  MergeKinds kinds;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string kind = text.substr(at, comma - at);
    if (kind == "interior") {
      kinds.interior = true;
    } else if (kind == "between") {
      kinds.between = true;
    } else {
      throw InputError("--merge: expected interior, between or both, not " + quote_input(kind));
    }
    at = comma + 1;
  }
  return kinds;
}

Surface read_surface(const po::variables_map& vm) {
  const int sources = int(vm.count("points") + vm.count("poly") + vm.count("image"));
  if (sources != 1) throw InputError("give exactly one of --points, --poly and --image");
  if (vm.count("points")) return {read_points_file<2>(get(vm, "points")), {}};
  if (vm.count("poly")) {
    const int per_segment = int(get_whole(vm, "per-segment", 1, 1, 1 << 20));
    return poly_surface(read_poly_file(get(vm, "poly")), per_segment);
  }
  ImageSurfaceOptions options;
  options.threshold = int(get_whole(vm, "threshold", -1, 0, 255));
  options.thick = vm.count("thick") > 0;
  const std::string path = get(vm, "image");
  return image_surface(read_png(path), options, path);
}

/// The options the 2D mesher and the 3D point generation share.
template <int D, class Job>
void read_level_options(const po::variables_map& vm, Job& job) {
  job.levels = parse_levels(get(vm, "levels"));
  job.min_leaf = get_real(vm, "min-leaf", 0);
  job.subsamples = int(get_whole(vm, "subsamples", 5, 1, 64));
  if (vm.count("root")) job.root = parse_root<D>(get(vm, "root"));
  job.max_leaves = std::size_t(get_whole(vm, "max-leaves", 1L << 26, 1, 1L << 31));
}

/// 3D point generation (thesis 6.1): the offset surfaces of points or a sampled triangle mesh.
int run_surface_3d(const po::variables_map& vm) {
  for (const char* planar :
       {"poly", "per-segment", "image", "threshold", "thick", "merge", "collapse", "window"})
    if (vm.count(planar))
      throw InputError(std::string("--") + planar + ": not available with --dim 3");
  OffsetSurfaceJob job;
  read_level_options<3>(vm, job);
  const PointSet<3> points = read_spatial_points(vm, job.min_leaf);
  Progress progress("offset surfaces");
  job.progress = [&](std::size_t n) { progress(n); };
  const OffsetSurfaces result = offset_surfaces(points, job);
  progress.finish(result.field.tree().leaf_count());
  write_surface(result, get(vm, "out"));
  std::cout << result.points->size() << " surface points, " << result.field.tree().leaf_count()
            << " leaves, " << result.nodes.size() << " nodes, " << result.edges.size()
            << " edges -> " << get(vm, "out") << "\n";
  return 0;
}

}  // namespace

int run_surface(const std::vector<std::string>& args) {
  po::options_description o("surface options");
  o.add_options()("dim", po::value<std::string>(), "2 (default) or 3")(
      "points", po::value<std::string>(), "surface points file (optional object column)")(
      "mesh", po::value<std::string>(), "with --dim 3: STL or OBJ triangle mesh")(
      "spacing", po::value<std::string>(), "with --mesh: sample spacing (default: --min-leaf)")(
      "poly", po::value<std::string>(), "Triangle .poly file of boundary segments")(
      "per-segment", po::value<std::string>(), "with --poly: points per segment (1: each start)")(
      "image", po::value<std::string>(), "PNG image; objects are the dark pixels")(
      "threshold", po::value<std::string>(), "with --image: grey value 0..255 (default: Otsu's)")(
      "thick", "with --image: also sample the object pixels (viscous spacing)")(
      "levels", po::value<std::string>()->required(), "D1,D2,... or geom:FIRST,GROWTH,COUNT")(
      "min-leaf", po::value<std::string>()->required(), "leaf size at the levels")(
      "subsamples", po::value<std::string>(), "sub-boxes per axis for node coordinates (5)")(
      "merge", po::value<std::string>(), "merged regions: interior, between or interior,between")(
      "collapse", po::value<std::string>(), "collapse edges shorter than TOL (0: none)")(
      "root", po::value<std::string>(), "root X0,Y0[,Z0],SIDE (default: around the surface)")(
      "window", po::value<std::string>(), "figure.svg shows only X0,Y0,X1,Y1")(
      "max-leaves", po::value<std::string>(), "fail beyond this many leaves (67108864)")(
      "out", po::value<std::string>()->required(), "output directory (created if missing)");
  po::variables_map vm;
  if (!parse(args, o, vm, surface_usage)) return 0;
  if (get_dim(vm) == 3) return run_surface_3d(vm);
  for (const char* spatial : {"mesh", "spacing"})
    if (vm.count(spatial)) throw InputError(std::string("--") + spatial + ": only with --dim 3");
  SurfaceJob job;
  read_level_options<2>(vm, job);
  if (vm.count("merge")) job.merge = parse_merge(get(vm, "merge"));
  job.collapse = get_real(vm, "collapse", 0);
  if (job.collapse < 0) throw InputError("--collapse: must not be negative");
  std::optional<Box<2>> window;
  if (vm.count("window")) window = parse_window(get(vm, "window"));
  const Surface surface = read_surface(vm);
  Progress progress("meshing");
  job.progress = [&](std::size_t n) { progress(n); };
  const SurfaceMesh result = mesh_surface(surface, job);
  progress.finish(result.field.tree().leaf_count());
  write_surface(result, get(vm, "out"), window);
  std::cout << result.points->size() << " surface points, " << result.mesh.nodes.size()
            << " nodes, " << result.mesh.polygon_count() << " polygons, "
            << result.mesh.repairs.total() << " repairs -> " << get(vm, "out") << "\n";
  return 0;
}

}  // namespace cdf::app
