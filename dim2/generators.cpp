#include "dim2/generators.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include "core/errors.h"
#include "core/text_fields.h"

namespace cdf {

PointSet<2> circle_points(const Vec<2>& centre, double radius, int n) {
  std::vector<Vec<2>> pts;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * k / n;
    pts.push_back(centre + radius * Vec<2>(std::cos(a), std::sin(a)));
  }
  return PointSet<2>(std::move(pts));
}

PointSet<2> ellipse_points(const Vec<2>& centre, double a, double b, int n) {
  std::vector<Vec<2>> pts;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * std::numbers::pi * k / n;
    pts.push_back(centre + Vec<2>(a * std::cos(t), b * std::sin(t)));
  }
  return PointSet<2>(std::move(pts));
}

PointSet<2> rectangle_points(const Vec<2>& lo, const Vec<2>& hi, double spacing) {
  const std::array<Vec<2>, 4> corners = {lo, Vec<2>(hi.x(), lo.y()), hi, Vec<2>(lo.x(), hi.y())};
  std::vector<Vec<2>> pts;
  for (int side = 0; side < 4; ++side) {
    const Vec<2>& a = corners[side];
    const Vec<2>& b = corners[(side + 1) % 4];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    for (int k = 0; k < n; ++k) pts.push_back(a + (b - a) * (double(k) / n));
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

PointSet<2> naca4_points(const std::string& digits, int n) {
  if (digits.size() != 4 || digits.find_first_not_of("0123456789") != std::string::npos)
    throw InputError("naca: " + quote_input(digits) + " is not four digits");
  const double m = (digits[0] - '0') / 100.0, p = (digits[1] - '0') / 10.0;
  const double t = std::stoi(digits.substr(2)) / 100.0;
  if (t <= 0) throw InputError("naca: zero thickness");
  // Thickness with the closed-trailing-edge coefficient -0.1036; camber line and its slope.
  const auto surface = [&](double x, double side) {
    const double yt = 5 * t *
                      (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
                       0.1036 * x * x * x * x);
    double yc = 0, slope = 0;
    if (m > 0 && x < p) {
      yc = m / (p * p) * (2 * p * x - x * x);
      slope = 2 * m / (p * p) * (p - x);
    } else if (m > 0) {
      yc = m / ((1 - p) * (1 - p)) * (1 - 2 * p + 2 * p * x - x * x);
      slope = 2 * m / ((1 - p) * (1 - p)) * (p - x);
    }
    const double th = std::atan(slope);
    return Vec<2>(x - side * yt * std::sin(th), yc + side * yt * std::cos(th));
  };
  const int upper = n / 2, lower = n - upper;  // upper: TE..just before LE; lower: LE..before TE
  std::vector<Vec<2>> pts;
  pts.reserve(n);
  for (int k = 0; k < upper; ++k) {
    const double x = 0.5 * (1 + std::cos(std::numbers::pi * k / upper));
    pts.push_back(surface(x, 1));
  }
  for (int k = 0; k < lower; ++k) {
    const double x = 0.5 * (1 - std::cos(std::numbers::pi * k / lower));
    pts.push_back(surface(x, -1));
  }
  return PointSet<2>(std::move(pts));
}

std::vector<Vec<2>> delaunay_sites(const std::string& kind, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g(0, 1);
  const double scale = 1 << 20;
  std::set<std::pair<long, long>> seen;
  std::vector<Vec<2>> out;
  auto add = [&](double x, double y) {
    const long ix = std::clamp(long(x * scale), 0L, long(scale) - 1);
    const long iy = std::clamp(long(y * scale), 0L, long(scale) - 1);
    if (seen.insert({ix, iy}).second) out.emplace_back(double(ix), double(iy));
  };
  if (kind == "pairs") {
    // Pairs one unit apart on a grid of 2^30: Voronoi edges 2^-30 of the extent long, below
    // the quadtree's deepest level.
    std::uniform_int_distribution<long> coord(0, (1L << 30) - 2);
    for (int k = 0; int(out.size()) < n; ++k) {
      const long x = coord(rng), y = coord(rng);
      out.emplace_back(double(x), double(y));
      out.emplace_back(double(x + (k % 2)), double(y + 1 - (k % 2)));
    }
    return out;
  }
  if (kind == "circle") {
    // All 324 integer points of the circle of radius 5 * 13 * 17 * 29: co-circular, one
    // Voronoi vertex shared by every cell (n is ignored).
    const long r = 5L * 13 * 17 * 29, c = 1L << 19;
    for (long x = -r; x <= r; ++x) {
      const auto y = long(std::llround(std::sqrt(double(r * r - x * x))));
      if (x * x + y * y != r * r) continue;
      out.emplace_back(double(c + x), double(c + y));
      if (y != 0) out.emplace_back(double(c + x), double(c - y));
    }
    return out;
  }
  if (kind == "lattice") {
    const int m = std::max(2, int(std::sqrt(double(n))));
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) add((i + 0.5) / m, (j + 0.5) / m);
    return out;
  }
  if (kind != "uniform" && kind != "clustered" && kind != "graded")
    throw InputError("sites: no kind " + quote_input(kind) +
                     " (uniform, clustered, graded, pairs, circle, lattice)");
  std::vector<Vec<2>> centres(5);
  for (auto& c : centres) c = {0.2 + 0.6 * u(rng), 0.2 + 0.6 * u(rng)};
  for (int k = 0; int(out.size()) < n && k < 20 * n; ++k) {
    if (kind == "uniform") {
      add(u(rng), u(rng));
    } else if (kind == "clustered") {
      const Vec<2>& c = centres[k % 5];
      add(c.x() + 0.03 * g(rng), c.y() + 0.03 * g(rng));
    } else {
      const double x = u(rng), side = u(rng) < 0.5 ? -1 : 1;
      add(x, 0.5 + 0.3 * std::sin(6 * x) + side * 1e-5 * std::pow(1.3, 40 * u(rng)));
    }
  }
  return out;
}

}  // namespace cdf
