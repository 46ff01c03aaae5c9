/// @file
/// Axis-aligned boxes and the two squared distances from a point to a box that the CDF is built
/// from (thesis 3.1.3, "Computation over a Box").
#pragma once

#include <algorithm>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "core/types.h"

namespace cdf {

/// A closed axis-aligned box [lo, hi].
template <int D>
struct Box {
  Vec<D> lo;
  Vec<D> hi;

  /// A cube with lower corner `lo` and edge length `side`.
  static Box cube(const Vec<D>& lo, double side) { return {lo, lo + Vec<D>::Constant(side)}; }
  /// The smallest box holding xy[i] for every i in `ids`. @pre ids is not empty
  template <class Points, class Ids>
  static Box around(const Points& xy, const Ids& ids) {
    Box b{xy[*ids.begin()], xy[*ids.begin()]};
    for (const auto i : ids) {
      b.lo = b.lo.cwiseMin(xy[i]);
      b.hi = b.hi.cwiseMax(xy[i]);
    }
    return b;
  }
  bool contains(const Vec<D>& x) const {
    return (x.array() >= lo.array()).all() && (x.array() <= hi.array()).all();
  }
  Vec<D> clamp(const Vec<D>& x) const { return x.cwiseMax(lo).cwiseMin(hi); }
};

/// The part of space a Voronoi-dual test is about: a closed box, or everything outside it.
enum class Region { inside, outside };

/// A cube given by its lower corner and edge length: how a root is specified.
template <int D>
struct Cube {
  Vec<D> lo;
  double side;
};

/// The larger of a and b (b if they are equal) by one max instruction. With std::max the
/// compiler branches around the product of a clamped distance, unpredictably where a search
/// visits the boxes about a point; the values are the same.
inline double larger(double a, double b) {
#ifdef __SSE2__
  return _mm_cvtsd_f64(_mm_max_sd(_mm_set_sd(a), _mm_set_sd(b)));
#else
  return a > b ? a : b;
#endif
}

/// Squared distance from p to the nearest point of [lo, hi] along one axis.
inline double axis_min_dist2(double p, double lo, double hi) {
  const double d = larger(larger(lo - p, p - hi), 0.0);
  return d * d;
}

/// Squared distance from p to the farther end of [lo, hi] along one axis.
inline double axis_max_dist2(double p, double lo, double hi) {
  const double d = larger(p - lo, hi - p);
  return d * d;
}

/// Squared distance between two points, summed in axis order like the box distances below (not
/// Eigen's squaredNorm, whose association differs in 3D): the bounds then hold bit for bit.
template <int D>
double dist2(const Vec<D>& a, const Vec<D>& b) {
  double s = 0;
  for (int i = 0; i < D; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return s;
}

/// Exact squared distance from p to the box: zero inside, else to its projection on the box.
/// Summed in axis order, so that every caller rounds the same way and results compare bit for bit.
template <int D>
double min_dist2(const Vec<D>& p, const Box<D>& b) {
  double s = 0;
  for (int i = 0; i < D; ++i) s += axis_min_dist2(p[i], b.lo[i], b.hi[i]);
  return s;
}

/// Squared distance from p to the farthest corner of the box.
template <int D>
double max_dist2(const Vec<D>& p, const Box<D>& b) {
  double s = 0;
  for (int i = 0; i < D; ++i) s += axis_max_dist2(p[i], b.lo[i], b.hi[i]);
  return s;
}

/// Squared distance between two boxes (zero when they touch or overlap).
template <int D>
double box_dist2(const Box<D>& a, const Box<D>& b) {
  double s = 0;
  for (int i = 0; i < D; ++i) {
    const double d = larger(larger(a.lo[i] - b.hi[i], b.lo[i] - a.hi[i]), 0.0);
    s += d * d;
  }
  return s;
}

}  // namespace cdf
