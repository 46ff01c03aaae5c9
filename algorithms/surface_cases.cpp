/// The thesis's surface-oriented meshing cases (Figs. 4.3 and 5.1 to 5.21), with its parameters.
#include <cmath>
#include <functional>
#include <numbers>

#include "algorithms/case_registry.h"
#include "algorithms/cases.h"
#include "core/errors.h"
#include "core/levels.h"
#include "dim2/generators.h"
#include "dim2/image_surface.h"
#include "dim2/poly_io.h"

namespace cdf {
namespace {

std::vector<Vec<2>> coords_of(const PointSet<2>& points) {
  return {points.coords().begin(), points.coords().end()};
}

Surface chain(const PointSet<2>& points, bool closed) {
  ChainSet chains;
  chains.add(coords_of(points), closed);
  return chains.surface();
}

/// A black-on-white image of `width` x `height` pixels, black where `inside` holds at the pixel
/// centre (x right, y up, in pixels).
GrayImage draw(int width, int height, const std::function<bool(double, double)>& inside) {
  GrayImage image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height, 255)};
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c)
      if (inside(c + 0.5, height - r - 0.5)) image.gray[std::size_t(r) * width + c] = 0;
  return image;
}

/// Within `radius` of the segment [a, b].
bool in_capsule(double x, double y, const Vec<2>& a, const Vec<2>& b, double radius) {
  const Vec<2> p(x, y), ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).squaredNorm() <= radius * radius;
}

SurfaceCase image_case(std::string name, std::string description, GrayImage image,
                       std::optional<Box<2>> window) {
  SurfaceCase c{std::move(name),   std::move(description), {}, {},
                std::move(window), std::move(image),       {}};
  c.surface = image_surface(*c.image, {}, c.name);
  // Thesis 5.1.3: 100 levels every 5 pixels, leaves of 5 pixels, both kinds of merged region.
  for (int k = 1; k <= 100; ++k) c.job.levels.push_back(5.0 * k);
  c.job.min_leaf = 5;
  c.job.subsamples = 5;
  c.job.merge = {true, true};
  // The thesis's root is the image (5.1.5: the root chops the outer levels).
  c.job.root = Cube<2>{Vec<2>(0, 0), double(std::max(c.image->width, c.image->height))};
  return c;
}

SurfaceCase circle() {
  SurfaceCase c{"circle",
                "Fig. 4.3: 50 points on a circle of radius 1 at (4,4), levels 0, .7, 2, 5, leaf .2",
                chain(circle_points(Vec<2>(4, 4), 1, 50), true),
                {},
                {},
                {},
                {}};
  c.job.levels = {0, 0.7, 2, 5};
  c.job.min_leaf = 0.2;
  return c;
}

SurfaceCase sine(std::string name, std::string description) {
  SurfaceCase c{std::move(name),
                std::move(description),
                chain(sine_points(0, 4 * std::numbers::pi, 1, 252), false),
                {},
                {},
                {},
                {}};
  c.job.levels = {0, 1, 2, 3};
  c.job.subsamples = 5;
  c.job.min_leaf = 0.4;
  return c;
}

SurfaceCase sine_base() {
  return sine("sine", "Fig. 5.1: sine curve, levels 0, 1, 2, 3, 5 subsamples, leaf .4");
}

SurfaceCase sine_coarse() {
  SurfaceCase c =
      sine("sine-coarse-subsampling", "Fig. 5.2: the sine base case subsampled once (2)");
  c.job.subsamples = 2;
  return c;
}

SurfaceCase sine_fine() {
  SurfaceCase c = sine("sine-fine-leaf", "Fig. 5.3: the sine base case with leaf .05");
  c.job.min_leaf = 0.05;
  return c;
}

SurfaceCase sine_levels() {
  SurfaceCase c = sine("sine-levels", "Fig. 5.4: the sine base case with levels 0, .5, 1, 4");
  c.job.levels = {0, 0.5, 1, 4};
  return c;
}

SurfaceCase rectangle_diamond() {
  return image_case("rectangle-diamond",
                    "Figs. 5.5-5.9: a rectangle and a diamond in a 500x400 image, 100 levels "
                    "every 5 px, leaf 5 px, merged interior and between",
                    draw(500, 400,
                         [](double x, double y) {
                           const bool rectangle = x >= 60 && x <= 260 && y >= 150 && y <= 250;
                           const bool diamond = std::abs(x - 370) + std::abs(y - 200) <= 80;
                           return rectangle || diamond;
                         }),
                    Box<2>{Vec<2>(230, 130), Vec<2>(330, 270)});
}

