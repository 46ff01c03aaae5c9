#include "dim2/generators.h"

#include <cmath>
#include <numbers>

namespace cdf {

PointSet<2> circle_points(const Vec<2>& centre, double radius, int n) {
  std::vector<Vec<2>> pts;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * k / n;
    pts.push_back(centre + radius * Vec<2>(std::cos(a), std::sin(a)));
  }
  return PointSet<2>(std::move(pts));
}

PointSet<2> sine_points(double x0, double x1, double amplitude, int n) {
  std::vector<Vec<2>> pts;
  for (int k = 0; k < n; ++k) {
    const double x = n > 1 ? x0 + (x1 - x0) * k / (n - 1) : x0;
    pts.emplace_back(x, amplitude * std::sin(x));
  }
  return PointSet<2>(std::move(pts));
}

}  // namespace cdf
