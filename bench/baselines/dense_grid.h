/// @file
/// The uniform dense baselines of the distance benchmarks: a grid of distances at cell centres,
/// (a) stamped exactly by every point over a band, or (b) by an exact Euclidean distance
/// transform of the points' occupancy grid (Felzenszwalb and Huttenlocher, "Distance Transforms
/// of Sampled Functions", 2012; what MATLAB's bwdist computes).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/point_set.h"

namespace cdf::bench {

template <int D>
struct DenseGrid {
  Vec<D> lo;  ///< lower corner; cell centres at lo + (i + 1/2) h
  double h = 0;
  int n = 0;                ///< cells per axis
  std::vector<float> dist;  ///< distance at each cell centre, axis 0 fastest; inf: not computed

  std::size_t bytes() const { return dist.size() * sizeof(float); }
  std::size_t index(const std::array<int, D>& c) const {
    std::size_t f = 0;
    for (int i = D - 1; i >= 0; --i) f = f * std::size_t(n) + c[i];
    return f;
  }
  /// Multilinear interpolation between cell centres, as a voxel grid answers between voxels.
  double at(const Vec<D>& x) const {
    std::array<int, D> base;
    Vec<D> t;
    for (int i = 0; i < D; ++i) {
      const double u = (x[i] - lo[i]) / h - 0.5;
      base[i] = std::clamp(int(std::floor(u)), 0, n - 2);
      t[i] = std::clamp(u - base[i], 0.0, 1.0);
    }
    double sum = 0;
    for (int k = 0; k < (1 << D); ++k) {
      std::array<int, D> c = base;
      double w = 1;
      for (int i = 0; i < D; ++i) {
        c[i] += k >> i & 1;
        w *= (k >> i & 1) ? t[i] : 1 - t[i];
      }
      sum += w * dist[index(c)];
    }
    return sum;
  }
};

/// (a) Every cell centre within `band` of some point gets its exact distance (as a float): each
/// point visits the cells within `band` of it.
template <int D>
DenseGrid<D> stamped_grid(const PointSet<D>& points, const Vec<D>& lo, double side, int n,
                          double band) {
  DenseGrid<D> g{lo, side / n, n, {}};
  std::size_t total = 1;
  for (int i = 0; i < D; ++i) total *= std::size_t(n);
  g.dist.assign(total, std::numeric_limits<float>::infinity());
  const int reach = int(std::ceil(band / g.h));
  for (const Vec<D>& p : points.coords()) {
    std::array<int, D> from, to, c;
    bool empty = false;
    for (int i = 0; i < D; ++i) {
      const int home = int(std::floor((p[i] - lo[i]) / g.h));
      from[i] = std::max(0, home - reach);
      to[i] = std::min(n - 1, home + reach);
      empty = empty || from[i] > to[i];
    }
    if (empty) continue;
    c = from;
    while (true) {
      Vec<D> centre;
      for (int i = 0; i < D; ++i) centre[i] = lo[i] + (c[i] + 0.5) * g.h;
      float& v = g.dist[g.index(c)];
      v = std::min(v, float(std::sqrt(dist2(centre, p))));
      int i = 0;
      while (i < D && ++c[i] > to[i]) c[i] = from[i], ++i;
      if (i == D) break;
    }
  }
  return g;
}

namespace detail {

/// The 1D squared distance transform of f (length m) into d: the lower envelope of parabolas.
inline void edt_1d(const double* f, double* d, int m, std::vector<int>& v, std::vector<double>& z) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  v.resize(m);
  z.resize(m + 1);
  int k = -1;
  for (int q = 0; q < m; ++q) {
    if (f[q] == inf) continue;
    double s = -inf;
    while (k >= 0) {
      s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * (q - v[k]));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -inf : s;
    z[k + 1] = inf;
  }
  if (k < 0) {
    std::fill(d, d + m, inf);
    return;
  }
  for (int q = 0, j = 0; q < m; ++q) {
    while (z[j + 1] < q) ++j;
    d[q] = double(q - v[j]) * (q - v[j]) + f[v[j]];
  }
}

}  // namespace detail

/// (b) The exact squared Euclidean distance transform of the cells holding a point, over the
/// whole domain: distances are from cell centre to the centre of the nearest occupied cell.
template <int D>
DenseGrid<D> edt_grid(const PointSet<D>& points, const Vec<D>& lo, double side, int n) {
  DenseGrid<D> g{lo, side / n, n, {}};
  std::size_t total = 1;
  for (int i = 0; i < D; ++i) total *= std::size_t(n);
  g.dist.assign(total, std::numeric_limits<float>::infinity());
  for (const Vec<D>& p : points.coords()) {
    std::array<int, D> c;
    for (int i = 0; i < D; ++i) c[i] = std::clamp(int(std::floor((p[i] - lo[i]) / g.h)), 0, n - 1);
    g.dist[g.index(c)] = 0;
  }
  std::vector<double> f(n), d(n), z;
  std::vector<int> v;
  std::size_t stride = 1;
  for (int axis = 0; axis < D; ++axis, stride *= std::size_t(n)) {
    // Every line along `axis`: start offsets are the cells whose coordinate on `axis` is 0.
    for (std::size_t start = 0; start < total; ++start) {
      if ((start / stride) % std::size_t(n) != 0) continue;
      for (int q = 0; q < n; ++q) f[q] = g.dist[start + q * stride];
      detail::edt_1d(f.data(), d.data(), n, v, z);
      for (int q = 0; q < n; ++q) g.dist[start + q * stride] = float(d[q]);
    }
  }
  for (float& x : g.dist) x = float(std::sqrt(double(x)) * g.h);
  return g;
}

}  // namespace cdf::bench
