#include "core/robust_predicates.h"

// GCC 12 reports a false maybe-uninitialized inside Boost.Multiprecision's limb storage.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/multiprecision/cpp_int.hpp>
#pragma GCC diagnostic pop
#include <cassert>
#include <cmath>
#include <limits>

namespace cdf {
namespace {

using Exact = boost::multiprecision::cpp_int;

template <class T, int N>
using Matrix = std::array<std::array<T, N>, N>;

/// The matrix without its first row and column c.
template <class T, int N>
Matrix<T, N - 1> minor_of(const Matrix<T, N>& m, int c) {
  Matrix<T, N - 1> out;
  for (int r = 1; r < N; ++r)
    for (int k = 0, j = 0; k < N; ++k)
      if (k != c) out[r - 1][j++] = m[r][k];
  return out;
}

/// Determinant and permanent by Laplace expansion along the first row (N <= 4 here); the
/// permanent of |M| bounds every product the determinant sums.
template <class T, int N>
T determinant(const Matrix<T, N>& m) {
  if constexpr (N == 1) {
    return m[0][0];
  } else {
    T sum = 0;
    for (int c = 0; c < N; ++c) {
      const T term = m[0][c] * determinant<T, N - 1>(minor_of<T, N>(m, c));
      if (c % 2)
        sum -= term;
      else
        sum += term;
    }
    return sum;
  }
}

template <int N>
double permanent(const Matrix<double, N>& m) {
  if constexpr (N == 1) {
    return std::abs(m[0][0]);
  } else {
    double sum = 0;
    for (int c = 0; c < N; ++c)
      sum += std::abs(m[0][c]) * permanent<N - 1>(minor_of<double, N>(m, c));
    return sum;
  }
}

int sign_of(const Exact& v) {
  return v > 0 ? 1 : (v < 0 ? -1 : 0);
}

/// The inputs as integers on one common power-of-two scale: exact differences and products.
template <int D, int M>
std::array<std::array<Exact, D>, M> to_integers(const std::array<Vec<D>, M>& points) {
  int low = std::numeric_limits<int>::max();
  for (const auto& p : points) {
    for (int i = 0; i < D; ++i) {
      if (p[i] == 0) continue;
      int e = 0;
      std::frexp(p[i], &e);
      low = std::min(low, e - 53);
    }
  }
  std::array<std::array<Exact, D>, M> out;
  for (int k = 0; k < M; ++k) {
    for (int i = 0; i < D; ++i) {
      const double v = points[k][i];
      if (v == 0) {
        out[k][i] = 0;
        continue;
      }
      int e = 0;
      const double f = std::frexp(v, &e);  // v = f * 2^e, 0.5 <= |f| < 1
      const auto mantissa = static_cast<long long>(std::ldexp(f, 53));
      out[k][i] = Exact(mantissa) << (e - 53 - low);
    }
  }
  return out;
}

/// Certified sign of a determinant computed in double, or 2 when the bound cannot decide.
template <int N>
int filtered_sign(const Matrix<double, N>& m) {
  // Entries carry at most a few units of rounding each (differences, sums of squares), and the
  // expansion adds a few per level: 128 units of the permanent covers both with room to spare.
  const double det = determinant<double, N>(m);
  const double bound = 128 * std::numeric_limits<double>::epsilon() * permanent<N>(m);
  if (!std::isfinite(det) || !std::isfinite(bound) || bound < 1e-280) return 2;
  if (det > bound) return 1;
  if (det < -bound) return -1;
  return 2;
}

}  // namespace

template <int D>
int orientation(const std::array<Vec<D>, D + 1>& p) {
  std::array<std::array<double, D>, D> m;
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) m[r][c] = p[r][c] - p[D][c];
  const int s = filtered_sign<D>(m);
  if (s != 2) return s;
  const auto q = to_integers<D, D + 1>(p);
  std::array<std::array<Exact, D>, D> e;
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) e[r][c] = q[r][c] - q[D][c];
  return sign_of(determinant<Exact, D>(e));
}

template <int D>
int lifted_sign(const std::array<Vec<D>, D + 1>& simplex, const Vec<D>& x) {
  std::array<std::array<double, D + 1>, D + 1> m;
  for (int r = 0; r <= D; ++r) {
    double lift = 0;
    for (int c = 0; c < D; ++c) {
      m[r][c] = simplex[r][c] - x[c];
      lift += m[r][c] * m[r][c];
    }
    m[r][D] = lift;
  }
  const int s = filtered_sign<D + 1>(m);
  if (s != 2) return s;
  std::array<Vec<D>, D + 2> all;
  for (int k = 0; k <= D; ++k) all[k] = simplex[k];
  all[D + 1] = x;
  const auto q = to_integers<D, D + 2>(all);
  std::array<std::array<Exact, D + 1>, D + 1> e;
  for (int r = 0; r <= D; ++r) {
    Exact lift = 0;
    for (int c = 0; c < D; ++c) {
      e[r][c] = q[r][c] - q[D + 1][c];
      lift += e[r][c] * e[r][c];
    }
    e[r][D] = lift;
  }
  return sign_of(determinant<Exact, D + 1>(e));
}

template <int D>
int in_sphere(const std::array<Vec<D>, D + 1>& simplex, const Vec<D>& x) {
  // Lifting to the paraboloid: x is inside exactly when the lifted determinant has the sign of
  // the simplex's orientation.
  const int o = orientation<D>(simplex);
  assert(o != 0);
  return lifted_sign<D>(simplex, x) * o;
}

template int orientation<2>(const std::array<Vec<2>, 3>&);
template int orientation<3>(const std::array<Vec<3>, 4>&);
template int in_sphere<2>(const std::array<Vec<2>, 3>&, const Vec<2>&);
template int in_sphere<3>(const std::array<Vec<3>, 4>&, const Vec<3>&);
template int lifted_sign<2>(const std::array<Vec<2>, 3>&, const Vec<2>&);
template int lifted_sign<3>(const std::array<Vec<3>, 4>&, const Vec<3>&);

}  // namespace cdf
