/// @file
/// Uniform random points in a box, reproducible from a seed: for tests, benchmarks and cases.
#pragma once

#include <random>
#include <vector>

#include "core/point_set.h"

namespace cdf {

/// n points uniform in [lo, hi]^D, the same for the same seed.
template <int D>
PointSet<D> uniform_points(int n, unsigned seed, double lo = 0, double hi = 1) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<Vec<D>> pts(n);
  for (auto& p : pts)
    for (int i = 0; i < D; ++i) p[i] = u(rng);
  return PointSet<D>(std::move(pts));
}

}  // namespace cdf
