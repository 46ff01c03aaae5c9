#include <cstdio>
#include <iostream>

#include "algorithms/point_query.h"
#include "apps/command_line.h"
#include "apps/commands.h"
#include "core/errors.h"
#include "core/point_io.h"
#include "core/query.h"
#include "core/root.h"
#include "core/text_fields.h"

namespace cdf::app {
namespace {

constexpr const char* query_usage =
    "usage: cdfmesh query --points FILE [--dim 2|3] [--root X0,Y0[,Z0],SIDE] --at X,Y[,Z]\n"
    "Prints the exact nearest squared distance at the position and every closest point:\n"
    "a CSV row dist2,closest (space-separated 0-based indices). The field is refined only\n"
    "along the path to the position.";

template <int D>
int query(const po::variables_map& vm) {
  const PointSet<D> points = read_points_file<D>(get(vm, "points"));
  const auto at = parse_real_list(get(vm, "at"), "--at");
  if (at.size() != D)
    throw InputError("--at: expected " + std::to_string(D) + " coordinates, got " +
                     std::to_string(at.size()));
  Vec<D> x;
  for (int i = 0; i < D; ++i) x[i] = at[i];
  Cube<D> root = vm.count("root") ? parse_root<D>(get(vm, "root")) : default_root(points, 0);
  if (!Box<D>::cube(root.lo, root.side).contains(x)) {
    // The default root grows to take the position in, so any query inside the data's reach works.
    if (vm.count("root")) throw InputError("--at: the position is outside --root");
    Box<D> b = points.bounds();
    b.lo = b.lo.cwiseMin(x);
    b.hi = b.hi.cwiseMax(x);
    const double side = 1.1 * (b.hi - b.lo).maxCoeff();
    root = Cube<D>{(b.lo + b.hi) / 2 - Vec<D>::Constant(side / 2), side};
  }
  const Closest c = query_point(points, root, x);
  std::printf("dist2,closest\n%.17g,", c.dist2);
  for (std::size_t k = 0; k < c.points.size(); ++k)
    std::printf(k ? " %u" : "%u", index(c.points[k]));
  std::printf("\n");
  return 0;
}

}  // namespace

int run_query(const std::vector<std::string>& args) {
  po::options_description o("query options");
  o.add_options()("points", po::value<std::string>()->required(), "points file")(
      "dim", po::value<std::string>(), "2 (default) or 3")("root", po::value<std::string>(),
                                                           "root cube X0,Y0[,Z0],SIDE")(
      "at", po::value<std::string>()->required(), "the query position X,Y[,Z]");
  po::variables_map vm;
  if (!parse(args, o, vm, query_usage)) return 0;
  return get_dim(vm) == 2 ? query<2>(vm) : query<3>(vm);
}

}  // namespace cdf::app
