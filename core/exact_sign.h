/// @file
/// The exact sign of a homogeneous polynomial of doubles, written once as a generic expression:
/// evaluated first with a forward error bound, then in doubles that know whether every operation
/// was exact, and only where neither decides the sign again in integers (every double is an integer
/// times a power of two). The robust predicates and the Voronoi-dual meshing's tests are built from
/// it; include it from source files only (it brings in Boost.Multiprecision).
#pragma once

// GCC 12 reports a false maybe-uninitialized inside Boost.Multiprecision's limb storage.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/multiprecision/cpp_int.hpp>
#pragma GCC diagnostic pop
#include <array>
#include <cmath>
#include <limits>

namespace cdf {

/// A double with a bound on its distance from the exact value of the expression that made it.
struct Bounded {
  double value;
  double error;

  Bounded(double v = 0, double e = 0) : value(v), error(e) {}  // NOLINT: constants and inputs
};

namespace detail {
// One rounding of a result r costs at most 2^-53 |r|; 2^-52 leaves room for the rounding of
// the error terms themselves.
inline constexpr double rounding = std::numeric_limits<double>::epsilon();
}  // namespace detail

inline Bounded operator+(const Bounded& a, const Bounded& b) {
  const double v = a.value + b.value;
  return {v, a.error + b.error + detail::rounding * std::abs(v)};
}
inline Bounded operator-(const Bounded& a, const Bounded& b) {
  const double v = a.value - b.value;
  return {v, a.error + b.error + detail::rounding * std::abs(v)};
}
inline Bounded operator*(const Bounded& a, const Bounded& b) {
  const double v = a.value * b.value;
  return {v, std::abs(a.value) * b.error + std::abs(b.value) * a.error + a.error * b.error +
                 detail::rounding * std::abs(v)};
}

/// A double that knows whether every operation that made it was exact, so that its sign is the
/// expression's. Error-free transformations decide each operation (Knuth's sum, Dekker's
/// product), which hold away from overflow and underflow: magnitudes outside [1e-250, 1e250]
/// count as inexact. Inputs on a lattice (pixel coordinates) are exact this way, and their
/// collinear or cocircular cases no longer take the integer stage.
struct Unrounded {
  double value;
  bool exact;

  Unrounded(double v = 0, bool e = true) : value(v), exact(e) {}  // NOLINT: constants and inputs
};

namespace detail {
inline bool representable(double v) {
  const double a = std::abs(v);
  return a == 0 || (a >= 1e-250 && a <= 1e250);
}
inline bool sum_is_exact(double a, double b, double s) {
  const double b_virtual = s - a;
  return (a - (s - b_virtual)) + (b - b_virtual) == 0;
}
inline bool product_is_exact(double a, double b, double p) {
  constexpr double splitter = 134217729.0;  // 2^27 + 1
  const double ca = splitter * a, cb = splitter * b;
  const double a_hi = ca - (ca - a), a_lo = a - a_hi;
  const double b_hi = cb - (cb - b), b_lo = b - b_hi;
  return a_lo * b_lo - (((p - a_hi * b_hi) - a_lo * b_hi) - a_hi * b_lo) == 0;
}
}  // namespace detail

inline Unrounded operator+(const Unrounded& a, const Unrounded& b) {
  const double s = a.value + b.value;
  return {s, a.exact && b.exact && detail::representable(s) &&
                 detail::sum_is_exact(a.value, b.value, s)};
}
inline Unrounded operator-(const Unrounded& a, const Unrounded& b) {
  return a + Unrounded(-b.value, b.exact);
}
inline Unrounded operator*(const Unrounded& a, const Unrounded& b) {
  const double p = a.value * b.value;
  // A product of nonzero factors that comes out zero has underflowed.
  const bool zero_ok = p != 0 || a.value == 0 || b.value == 0;
  return {p, a.exact && b.exact && zero_ok && detail::representable(p) &&
                 detail::product_is_exact(a.value, b.value, p)};
}

namespace detail {

/// The sign of `expression` evaluated on x scaled by 2^-low into integers of type Exact (with
/// expression templates off: a generic expression returning `a * b - c * d` would otherwise
/// return a template that refers to its own dead locals).
template <class Exact, std::size_t N, class Expression>
int integer_sign(const std::array<double, N>& x, int low, Expression& expression) {
  std::array<Exact, N> exact;
  for (std::size_t i = 0; i < N; ++i) {
    if (x[i] == 0) continue;
    int e = 0;
    const double f = std::frexp(x[i], &e);  // x = f 2^e, 0.5 <= |f| < 1
    // Shifted as a magnitude: checked integers refuse to shift negative values.
    const auto mantissa = static_cast<long long>(std::ldexp(f, 53));
    exact[i] = Exact(mantissa < 0 ? -mantissa : mantissa) << (e - 53 - low);
    if (mantissa < 0) exact[i] = -exact[i];
  }
  const Exact v = expression(exact);
  return v > 0 ? 1 : (v < 0 ? -1 : 0);
}

}  // namespace detail

/// The sign (+1, 0, -1) of `expression(x)`, exactly, where x are N doubles and the expression
/// uses only +, - and * on them and on small integer constants.
/// @pre the polynomial is homogeneous in x (every term of the same degree): the exact stage
///      scales all inputs by one power of two, which leaves a homogeneous polynomial's sign
template <std::size_t N, class Expression>
int exact_sign(const std::array<double, N>& x, Expression expression) {
  std::array<Bounded, N> bounded{};
  for (std::size_t i = 0; i < N; ++i) bounded[i] = Bounded(x[i]);
  const Bounded b = expression(bounded);
  // Below about 1e-280 the products may have underflowed, where the relative bound fails.
  const double margin = b.error * (1 + 1e-12);
  if (std::isfinite(b.value) && std::isfinite(margin) && std::abs(b.value) > 1e-280) {
    if (b.value > margin) return 1;
    if (-b.value > margin) return -1;
  }
  std::array<Unrounded, N> unrounded{};
  for (std::size_t i = 0; i < N; ++i) unrounded[i] = Unrounded(x[i], detail::representable(x[i]));
  if (const Unrounded u = expression(unrounded); u.exact) return (u.value > 0) - (u.value < 0);
  int low = std::numeric_limits<int>::max(), high = std::numeric_limits<int>::min();
  for (double v : x) {
    if (v == 0) continue;
    int e = 0;
    std::frexp(v, &e);
    low = std::min(low, e - 53);
    high = std::max(high, e);
  }
  if (low == std::numeric_limits<int>::max()) return 0;  // all zero: the polynomial vanishes
  // Inputs within a factor 2^11 of each other scale to integers of at most 64 bits, and every
  // expression here has degree 7 or less: 512 bits on the stack hold it (checked, so an
  // overflow would throw rather than mislead). Wider spreads take heap integers.
  using Fixed = boost::multiprecision::number<
      boost::multiprecision::cpp_int_backend<512, 512, boost::multiprecision::signed_magnitude,
                                             boost::multiprecision::checked, void>,
      boost::multiprecision::et_off>;
  using Heap = boost::multiprecision::number<boost::multiprecision::cpp_int_backend<>,
                                             boost::multiprecision::et_off>;
  return high - low <= 64 ? detail::integer_sign<Fixed>(x, low, expression)
                          : detail::integer_sign<Heap>(x, low, expression);
}

}  // namespace cdf
