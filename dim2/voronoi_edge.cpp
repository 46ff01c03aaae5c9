#include "dim2/voronoi_edge.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <limits>

#include "core/exact_sign.h"
#include "core/robust_predicates.h"

namespace cdf {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

/// A bound on the parameter t of the bisector x(t) = (p + q) / 2 + t perp(q - p): t < N / M for
/// a site r that must stay farther than p (strict), t >= or <= N / M for a side of the box
/// (closed). N and M are polynomials of the coordinates, evaluated by `fraction`.
struct Bound {
  double t;      ///< N / M in double
  double error;  ///< |t - exact N / M| <= error
  bool site;     ///< from a site (strict) or from the box (closed)
  int axis;      ///< the box's axis
  double a, b;   ///< the site's coordinates, or the box side's coordinate in a
};

/// N and M of a bound, for any number type: p = (px, py), q = (qx, qy).
template <class T>
void fraction(const Bound& bound, const T& px, const T& py, const T& qx, const T& qy, const T& a,
              const T& b, T& num, T& den) {
  if (bound.site) {
    // |x - r|^2 - |x - p|^2 = N - M t along the bisector.
    num = (a - px) * (a - qx) + (b - py) * (b - qy);
    den = T(2) * ((qx - px) * (b - py) - (qy - py) * (a - px));
  } else if (bound.axis == 0) {
    // x_0(t) = (px + qx) / 2 - t (qy - py) reaches a when t = N / M.
    num = (a - px) + (a - qx);
    den = T(2) * (py - qy);
  } else {
    num = (a - py) + (a - qy);
    den = T(2) * (qx - px);
  }
}

class Bisector {
 public:
  Bisector(const Vec<2>& p, const Vec<2>& q) : p_(p), q_(q) {}

  /// The bound's estimate and error from the same formula the exact stage evaluates.
  void estimate(Bound& bound) const {
    Bounded num(0), den(0);
    fraction<Bounded>(bound, p_.x(), p_.y(), q_.x(), q_.y(), bound.a, bound.b, num, den);
    const double margin = std::abs(den.value) - den.error;
    bound.t = num.value / den.value;
    bound.error = margin > 0 && std::isfinite(bound.t)
                      ? (num.error + std::abs(bound.t) * den.error) / margin * (1 + 1e-12) +
                            4 * detail::rounding * std::abs(bound.t)
                      : infinity;
  }

  /// The exact sign of the bound's numerator.
  int numerator_sign(const Bound& bound) const {
    return exact_sign<6>({p_.x(), p_.y(), q_.x(), q_.y(), bound.a, bound.b}, [&](const auto& v) {
      auto num = v[0], den = v[0];
      fraction(bound, v[0], v[1], v[2], v[3], v[4], v[5], num, den);
      return num;
    });
  }

  /// sign(x.t - y.t), exactly; x and y have non-zero denominators of signs mx and my.
  int compare(const Bound& x, int mx, const Bound& y, int my) const {
    const double d = x.t - y.t;
    const double bound = (x.error + y.error) * (1 + 1e-12);
    if (std::isfinite(bound)) {
      if (d > bound) return 1;
      if (-d > bound) return -1;
    }
    const int s =
        exact_sign<8>({p_.x(), p_.y(), q_.x(), q_.y(), x.a, x.b, y.a, y.b}, [&](const auto& v) {
          auto nx = v[0], dx = v[0], ny = v[0], dy = v[0];
          fraction(x, v[0], v[1], v[2], v[3], v[4], v[5], nx, dx);
          fraction(y, v[0], v[1], v[2], v[3], v[6], v[7], ny, dy);
          return nx * dy - ny * dx;
        });
    return s * mx * my;
  }

  const Vec<2>& p() const { return p_; }
  const Vec<2>& q() const { return q_; }

