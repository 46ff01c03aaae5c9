#include "dim3/generators.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cdf {

PointSet<3> sphere_points(const Vec<3>& centre, double radius, int n) {
  std::vector<Vec<3>> pts;
  const double golden = std::numbers::pi * (3 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double z = n > 1 ? 1 - 2 * (k + 0.5) / n : 0;
    const double rho = std::sqrt(std::max(0.0, 1 - z * z));
    const double a = golden * k;
    pts.push_back(centre + radius * Vec<3>(rho * std::cos(a), rho * std::sin(a), z));
  }
  return PointSet<3>(std::move(pts));
}

PointSet<3> torus_points(const Vec<3>& centre, double major, double minor, int n) {
  const int around = std::max(3, int(std::lround(std::sqrt(n * major / minor))));
  const int tube = std::max(3, n / around);
  std::vector<Vec<3>> pts;
  pts.reserve(std::size_t(around) * tube);
  for (int i = 0; i < around; ++i) {
    for (int j = 0; j < tube; ++j) {
      const double u = 2 * std::numbers::pi * i / around, v = 2 * std::numbers::pi * j / tube;
      const double w = major + minor * std::cos(v);
      pts.push_back(centre + Vec<3>(w * std::cos(u), w * std::sin(u), minor * std::sin(v)));
    }
  }
  return PointSet<3>(std::move(pts));
}

TriangleMesh box_mesh(const Vec<3>& lo, const Vec<3>& hi) {
  TriangleMesh mesh;
  for (int k = 0; k < 8; ++k)
    mesh.vertices.emplace_back(k & 1 ? hi[0] : lo[0], k & 2 ? hi[1] : lo[1], k & 4 ? hi[2] : lo[2]);
  // Two triangles per face, corners numbered by their bits (x = 1, y = 2, z = 4).
  mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return mesh;
}

TriangleMesh naca_wing_mesh(double thickness, double span, int sections) {
  TriangleMesh mesh;
  const auto half_thickness = [&](double x) {
    return 5 * thickness *
           (0.2969 * std::sqrt(x) - x * (0.1260 + x * (0.3516 - x * (0.2843 - x * 0.1036))));
  };
  // The profile counter-clockwise in (x, z) from the trailing edge, over the upper surface.
  std::vector<Vec<2>> profile;
  const int upper = sections / 2, lower = sections - upper;
  for (int k = 0; k < upper; ++k) {
    const double x = 0.5 * (1 + std::cos(std::numbers::pi * k / upper));
    profile.emplace_back(x, half_thickness(x));
  }
  for (int k = 0; k < lower; ++k) {
    const double x = 0.5 * (1 - std::cos(std::numbers::pi * k / lower));
    profile.emplace_back(x, -half_thickness(x));
  }
  const auto n = static_cast<std::uint32_t>(profile.size());
  for (const double y : {0.0, span})
    for (const Vec<2>& p : profile) mesh.vertices.emplace_back(p[0], y, p[1]);
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t next = (k + 1) % n;
    mesh.triangles.push_back({k, next, n + k});
    mesh.triangles.push_back({next, n + next, n + k});
  }
  // The symmetric profile is convex, so each tip is a fan about its mid-chord point.
  for (const std::uint32_t tip : {0U, 1U}) {
    const auto centre = static_cast<std::uint32_t>(mesh.vertices.size());
    mesh.vertices.emplace_back(0.5, tip * span, 0);
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t a = tip * n + k, b = tip * n + (k + 1) % n;
      mesh.triangles.push_back(tip ? std::array{centre, a, b} : std::array{centre, b, a});
    }
  }
  return mesh;
}

}  // namespace cdf
