#include "core/root.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/errors.h"
#include "core/text_fields.h"

namespace cdf {

template <int D>
Cube<D> default_root(const PointSet<D>& points, double max_level) {
  assert(!points.empty());
  const Box<D> b = points.bounds();
  const Vec<D> centre = (b.lo + b.hi) / 2;
  const double extent = (b.hi - b.lo).maxCoeff();
  // A single point (or coincident ones) has no extent: give it a unit cell around it.
  double half = extent > 0 ? 0.55 * extent : 0.5;
  half += max_level;
  Cube<D> root{centre - Vec<D>::Constant(half), 2 * half};
  if (!root.lo.allFinite() || !std::isfinite(root.side) ||
      !(root.lo.array() + root.side).allFinite())
    throw InputError("the points span more than a finite root can hold (extent " +
                     format_real(extent, 6) + ")");
  return root;
}

template <int D>
void require_inside(const PointSet<D>& points, const Cube<D>& root) {
  const Box<D> box = Box<D>::cube(root.lo, root.side);
  const auto outside =
      std::count_if(points.coords().begin(), points.coords().end(), [&](const Vec<D>& p) {
        return (p.array() < box.lo.array()).any() || (p.array() > box.hi.array()).any();
      });
  if (outside > 0)
    throw InputError("--root: " + std::to_string(outside) + " of the " +
                     std::to_string(points.size()) + " surface points lie outside the root");
}

void require_finite_squares(double extent) {
  if (extent > largest_root_side)
    throw InputError("the points span " + format_real(extent, 3) +
                     ", which makes squared distances overflow doubles (at most " +
                     format_real(largest_root_side, 3) + "): scale the points down");
}

void require_normal_squares(double root_side, double finest_leaf, const std::string& what) {
  if (root_side > largest_root_side)
    throw InputError("the root's side, " + format_real(root_side, 3) +
                     ", makes squared distances overflow doubles (at most " +
                     format_real(largest_root_side, 3) + "): scale the points down");
  if (finest_leaf < smallest_leaf)
    throw InputError(what + ", " + format_real(finest_leaf, 3) +
                     ", makes squared distances underflow doubles (at least " +
                     format_real(smallest_leaf, 3) + "): scale the points up");
}

template <int D>
Cube<D> parse_root(const std::string& text) {
  const auto v = parse_real_list(text, "--root");
  if (v.size() != D + 1)
    throw InputError("--root: expected " + std::to_string(D + 1) +
                     " numbers (the lower corner, then the side), got " + std::to_string(v.size()));
  if (!(v[D] > 0))
    throw InputError("--root: the side must be positive, not " + format_real(v[D], 6));
  Cube<D> c;
  for (int i = 0; i < D; ++i) c.lo[i] = v[i];
  c.side = v[D];
  return c;
}

template Cube<2> default_root(const PointSet<2>&, double);
template Cube<3> default_root(const PointSet<3>&, double);
template void require_inside(const PointSet<2>&, const Cube<2>&);
template void require_inside(const PointSet<3>&, const Cube<3>&);
template Cube<2> parse_root(const std::string&);
template Cube<3> parse_root(const std::string&);

}  // namespace cdf
