/// @file
/// Point sets for property tests, made in code with fixed seeds, in any dimension.
#pragma once

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "core/point_set.h"
#include "core/random_points.h"

namespace cdf::test {

/// The dimension as a type, for typed tests.
template <int D>
using DimTag = std::integral_constant<int, D>;

/// Typed tests run each case in 2D and 3D.
using BothDims = ::testing::Types<DimTag<2>, DimTag<3>>;

/// The coordinates alone, as the Delaunay and Voronoi builders take them.
template <int D>
std::vector<Vec<D>> coords(const PointSet<D>& points) {
  return {points.coords().begin(), points.coords().end()};
}

template <int D>
PointSet<D> uniform(int n, unsigned seed) {
  return uniform_points<D>(n, seed);
}

/// Tight Gaussian clusters around a few random centres.
template <int D>
PointSet<D> clustered(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.2, 0.8);
  std::normal_distribution<double> g(0, 0.02);
  std::vector<Vec<D>> centres(5), pts(n);
  for (auto& c : centres)
    for (int i = 0; i < D; ++i) c[i] = u(rng);
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < D; ++i) pts[k][i] = centres[k % 5][i] + g(rng);
  return PointSet<D>(std::move(pts));
}

/// Random points on the circle or sphere of radius .4 about (.5, .5[, .5]).
template <int D>
PointSet<D> on_sphere(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0, 1);
  std::vector<Vec<D>> pts(n);
  for (auto& p : pts) {
    Vec<D> v;
    for (int i = 0; i < D; ++i) v[i] = g(rng);
    p = Vec<D>::Constant(0.5) + 0.4 * v.normalized();
  }
  return PointSet<D>(std::move(pts));
}

/// n / 4 distinct random points, each given four times, the copies spread through the order.
template <int D>
PointSet<D> duplicated(int n, unsigned seed) {
  const PointSet<D> base = uniform<D>(std::max(1, n / 4), seed);
  std::vector<Vec<D>> pts;
  for (int copy = 0; copy < 4; ++copy)
    for (const auto& p : base.coords()) pts.push_back(p);
  return PointSet<D>(std::move(pts));
}

/// A k^D lattice of spacing 1 / k: every cell's corners are co-circular.
template <int D>
PointSet<D> lattice(int k) {
  std::vector<Vec<D>> pts;
  int total = 1;
  for (int i = 0; i < D; ++i) total *= k;
  for (int c = 0; c < total; ++c) {
    Vec<D> p;
    int r = c;
    for (int i = 0; i < D; ++i, r /= k) p[i] = (r % k + 0.5) / k;
    pts.push_back(p);
  }
  return PointSet<D>(std::move(pts));
}

/// Points in two objects: the first half object 0, the second object 1, interleaved in space.
template <int D>
PointSet<D> two_objects(int n, unsigned seed) {
  const PointSet<D> base = uniform<D>(n, seed);
  std::vector<std::uint32_t> objects(n);
  for (int k = 0; k < n; ++k) objects[k] = k < n / 2 ? 0 : 1;
  return PointSet<D>(coords(base), std::move(objects));
}

}  // namespace cdf::test
