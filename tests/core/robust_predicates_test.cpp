// Orientation and in-sphere signs against an exact rational oracle, in 2D and 3D, on random,
// degenerate (lattice), nearly degenerate and badly scaled inputs.
#include "core/robust_predicates.h"

#include <gtest/gtest.h>

// GCC 12 reports a false maybe-uninitialized inside Boost.Multiprecision's limb storage.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/multiprecision/cpp_int.hpp>
#pragma GCC diagnostic pop
#include <cmath>
#include <random>

#include "core/exact_sign.h"
#include "tests/point_sets.h"

namespace cdf::test {
namespace {

using Rational = boost::multiprecision::cpp_rational;  // built from a double exactly

template <class T>
class RobustPredicatesTest : public ::testing::Test {};
TYPED_TEST_SUITE(RobustPredicatesTest, BothDims);

/// Determinant by Gaussian elimination over the rationals: a different algorithm from the
/// predicates' Laplace expansion in integers.
Rational det(std::vector<std::vector<Rational>> m) {
  const std::size_t n = m.size();
  Rational d = 1;
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t pivot = c;
    while (pivot < n && m[pivot][c] == 0) ++pivot;
    if (pivot == n) return 0;
    if (pivot != c) {
      std::swap(m[pivot], m[c]);
      d = -d;
    }
    d *= m[c][c];
    for (std::size_t r = c + 1; r < n; ++r) {
      const Rational f = m[r][c] / m[c][c];
      for (std::size_t k = c; k < n; ++k) m[r][k] -= f * m[c][k];
    }
  }
  return d;
}

int sign(const Rational& v) {
  return v > 0 ? 1 : (v < 0 ? -1 : 0);
}

template <int D>
int oracle_orientation(const std::array<Vec<D>, D + 1>& p) {
  std::vector<std::vector<Rational>> m(D, std::vector<Rational>(D));
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) m[r][c] = Rational(p[r][c]) - Rational(p[D][c]);
  return sign(det(m));
}

template <int D>
int oracle_lifted(const std::array<Vec<D>, D + 1>& s, const Vec<D>& x) {
  std::vector<std::vector<Rational>> m(D + 1, std::vector<Rational>(D + 1));
  for (int r = 0; r <= D; ++r) {
    Rational lift = 0;
    for (int c = 0; c < D; ++c) {
      m[r][c] = Rational(s[r][c]) - Rational(x[c]);
      lift += m[r][c] * m[r][c];
    }
    m[r][D] = lift;
  }
  return sign(det(m));
}

template <int D>
void expect_oracle(const std::array<Vec<D>, D + 1>& s, const Vec<D>& x) {
  const int o = oracle_orientation<D>(s);
  ASSERT_EQ(orientation<D>(s), o);
  ASSERT_EQ(lifted_sign<D>(s, x), oracle_lifted<D>(s, x));
  if (o != 0) {
    ASSERT_EQ(in_sphere<D>(s, x), oracle_lifted<D>(s, x) * o);
  }
}

/// A point with coordinates scale * u, u uniform in [-1, 1).
template <int D>
Vec<D> random_point(std::mt19937_64& rng, double scale = 1) {
  std::uniform_real_distribution<double> u(-1, 1);
  Vec<D> p;
  for (int i = 0; i < D; ++i) p[i] = scale * u(rng);
  return p;
}

template <int D>
std::array<Vec<D>, D + 1> random_simplex(std::mt19937_64& rng, double scale = 1) {
  std::array<Vec<D>, D + 1> s;
  for (auto& p : s) p = random_point<D>(rng, scale);
  return s;
}

TYPED_TEST(RobustPredicatesTest, RandomInputsAgreeWithTheOracle) {
  constexpr int D = TypeParam::value;
  std::mt19937_64 rng(1);
  for (int t = 0; t < 2000; ++t) {
    const auto s = random_simplex<D>(rng);
    expect_oracle<D>(s, random_point<D>(rng));
  }
}

TYPED_TEST(RobustPredicatesTest, LatticeDegeneraciesAreExactZeros) {
  constexpr int D = TypeParam::value;
  std::mt19937_64 rng(2);
  std::uniform_int_distribution<int> coord(0, 3);
  int zeros = 0;
  for (int t = 0; t < 3000; ++t) {
    std::array<Vec<D>, D + 1> s;
    Vec<D> x;
    for (auto& p : s)
      for (int i = 0; i < D; ++i) p[i] = 0.1 * coord(rng);  // 0.1 is not exact: no shortcuts
    for (int i = 0; i < D; ++i) x[i] = 0.1 * coord(rng);
    expect_oracle<D>(s, x);
    zeros += orientation<D>(s) == 0 || (orientation<D>(s) != 0 && in_sphere<D>(s, x) == 0);
  }
  EXPECT_GT(zeros, 100);  // the lattice really does produce degenerate cases
}

