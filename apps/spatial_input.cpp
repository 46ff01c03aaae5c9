#include "apps/spatial_input.h"

#include "core/errors.h"
#include "core/point_io.h"
#include "dim3/triangle_mesh.h"

namespace cdf::app {

PointSet<3> read_spatial_points(const po::variables_map& vm, double default_spacing) {
  if (vm.count("points") + vm.count("mesh") != 1)
    throw InputError("--dim 3: give exactly one of --points and --mesh");
  if (vm.count("spacing") && !vm.count("mesh")) throw InputError("--spacing: only with --mesh");
  if (vm.count("points")) return read_points_file<3>(get(vm, "points"));
  return sample_surface(read_triangle_mesh_file(get(vm, "mesh")),
                        get_real(vm, "spacing", default_spacing));
}

}  // namespace cdf::app