 private:
  Vec<2> p_, q_;
};

/// Bounds with the exact sign of their denominators, split into lower and upper; the storage
/// is left uninitialised, as the calls are many and the lists short.
struct Entry {
  Bound bound;
  int den_sign;
};

template <std::size_t capacity>
struct Interval {
  Entry lower[capacity], upper[capacity];  // NOLINT: uninitialised on purpose
  int lowers = 0, uppers = 0;
};

/// Whether the bisector certainly misses the closed box: |x - p|^2 - |x - q|^2, linear in x,
/// has one strict sign at all four corners (a quick filter; exact where it decides). Each term
/// is a difference times a sum of two differences: within 5 units of rounding of the product of
/// their magnitudes (the sum may cancel), so 8 units of those certifies the sign.
bool misses_box(const Vec<2>& p, const Vec<2>& q, const Box<2>& box) {
  const double ux = q.x() - p.x(), uy = q.y() - p.y();
  int sign = 0;
  for (int corner = 0; corner < 4; ++corner) {
    const double cx = corner & 1 ? box.hi.x() : box.lo.x();
    const double cy = corner & 2 ? box.hi.y() : box.lo.y();
    const double sx0 = cx - p.x(), sx1 = cx - q.x(), sy0 = cy - p.y(), sy1 = cy - q.y();
    const double f = ux * (sx0 + sx1) + uy * (sy0 + sy1);
    const double margin = 8 * detail::rounding *
                          (std::abs(ux) * (std::abs(sx0) + std::abs(sx1)) +
                           std::abs(uy) * (std::abs(sy0) + std::abs(sy1)));
    const int s = f > margin ? 1 : (-f > margin ? -1 : 0);
    if (s == 0 || (sign != 0 && s != sign)) return false;
    sign = s;
  }
  return true;
}

/// Whether every lower bound lies below every upper bound (equal allowed only between closed
/// bounds). Certifies from the estimates when it can, else compares pair by pair exactly.
bool all_below(const Bisector& line, std::span<const Entry> lower, std::span<const Entry> upper) {
  if (lower.empty() || upper.empty()) return true;
  bool estimated = true;
  double top = -infinity, bottom = infinity, top_low = -infinity, bottom_high = infinity;
  for (const auto& l : lower) {
    top = std::max(top, l.bound.t + l.bound.error);
    top_low = std::max(top_low, l.bound.t - l.bound.error);
    estimated = estimated && std::isfinite(l.bound.error);
  }
  for (const auto& u : upper) {
    bottom = std::min(bottom, u.bound.t - u.bound.error);
    bottom_high = std::min(bottom_high, u.bound.t + u.bound.error);
    estimated = estimated && std::isfinite(u.bound.error);
  }
  if (estimated && top < bottom) return true;
  if (estimated && top_low > bottom_high) return false;
  for (const auto& l : lower) {
    for (const auto& u : upper) {
      const int s = line.compare(l.bound, l.den_sign, u.bound, u.den_sign);
      if (s > 0 || (s == 0 && (l.bound.site || u.bound.site))) return false;
    }
  }
  return true;
}

/// Whether some bound b of `box_side` has every bound of `sites` strictly on the side `sign`
/// of it (sign -1: below).
bool beyond_some(const Bisector& line, std::span<const Entry> sites,
                 std::span<const Entry> box_side, int sign) {
  for (const auto& b : box_side) {
    bool all = true;
    for (const auto& s : sites) {
      if (line.compare(s.bound, s.den_sign, b.bound, b.den_sign) != sign) {
        all = false;
        break;
      }
    }
    if (all) return true;
  }
  return false;
}

}  // namespace

bool voronoi_edge_meets(std::span<const Vec<2>> sites, PointId p, PointId q,
                        std::span<const PointId> others, const Box<2>& box, Region region) {
  assert(others.size() <= max_voronoi_others + 2);
  if (region == Region::inside && misses_box(sites[index(p)], sites[index(q)], box)) return false;
  const Bisector line(sites[index(p)], sites[index(q)]);
  Interval<max_voronoi_others + 2> by_sites;
  Interval<2> by_box;
  for (PointId r : others) {
    if (r == p || r == q) continue;
    Bound bound{0, 0, true, 0, 0, 0};
    bound.a = sites[index(r)].x();
    bound.b = sites[index(r)].y();
    const int den = orient(line.p(), line.q(), sites[index(r)]);
    if (den == 0) {
      // r on the line through p and q: no edge if it lies between them, else no constraint.
      if (line.numerator_sign(bound) < 0) return false;
      continue;
    }
    line.estimate(bound);
    // N - M t > 0: an upper bound where M > 0.
    auto& side = den > 0 ? by_sites.upper[by_sites.uppers++] : by_sites.lower[by_sites.lowers++];
    side = {bound, den};
  }
  // Most pairs that fail, fail on the sites alone: decided before the box's bounds are made.
  const std::span<const Entry> site_lower(by_sites.lower, by_sites.lowers),
      site_upper(by_sites.upper, by_sites.uppers);
  if (!all_below(line, site_lower, site_upper)) return false;
  bool line_meets_box = true;
  for (int axis = 0; axis < 2; ++axis) {
    const double dq = axis == 0 ? line.p().y() - line.q().y() : line.q().x() - line.p().x();
    const int den = dq > 0 ? 1 : (dq < 0 ? -1 : 0);
    for (int end = 0; end < 2; ++end) {
      Bound bound{0, 0, false, axis, 0, 0};
      bound.a = end == 0 ? box.lo[axis] : box.hi[axis];
      if (den == 0) {
        // The bisector runs parallel to this side: it meets the box iff between lo and hi.
        const int s = line.numerator_sign(bound);
        if ((end == 0 && s > 0) || (end == 1 && s < 0)) line_meets_box = false;
        continue;
      }
      line.estimate(bound);
      // x_axis(t) >= lo is t >= N / M where M > 0; x_axis(t) <= hi the reverse.
      const bool lower = (end == 0) == (den > 0);
      (lower ? by_box.lower[by_box.lowers++] : by_box.upper[by_box.uppers++]) = {bound, den};
    }
  }
  const std::span<const Entry> box_lower(by_box.lower, by_box.lowers),
      box_upper(by_box.upper, by_box.uppers);
  if (region == Region::inside)
    return line_meets_box && all_below(line, site_lower, box_upper) &&
           all_below(line, box_lower, site_upper) && all_below(line, box_lower, box_upper);
  // Outside: the open interval of the sites reaches past the box's closed range on the line.
  return !line_meets_box || box_lower.empty() || beyond_some(line, site_lower, box_lower, -1) ||
         beyond_some(line, site_upper, box_upper, 1);
}

}  // namespace cdf