/// Half-integers like pixel-face midpoints, also far from the origin as in large images: every
/// difference and product is exact in doubles, which the stage before the integers decides.
TYPED_TEST(RobustPredicatesTest, HalfPixelLatticesAgreeWithTheOracle) {
  constexpr int D = TypeParam::value;
  std::mt19937_64 rng(9);
  std::uniform_int_distribution<int> coord(0, 6);
  for (const double offset : {0.0, 4096.5, 1e6}) {
    for (int t = 0; t < 2000; ++t) {
      std::array<Vec<D>, D + 1> s;
      Vec<D> x;
      for (auto& p : s)
        for (int i = 0; i < D; ++i) p[i] = offset + 0.5 * coord(rng);
      for (int i = 0; i < D; ++i) x[i] = offset + 0.5 * coord(rng);
      expect_oracle<D>(s, x);
    }
  }
}

TYPED_TEST(RobustPredicatesTest, NearlyDegenerateInputs) {
  constexpr int D = TypeParam::value;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g(0, 1);
  for (int t = 0; t < 2000; ++t) {
    // Points on one sphere (rounded onto doubles) and x one ulp-scale step off another point.
    std::array<Vec<D>, D + 1> s;
    const Vec<D> centre = Vec<D>::Constant(u(rng));
    for (auto& p : s) {
      Vec<D> v;
      for (int i = 0; i < D; ++i) v[i] = g(rng);
      p = centre + 0.5 * v.normalized();
    }
    Vec<D> v;
    for (int i = 0; i < D; ++i) v[i] = g(rng);
    Vec<D> x = centre + 0.5 * v.normalized();
    x[0] = std::nextafter(x[0], t % 2 ? 2.0 : -2.0);
    expect_oracle<D>(s, x);
    // Collinear / coplanar up to rounding: the last point on the segment of the first two.
    std::array<Vec<D>, D + 1> flat = s;
    flat[D] = s[0] + u(rng) * (s[1] - s[0]);
    expect_oracle<D>(flat, x);
  }
}

TYPED_TEST(RobustPredicatesTest, BadlyScaledInputs) {
  constexpr int D = TypeParam::value;
  std::mt19937_64 rng(4);
  for (double scale : {1e-300, 1e-150, 1e150, 1e300}) {
    for (int t = 0; t < 200; ++t) {
      const auto s = random_simplex<D>(rng, scale);
      expect_oracle<D>(s, random_point<D>(rng, scale));
    }
  }
}

TYPED_TEST(RobustPredicatesTest, VerticesLieOnTheirSphere) {
  constexpr int D = TypeParam::value;
  std::mt19937_64 rng(5);
  for (int t = 0; t < 500; ++t) {
    const auto s = random_simplex<D>(rng);
    if (orientation<D>(s) == 0) continue;
    for (const Vec<D>& v : s) ASSERT_EQ(in_sphere<D>(s, v), 0);
    ASSERT_EQ(in_sphere<D>(s, Vec<D>::Constant(1e6)), -1);
    Vec<D> centroid = Vec<D>::Zero();
    for (const Vec<D>& v : s) centroid += v / (D + 1);
    ASSERT_EQ(in_sphere<D>(s, centroid), 1);
  }
}

TEST(RobustPredicatesTest2D, InlineOrientAgreesWithTheExactPredicate) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> exponent(-40, 40);
  for (int t = 0; t < 20000; ++t) {
    const double scale = std::ldexp(1.0, exponent(rng));
    const Vec<2> a(u(rng) * scale, u(rng) * scale), b(u(rng) * scale, u(rng) * scale);
    // Points on, or a few ulps off, the line through a and b, and random ones.
    Vec<2> c = a + u(rng) * (b - a);
    if (t % 3 == 1) c.x() = std::nextafter(c.x(), HUGE_VAL);
    if (t % 3 == 2) c = Vec<2>(u(rng) * scale, u(rng) * scale);
    ASSERT_EQ(orient(a, b, c), orientation<2>({a, b, c})) << t;
  }
  const Vec<2> tiny(1e-300, 1e-300), tinier(2e-300, 3e-300);
  EXPECT_EQ(orient(Vec<2>::Zero(), tiny, tinier), orientation<2>({Vec<2>::Zero(), tiny, tinier}));
}

