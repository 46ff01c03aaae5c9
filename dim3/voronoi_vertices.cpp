#include "dim3/voronoi_vertices.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "core/exact_sign.h"
#include "dim3/perturbed_in_sphere.h"

namespace cdf {
namespace {

// Each term of n and det is a product of at most four rounded differences and sums of them:
// well within 16 units of rounding of its permanent, and 32 leave room for the comparison.
constexpr double rounding = 32 * std::numeric_limits<double>::epsilon();

std::array<std::uint32_t, 4> sorted(std::array<std::uint32_t, 4> v) {
  std::sort(v.begin(), v.end());
  return v;
}

/// |a_y b_z| + |a_z b_y| and its turns: what bounds the rounding of a cross product.
Vec<3> cross_permanent(const Vec<3>& a, const Vec<3>& b) {
  return {std::abs(a.y() * b.z()) + std::abs(a.z() * b.y()),
          std::abs(a.z() * b.x()) + std::abs(a.x() * b.z()),
          std::abs(a.x() * b.y()) + std::abs(a.y() * b.x())};
}

/// The sign of c_axis - bound for the circumcentre c of t, exactly. With u, v, w the edges from
/// t[3], c - t[3] = n / (2 det), n = |u|^2 v x w + |v|^2 w x u + |w|^2 u x v and det > 0: the
/// sign of n_axis - 2 det (bound - t[3]_axis), a homogeneous polynomial of degree 4.
int exact_side(const std::array<Vec<3>, 4>& t, int axis, double bound) {
  std::array<double, 13> x{};
  for (std::size_t k = 0; k < 4; ++k)
    for (std::size_t a = 0; a < 3; ++a) x[3 * k + a] = t[k][int(a)];
  x[12] = bound;
  return exact_sign(x, [axis](const auto& y) {
    using T = std::decay_t<decltype(y[0])>;
    std::array<std::array<T, 3>, 3> e;  // u, v, w
    for (std::size_t k = 0; k < 3; ++k)
      for (std::size_t a = 0; a < 3; ++a) e[k][a] = y[3 * k + a] - y[9 + a];
    const auto cross = [](const std::array<T, 3>& p, const std::array<T, 3>& q, int a) -> T {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      return p[b] * q[c] - p[c] * q[b];
    };
    const auto norm2 = [](const std::array<T, 3>& p) -> T {
      return p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
    };
    T det = e[0][0] * cross(e[1], e[2], 0);
    det = det + e[0][1] * cross(e[1], e[2], 1);
    det = det + e[0][2] * cross(e[1], e[2], 2);
    T n = norm2(e[0]) * cross(e[1], e[2], axis);
    n = n + norm2(e[1]) * cross(e[2], e[0], axis);
    n = n + norm2(e[2]) * cross(e[0], e[1], axis);
    const T offset = y[12] - y[9 + std::size_t(axis)];
    return n - T(2) * det * offset;
  });
}

}  // namespace

Circumcentre::Circumcentre(const std::array<Vec<3>, 4>& t) : t_(t) {
  const Vec<3>& d = t[3];
  const Vec<3> u = t[0] - d, v = t[1] - d, w = t[2] - d;
  const Vec<3> vw = v.cross(w), wu = w.cross(u), uv = u.cross(v);
  const Vec<3> vw_perm = cross_permanent(v, w), wu_perm = cross_permanent(w, u),
               uv_perm = cross_permanent(u, v);
  const double uu = u.squaredNorm(), vv = v.squaredNorm(), ww = w.squaredNorm();
  det_ = u.dot(vw);
  det_permanent_ = u.cwiseAbs().dot(vw_perm);
  n_ = uu * vw + vv * wu + ww * uv;
  n_permanent_ = uu * vw_perm + vv * wu_perm + ww * uv_perm;
  certified_ = std::isfinite(n_permanent_.sum() + det_permanent_) && det_permanent_ > 1e-200 &&
               det_ > rounding * det_permanent_;
}

int Circumcentre::side(int axis, double bound) const {
  if (certified_) {
    const double offset = bound - t_[3][axis];
    const double p = n_[axis] - 2 * det_ * offset;
    const double error = rounding * (n_permanent_[axis] + 2 * std::abs(offset) * det_permanent_);
    if (p > error) return 1;
    if (-p > error) return -1;
  }
  return exact_side(t_, axis, bound);
}

bool Circumcentre::in(const Box<3>& box) const {
  for (int axis = 0; axis < 3; ++axis)
    if (side(axis, box.lo[axis]) < 0 || side(axis, box.hi[axis]) > 0) return false;
  return true;
}

void centred_quadruples(std::span<const Vec<3>> sites, std::span<const PointId> c,
                        const Box<3>& box, std::vector<std::array<std::uint32_t, 4>>& out) {
  const std::size_t k = c.size();
  assert(k <= quadruple_limit);
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = i + 1; j < k; ++j) {
      for (std::size_t l = j + 1; l < k; ++l) {
        for (std::size_t m = l + 1; m < k; ++m) {
          std::array<std::uint32_t, 4> q{index(c[i]), index(c[j]), index(c[l]), index(c[m])};
          const int o = orient(sites[q[0]], sites[q[1]], sites[q[2]], sites[q[3]]);
          if (o == 0) continue;
          if (o < 0) std::swap(q[0], q[1]);
          const std::array<Vec<3>, 4> t{sites[q[0]], sites[q[1]], sites[q[2]], sites[q[3]]};
          if (!Circumcentre(t).in(box)) continue;
          bool empty = true;
          for (std::size_t e = 0; e < k && empty; ++e)
            if (e != i && e != j && e != l && e != m)
              empty = perturbed_in_sphere(t[0], t[1], t[2], t[3], sites[index(c[e])]) < 0;
          if (empty) out.push_back(sorted(q));
        }
      }
    }
  }
}

}  // namespace cdf