SurfaceCase donut() {
  return image_case("donut",
                    "Figs. 5.10-5.13: a ring between an outer and an inner ellipse in a 500x400 "
                    "image, 100 levels every 5 px, leaf 5 px, merged interior and between",
                    draw(500, 400,
                         [](double x, double y) {
                           const double u = (x - 250) / 220, v = (y - 200) / 160;
                           const double p = (x - 250) / 55, q = (y - 200) / 39;
                           return u * u + v * v <= 1 && p * p + q * q > 1;
                         }),
                    Box<2>{Vec<2>(150, 120), Vec<2>(350, 280)});
}

SurfaceCase branch() {
  return image_case("branch",
                    "Figs. 5.14-5.16: a branch drawn as four separate strokes in a 500x400 image, "
                    "100 levels every 5 px, leaf 5 px, merged interior and between",
                    draw(500, 400,
                         [](double x, double y) {
                           return in_capsule(x, y, {250, 30}, {250, 190}, 10) ||
                                  in_capsule(x, y, {228, 222}, {110, 330}, 8) ||
                                  in_capsule(x, y, {272, 222}, {390, 330}, 8) ||
                                  in_capsule(x, y, {250, 225}, {250, 370}, 8);
                         }),
                    Box<2>{Vec<2>(150, 150), Vec<2>(350, 300)});
}

SurfaceCase naca0012() {
  // 533 boundary segments; one surface point at the start of each (thesis 5.1.4).
  const PointSet<2> airfoil = naca4_points("0012", 533);
  PolyFile poly;
  poly.vertices = coords_of(airfoil);
  const auto n = static_cast<std::uint32_t>(poly.vertices.size());
  for (std::uint32_t i = 0; i < n; ++i) poly.segments.push_back({i, (i + 1) % n});
  SurfaceCase c{"naca0012",
                "Figs. 5.17-5.19: NACA0012 from 533 segments, 20 levels from .005 growing by "
                "1.1, leaf .005",
                poly_surface(poly, 1),
                {},
                Box<2>{Vec<2>(-0.05, -0.1), Vec<2>(0.25, 0.1)},
                {},
                poly};
  c.job.levels = parse_levels("geom:0.005,1.1,20");
  c.job.min_leaf = 0.005;
  // A root of 512 leaves of .005 about the chord, so the leaves are .005 as the thesis says.
  c.job.root = Cube<2>{Vec<2>(0.5 - 1.28, -1.28), 2.56};
  return c;
}

/// A curve thickened on one side by rows of points along its normal, so that the offsets on
/// the two sides fall in separate leaves (thesis 5.1.4).
Surface thick(const std::vector<Vec<2>>& curve, double spacing, int rows) {
  ChainSet chains;
  chains.add(curve, false);
  std::vector<Vec<2>> body;
  for (std::size_t i = 0; i < curve.size(); ++i) {
    const Vec<2> along = curve[std::min(i + 1, curve.size() - 1)] - curve[i > 0 ? i - 1 : 0];
    const Vec<2> normal = Vec<2>(-along.y(), along.x()).normalized();
    for (int k = 1; k <= rows; ++k) body.push_back(curve[i] - k * spacing * normal);
  }
  chains.add_body(body, 0);
  return chains.surface();
}

SurfaceCase viscous(std::string name, std::string description, const PointSet<2>& curve) {
  SurfaceCase c{std::move(name),
                std::move(description),
                thick(coords_of(curve), 0.02, 10),
                {},
                Box<2>{Vec<2>(1, -0.5), Vec<2>(2, 0.5)},
                {},
                {}};
  c.job.levels = parse_levels("geom:0.01,1.25,12");
  c.job.min_leaf = 0.1;
  return c;
}

SurfaceCase viscous_line() {
  return viscous("viscous-line",
                 "Fig. 5.20: a line thickened below, 12 levels from .01 growing by 1.25, leaf .1",
                 sine_points(0, 4, 0, 201));
}

SurfaceCase viscous_sine() {
  return viscous("viscous-sine",
                 "Fig. 5.21: a sine curve thickened below, 12 levels from .01 growing by 1.25, "
                 "leaf .1",
                 sine_points(0, 2 * std::numbers::pi, 0.5, 315));
}

constexpr CaseEntry<SurfaceCase> surface_entries[] = {
    {"circle", circle},
    {"sine", sine_base},
    {"sine-coarse-subsampling", sine_coarse},
    {"sine-fine-leaf", sine_fine},
    {"sine-levels", sine_levels},
    {"rectangle-diamond", rectangle_diamond},
    {"donut", donut},
    {"branch", branch},
    {"naca0012", naca0012},
    {"viscous-line", viscous_line},
    {"viscous-sine", viscous_sine},
};

}  // namespace

bool is_surface_case(const std::string& name) {
  return has_case<SurfaceCase>(surface_entries, name);
}

std::vector<std::pair<std::string, std::string>> list_surface_cases() {
  return describe_cases<SurfaceCase>(surface_entries);
}

SurfaceCase surface_case(const std::string& name) {
  return make_case<SurfaceCase>(surface_entries, name);
}

}  // namespace cdf