TEST(RobustPredicatesTest3D, InlineOrientAndLiftedAgreeWithTheExactPredicates) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> g(0, 1);
  std::uniform_int_distribution<int> exponent(-40, 40);
  const auto random = [&](double scale) -> Vec<3> {
    return Vec<3>(u(rng), u(rng), u(rng)) * scale;
  };
  for (int t = 0; t < 20000; ++t) {
    const double scale = std::ldexp(1.0, exponent(rng));
    const Vec<3> a = random(scale), b = random(scale), c = random(scale);
    // On the plane of a, b, c (up to rounding), a few ulps off it, or anywhere.
    Vec<3> d = a + u(rng) * (b - a) + u(rng) * (c - a);
    if (t % 3 == 1) d.z() = std::nextafter(d.z(), HUGE_VAL);
    if (t % 3 == 2) d = random(scale);
    ASSERT_EQ(orient(a, b, c, d), orientation<3>({a, b, c, d})) << t;
    if (orientation<3>({a, b, c, d}) <= 0) continue;
    // On the sphere of a, b, c, d (up to rounding), an ulp off it, or anywhere.
    const Vec<3> centre = (a + b + c + d) / 4;
    const std::array<Vec<3>, 4> s{a, b, c, d};
    Vec<3> e = a;
    if (t % 2 == 0) {
      e = random(scale);
    } else {
      // A point of the sphere through four points on a sphere of known centre.
      const Vec<3> v(g(rng), g(rng), g(rng));
      const double r = scale;
      const std::array<Vec<3>, 4> on{centre + r * Vec<3>(g(rng), g(rng), g(rng)).normalized(),
                                     centre + r * Vec<3>(g(rng), g(rng), g(rng)).normalized(),
                                     centre + r * Vec<3>(g(rng), g(rng), g(rng)).normalized(),
                                     centre + r * Vec<3>(g(rng), g(rng), g(rng)).normalized()};
      if (orientation<3>(on) <= 0) continue;
      e = centre + r * v.normalized();
      e.x() = std::nextafter(e.x(), t % 4 == 1 ? HUGE_VAL : -HUGE_VAL);
      ASSERT_EQ(lifted(on[0], on[1], on[2], on[3], e), lifted_sign<3>(on, e)) << t;
    }
    ASSERT_EQ(lifted(a, b, c, d, e), lifted_sign<3>(s, e)) << t;
  }
  // Exact zeros: lattice points on one sphere and on one plane.
  const Vec<3> o(0, 0, 0), x(1, 0, 0), y(0, 1, 0), z(0, 0, 1), xy(1, 1, 0), xyz(1, 1, 1);
  EXPECT_EQ(orient(o, x, y, xy), 0);
  EXPECT_EQ(lifted(o, x, y, z, xyz), 0);
  EXPECT_EQ(lifted(o, y, x, z, xyz), 0);
  const Vec<3> tiny(1e-300, 0, 0), tiny2(0, 1e-300, 0), tiny3(0, 0, 1e-300);
  EXPECT_EQ(orient(o, tiny, tiny2, tiny3), orientation<3>({o, tiny, tiny2, tiny3}));
}

/// Each operation is exact only when its result is the exact value: rounded sums and products,
/// and magnitudes where the error-free transformations fail (underflow, overflow), are not.
TEST(Unrounded, FlagsEveryRoundedOperation) {
  const auto exact = [](const Unrounded& u) { return u.exact; };
  EXPECT_TRUE(exact(Unrounded(3.5) * Unrounded(-4096.25) - Unrounded(7.0)));
  EXPECT_FALSE(exact(Unrounded(1.0) + Unrounded(std::ldexp(1.0, -60))));
  const double wide = 1 + std::ldexp(1.0, -30);
  EXPECT_FALSE(exact(Unrounded(wide) * Unrounded(wide)));  // 61 significant bits
  EXPECT_FALSE(exact(Unrounded(1e-200) * Unrounded(1e-200)));
  EXPECT_FALSE(exact(Unrounded(1e200) * Unrounded(1e200)));
  EXPECT_FALSE(exact(Unrounded(0.1, false) + Unrounded(0.0)));
  EXPECT_FALSE(exact(Unrounded(0.0) * Unrounded(1e-300, false)));  // an input out of range taints
}

}  // namespace
}  // namespace cdf::test
