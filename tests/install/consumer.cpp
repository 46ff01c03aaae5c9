// The guide's library example (docs/guide.md), built against the installed package.
#include <core/query.h>
#include <core/refine.h>
#include <dim2/generators.h>

#include <cstdio>

int main() {
  const cdf::PointSet<2> points = cdf::circle_points(cdf::Vec<2>(4, 4), 1, 50);
  cdf::RefineOptions options;
  options.min_leaf = 0.2;  // resolved leaves have a side in (0.1, 0.2]
  options.subsamples = 5;  // dmax2 from 5 x 5 sub-boxes
  const std::vector<double> levels{0, 0.7, 2, 5};
  const cdf::Field<2> field =
      cdf::refine_root_down(points, {cdf::Vec<2>(-2, -2), 12}, options, cdf::CrossesLevel(levels));
  const cdf::Closest c = cdf::closest(field, cdf::Vec<2>(4.1, 5.5));  // nearest: point 12
  std::printf("%zu leaves; at (4.1, 5.5) dist2 = %g, closest point %u\n", field.tree().leaf_count(),
              c.dist2, cdf::index(c.points.front()));
  return c.points.size() == 1 && cdf::index(c.points.front()) == 12 ? 0 : 1;
}
