/// @file
/// Searches of a short sorted array (the squared distance levels) without a branch on the
/// comparisons: where a cell's bounds fall among a hundred levels is unpredictable, and
/// std::lower_bound branches on every halving. Each halving is a select, so the loop runs the
/// same number of times for every query.
#pragma once

#include <cstddef>
#include <span>

namespace cdf {

namespace detail {

/// The number of leading values v with below(v), for `values` sorted so that those come first.
template <class Below>
std::size_t count_leading(std::span<const double> values, Below below) {
  if (values.empty()) return 0;
  const double* base = values.data();
  for (std::size_t n = values.size(); n > 1;) {
    const std::size_t half = n / 2;
    base = below(base[half]) ? base + half : base;
    n -= half;
  }
  return static_cast<std::size_t>(base - values.data()) + (below(*base) ? 1 : 0);
}

}  // namespace detail

/// The number of values below x: std::lower_bound's index in ascending `values`.
inline std::size_t count_below(std::span<const double> values, double x) {
  return detail::count_leading(values, [x](double v) { return v < x; });
}

/// The number of values at most x: std::upper_bound's index in ascending `values`.
inline std::size_t count_at_most(std::span<const double> values, double x) {
  return detail::count_leading(values, [x](double v) { return v <= x; });
}

}  // namespace cdf
