// The circumcentre's exact comparisons against a rational oracle: on planes through the
// rounded circumcentre and one ulp either side, for random tetrahedra, slivers (where double
// precision cannot decide) and lattice tetrahedra whose circumcentre is exactly representable.
#include "dim3/voronoi_vertices.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <boost/multiprecision/cpp_int.hpp>
#include <cmath>
#include <random>

#include "core/robust_predicates.h"

namespace cdf {
namespace {

using Rational = boost::multiprecision::cpp_rational;

/// The circumcentre in exact arithmetic: Cramer's rule on 2 (p_i - p_3) . c = |p_i|^2 - |p_3|^2.
std::array<Rational, 3> exact_circumcentre(const std::array<Vec<3>, 4>& t) {
  std::array<std::array<Rational, 4>, 3> m;
  for (int i = 0; i < 3; ++i) {
    Rational rhs = 0;
    for (int a = 0; a < 3; ++a) {
      m[i][a] = 2 * (Rational(t[i][a]) - Rational(t[3][a]));
      rhs += Rational(t[i][a]) * Rational(t[i][a]) - Rational(t[3][a]) * Rational(t[3][a]);
    }
    m[i][3] = rhs;
  }
  const auto det3 = [](const std::array<std::array<Rational, 3>, 3>& a) {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
           a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  };
  std::array<std::array<Rational, 3>, 3> a;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a[i][j] = m[i][j];
  const Rational d = det3(a);
  std::array<Rational, 3> c;
  for (int k = 0; k < 3; ++k) {
    auto b = a;
    for (int i = 0; i < 3; ++i) b[i][k] = m[i][3];
    c[k] = det3(b) / d;
  }
  return c;
}

void expect_exact_sides(std::array<Vec<3>, 4> t) {
  if (orient(t[0], t[1], t[2], t[3]) < 0) std::swap(t[0], t[1]);
  ASSERT_GT(orient(t[0], t[1], t[2], t[3]), 0);
  const Circumcentre centre(t);
  const std::array<Rational, 3> exact = exact_circumcentre(t);
  for (int axis = 0; axis < 3; ++axis) {
    const double near = exact[axis].convert_to<double>();
    for (const double bound :
         {std::nextafter(near, -INFINITY), near, std::nextafter(near, INFINITY)}) {
      const Rational diff = exact[axis] - Rational(bound);
      ASSERT_EQ(centre.side(axis, bound), diff > 0 ? 1 : (diff < 0 ? -1 : 0)) << axis;
    }
  }
}

TEST(Circumcentre, SidesAreExactOnRandomTetrahedraAndSlivers) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto point = [&] { return Vec<3>(u(rng), u(rng), u(rng)); };
  for (int k = 0; k < 300; ++k) expect_exact_sides({point(), point(), point(), point()});
  for (int k = 0; k < 300; ++k) {
    // Nearly co-planar: the fourth vertex a tiny height above the others' plane.
    const Vec<3> a = point(), b = point(), c = point();
    const Vec<3> d = (a + b + c) / 3 + std::ldexp(1.0, -30 - k % 20) * (b - a).cross(c - a);
    expect_exact_sides({a, b, c, d});
  }
}

TEST(Circumcentre, ExactlyOnABoxFaceIsInTheClosedBox) {
  // The corner tetrahedron of the unit cube has its circumcentre at (1/2, 1/2, 1/2).
  const std::array<Vec<3>, 4> t{Vec<3>(1, 0, 0), Vec<3>(0, 1, 0), Vec<3>(0, 0, 1), Vec<3>(0, 0, 0)};
  expect_exact_sides(t);
  const Circumcentre c(t);
  EXPECT_TRUE(c.in({Vec<3>::Constant(0.5), Vec<3>::Constant(1)}));
  EXPECT_TRUE(c.in({Vec<3>::Constant(0), Vec<3>::Constant(0.5)}));
  EXPECT_FALSE(c.in({Vec<3>::Constant(std::nextafter(0.5, 1.0)), Vec<3>::Constant(1)}));
  EXPECT_FALSE(c.in({Vec<3>(0, 0, 0), Vec<3>(1, 1, std::nextafter(0.5, 0.0))}));
}

}  // namespace
}  // namespace cdf
