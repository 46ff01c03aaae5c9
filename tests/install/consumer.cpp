// Builds a field through the installed headers and library and checks one query.
#include <core/query.h>
#include <core/refine.h>

#include <cstdio>

int main() {
  const cdf::PointSet<2> points({cdf::Vec<2>(0, 0), cdf::Vec<2>(1, 0)});
  cdf::RefineOptions options;
  options.min_leaf = 0.01;
  const auto field = cdf::refine_root_down(points, {cdf::Vec<2>(-1, -1), 3}, options,
                                           cdf::SeveralLocations<2>(points));
  const auto c = cdf::closest(field, cdf::Vec<2>(0.5, 0));
  std::printf("%zu leaves, dist2 %g, %zu closest\n", field.tree().leaf_count(), c.dist2,
              c.points.size());
  return c.dist2 == 0.25 && c.points.size() == 2 ? 0 : 1;
}
