#include "core/robust_predicates.h"

#include <cassert>
#include <type_traits>

#include "core/exact_sign.h"

namespace cdf {
namespace {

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

/// Determinant by Laplace expansion along the first row (N <= 4 here), for any number type.
template <class T, int N>
T determinant(const Matrix<T, N>& m) {
  if constexpr (N == 1) {
    return m[0][0];
  } else {
    T sum = 0;
    for (int c = 0; c < N; ++c) {
      const T term = m[0][c] * determinant<T, N - 1>(minor_of<T, N>(m, c));
      sum = c % 2 ? sum - term : sum + term;
    }
    return sum;
  }
}

/// The coordinates of M points in one flat array, the input exact_sign takes.
template <int D, std::size_t M>
std::array<double, D * M> flat(const std::array<Vec<D>, M>& points) {
  std::array<double, D * M> out;
  for (std::size_t k = 0; k < M; ++k)
    for (int i = 0; i < D; ++i) out[k * D + i] = points[k][i];
  return out;
}

}  // namespace

template <int D>
int orientation(const std::array<Vec<D>, D + 1>& p) {
  return exact_sign(flat<D>(p), [](const auto& v) {
    using T = std::decay_t<decltype(v[0])>;
    Matrix<T, D> m;
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) m[r][c] = v[r * D + c] - v[D * D + c];
    return determinant<T, D>(m);
  });
}

template <int D>
int lifted_sign(const std::array<Vec<D>, D + 1>& simplex, const Vec<D>& x) {
  std::array<Vec<D>, D + 2> all;
  for (int k = 0; k <= D; ++k) all[k] = simplex[k];
  all[D + 1] = x;
  return exact_sign(flat<D>(all), [](const auto& v) {
    using T = std::decay_t<decltype(v[0])>;
    Matrix<T, D + 1> m;
    for (int r = 0; r <= D; ++r) {
      T lift = 0;
      for (int c = 0; c < D; ++c) {
        m[r][c] = v[r * D + c] - v[(D + 1) * D + c];
        lift = lift + m[r][c] * m[r][c];
      }
      m[r][D] = lift;
    }
    return determinant<T, D + 1>(m);
  });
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
