#include "dim2/quadtree_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/text_out.h"

namespace cdf {
namespace {

/// A perceptually ordered ramp from dark blue (near the points) to pale yellow (far).
std::string ramp(double t) {
  static constexpr double stops[][3] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(t, 0.0, 1.0) * 4;
  const int i = std::min(3, int(t));
  const double f = t - i;
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x",
                int(std::lround(stops[i][0] + f * (stops[i + 1][0] - stops[i][0]))),
                int(std::lround(stops[i][1] + f * (stops[i + 1][1] - stops[i][1]))),
                int(std::lround(stops[i][2] + f * (stops[i + 1][2] - stops[i][2]))));
  return buf;
}

}  // namespace

void write_quadtree_svg(const Field<2>& field, std::ostream& out) {
  const Tree<2>& tree = field.tree();
  const double size = 800, scale = size / tree.root_side();
  const Vec<2>& lo = tree.root_lo();
  const auto sx = [&](double x) { return (x - lo[0]) * scale; };
  const auto sy = [&](double y) { return size - (y - lo[1]) * scale; };
  const auto leaves = tree.leaves();
  double far = 0;
  for (NodeId n : leaves) far = std::max(far, std::sqrt(field.dmin2(n)));
  TextOut text(out);
  const FixedText side = fixed_text(size, 0);
  text << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << side << "\" height=\"" << side
       << "\" viewBox=\"0 0 " << side << ' ' << side
       << "\">\n<g stroke=\"#c0392b\" stroke-width=\"0.4\">\n";
  for (NodeId n : leaves) {
    const Box<2> b = tree.box(n);
    const double t = far > 0 ? std::sqrt(field.dmin2(n)) / far : 0;
    text << "<rect x=\"" << fixed_text(sx(b.lo[0]), 3) << "\" y=\"" << fixed_text(sy(b.hi[1]), 3)
         << "\" width=\"" << fixed_text((b.hi[0] - b.lo[0]) * scale, 3) << "\" height=\""
         << fixed_text((b.hi[1] - b.lo[1]) * scale, 3) << "\" fill=\"" << ramp(std::sqrt(t))
         << "\"/>\n";
  }
  text << "</g>\n<g fill=\"#ffffff\" stroke=\"#000000\" stroke-width=\"0.6\">\n";
  const double r = std::clamp(400.0 / std::sqrt(double(field.points().size()) + 1), 1.0, 4.0);
  for (const Vec<2>& p : field.points().coords()) {
    text << "<circle cx=\"" << fixed_text(sx(p[0]), 3) << "\" cy=\"" << fixed_text(sy(p[1]), 3)
         << "\" r=\"" << fixed_text(r, 2) << "\"/>\n";
  }
  text << "</g>\n</svg>\n";
}

}  // namespace cdf
