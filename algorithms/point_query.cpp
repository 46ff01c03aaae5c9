#include "algorithms/point_query.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/refine.h"
#include "core/root.h"

namespace cdf {

template <int D>
Closest query_point(const PointSet<D>& points, const Cube<D>& root,
                    const std::type_identity_t<Vec<D>>& x, std::size_t short_limit) {
  if (!x.allFinite()) throw InputError("query: the position is not finite");
  RefineOptions options;
  require_normal_squares(root.side, root.side, "the root's side");
  // As deep as the tree and the doubles allow: the answer comes from the candidates, exact at
  // any depth.
  options.min_leaf = std::max(
      {std::ldexp(root.side, -Tree<D>::max_depth), finest_leaf_at(magnitude(root)), smallest_leaf});
  const ManyCandidates<D> many(points, short_limit);
  const auto toward_x = [&](const CellView<D>& v) {
    return v.tree.box(v.node).contains(x) && many(v);
  };
  const Field<D> field = refine_root_down(points, root, options, toward_x);
  return closest(field, x);
}

template Closest query_point(const PointSet<2>&, const Cube<2>&, const Vec<2>&, std::size_t);
template Closest query_point(const PointSet<3>&, const Cube<3>&, const Vec<3>&, std::size_t);

}  // namespace cdf
