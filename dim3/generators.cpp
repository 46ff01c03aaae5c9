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

}  // namespace cdf
