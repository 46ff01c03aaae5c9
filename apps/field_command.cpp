#include <iostream>

#include "algorithms/field_job.h"
#include "apps/command_line.h"
#include "apps/commands.h"
#include "apps/spatial_input.h"
#include "apps/write_field.h"
#include "core/errors.h"
#include "core/levels.h"
#include "core/point_io.h"
#include "core/root.h"

namespace cdf::app {
namespace {

constexpr const char* field_usage =
    "usage: cdfmesh field --points FILE [--dim 2|3] [--root X0,Y0[,Z0],SIDE] --min-leaf H\n"
    "       (3D: --points FILE | --mesh FILE.stl|FILE.obj [--spacing S])\n"
    "                     [--refine levels|voronoi|objects|short] [--levels SPEC]\n"
    "                     [--subsamples N] [--narrow] [--method root-down|surface-out]\n"
    "                     --out-leaves FILE [--out-vtu FILE] [--out-svg FILE]\n"
    "                     [--out-vdb FILE [--vdb-half-width W]]\n"
    "                     [--max-leaves N] [--max-depth L] [--short K]\n"
    "Builds the correspondence distance field of the points and writes its leaves.";

template <int D>
PointSet<D> read_input(const po::variables_map& vm) {
  if constexpr (D == 3) {
    return read_spatial_points(vm, get_real(vm, "min-leaf", 0));
  } else {
    for (const char* spatial : {"mesh", "spacing"})
      if (vm.count(spatial)) throw InputError(std::string("--") + spatial + ": only with --dim 3");
    if (!vm.count("points")) throw InputError("the option '--points' is required but missing");
    return read_points_file<2>(get(vm, "points"));
  }
}

template <int D>
int field(const po::variables_map& vm) {
  const std::string path = vm.count("points") ? get(vm, "points") : get(vm, "mesh");
  const PointSet<D> points = read_input<D>(vm);
  FieldJob<D> job;
  const std::string refine = get(vm, "refine", vm.count("levels") ? "levels" : "voronoi");
  if (refine == "levels") {
    if (!vm.count("levels")) throw InputError("--refine levels needs --levels");
    job.refinement = Refinement::levels;
  } else if (refine == "voronoi") {
    job.refinement = Refinement::voronoi;
  } else if (refine == "objects") {
    if (!points.has_objects())
      throw InputError(path + ": --refine objects needs an object id column");
    job.refinement = Refinement::objects;
  } else if (refine == "short") {
    job.refinement = Refinement::short_lists;
    job.short_limit = std::size_t(get_whole(vm, "short", 8, 1, 1 << 20));
  } else {
    throw InputError("--refine: must be levels, voronoi, objects or short, not " + refine);
  }
  if (vm.count("levels")) job.levels = parse_levels(get(vm, "levels"));
  const std::string method = get(vm, "method", "root-down");
  if (method != "root-down" && method != "surface-out")
    throw InputError("--method: must be root-down or surface-out, not " + method);
  job.method = method == "root-down" ? Method::root_down : Method::surface_out;
  job.options.narrow = vm.count("narrow") > 0;
  if (job.options.narrow && job.method == Method::surface_out)
    throw InputError("--narrow: only with --method root-down (surface-out keeps the full lists)");
  if (vm.count("root")) job.root = parse_root<D>(get(vm, "root"));
  job.options.min_leaf = get_real(vm, "min-leaf", 0);
  job.options.subsamples = int(get_whole(vm, "subsamples", 1, 1, 64));
  job.options.max_leaves = std::size_t(get_whole(vm, "max-leaves", 1L << 26, 1, 1L << 31));
  job.options.max_depth = int(get_whole(vm, "max-depth", -1, -1, Tree<D>::max_depth));
  Progress progress("refining");
  job.options.progress = [&](std::size_t n) { progress(n); };
  const Field<D> f = build_field(points, job);
  progress.finish(f.tree().leaf_count());
  FieldOutputs out{get(vm, "out-leaves"),
                   get(vm, "out-vtu"),
                   get(vm, "out-svg"),
                   get(vm, "out-vdb"),
                   job.levels.empty() ? std::vector<double>{0} : job.levels,
                   get_real(vm, "vdb-half-width", 3)};
  if (!(out.vdb_half_width > 0)) throw InputError("--vdb-half-width: must be positive");
  write_field(f, out);
  return 0;
}

}  // namespace

int run_field(const std::vector<std::string>& args) {
  po::options_description o("field options");
  o.add_options()("points", po::value<std::string>(), "points file")(
      "mesh", po::value<std::string>(), "with --dim 3: STL or OBJ triangle mesh")(
      "spacing", po::value<std::string>(), "with --mesh: sample spacing (default: --min-leaf)")(
      "dim", po::value<std::string>(), "2 (default) or 3")(
      "root", po::value<std::string>(),
      "root cube X0,Y0[,Z0],SIDE (default: the points' bounding cube grown by 10% and the "
      "largest level)")("min-leaf", po::value<std::string>()->required(),
                        "a leaf holding the feature is split while its side exceeds H")(
      "refine", po::value<std::string>(),
      "feature: levels (default with --levels), voronoi (default), objects, short")(
      "levels", po::value<std::string>(), "D1,D2,... or geom:FIRST,GROWTH,COUNT")(
      "short", po::value<std::string>(), "with --refine short: most candidates a leaf keeps (8)")(
      "subsamples", po::value<std::string>(),
      "sub-boxes per axis for the dmax2 bound (1, the loose bound)")(
      "narrow", "keep of each leaf's candidates only those that can be nearest somewhere in it")(
      "method", po::value<std::string>(), "root-down (default) or surface-out")(
      "max-leaves", po::value<std::string>(), "fail beyond this many leaves (67108864)")(
      "max-depth", po::value<std::string>(), "deepest level a split may make (31 in 2D, 21 in 3D)")(
      "out-leaves", po::value<std::string>()->required(), "leaves CSV")(
      "out-vtu", po::value<std::string>(), "leaves as VTK cells")(
      "out-svg", po::value<std::string>(), "2D picture of the quadtree")(
      "out-vdb", po::value<std::string>(),
      "3D: OpenVDB grid of the distance, voxels the finest leaf, in a band about the levels")(
      "vdb-half-width", po::value<std::string>(), "with --out-vdb: band half-width in voxels (3)");
  po::variables_map vm;
  if (!parse(args, o, vm, field_usage)) return 0;
  return get_dim(vm) == 2 ? field<2>(vm) : field<3>(vm);
}

}  // namespace cdf::app
