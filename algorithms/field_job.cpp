#include "algorithms/field_job.h"

#include "core/root.h"
#include "core/surface_out.h"

namespace cdf {

template <int D>
Field<D> build_field(const PointSet<D>& points, const FieldJob<D>& job) {
  if (points.empty()) throw InputError("the point set is empty");
  const double largest = job.levels.empty() ? 0.0 : job.levels.back();
  const Cube<D> root = job.root ? *job.root : default_root(points, largest);
  Field<D> field = [&] {
    switch (job.refinement) {
      case Refinement::levels:
        return refine_root_down(points, root, job.options, CrossesLevel(job.levels));
      case Refinement::objects:
        return refine_root_down(points, root, job.options, SeveralObjects<D>(points));
      case Refinement::short_lists:
        return refine_root_down(points, root, job.options,
                                ManyCandidates<D>(points, job.short_limit));
      case Refinement::voronoi:
        break;
    }
    return refine_root_down(points, root, job.options, SeveralLocations<D>(points));
  }();
  if (job.method == Method::surface_out)
    return compute_surface_out(points, Tree<D>(field.tree()), field.subsamples());
  return field;
}

template Field<2> build_field(const PointSet<2>&, const FieldJob<2>&);
template Field<3> build_field(const PointSet<3>&, const FieldJob<3>&);

}  // namespace cdf
