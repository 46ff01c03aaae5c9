#include "dim2/voronoi_io.h"

#include <algorithm>
#include <cmath>

#include "core/text_fields.h"
#include "core/text_out.h"
#include "core/vtu_text.h"
#include "dim2/svg_canvas.h"

namespace cdf {

void write_triangles_vtu(std::span<const Vec<2>> sites,
                         std::span<const std::array<std::uint32_t, 3>> triangles,
                         std::ostream& stream) {
  TextOut out(stream);
  begin_unstructured_grid(sites.size(), triangles.size(), out);
  write_vtu_points<2>(sites, out);
  write_uniform_cells<3>(triangles, 5, {0, 1, 2}, out);  // VTK_TRIANGLE
  end_unstructured_grid(out);
}

void write_voronoi_svg(const VoronoiPicture& picture, const Box<2>& view, std::ostream& stream) {
  const SvgCanvas canvas(view);
  TextOut out(stream);
  canvas.begin(out);
  if (picture.quadtree) canvas.leaves(*picture.quadtree, out);
  const auto sx = [&](double x) { return fixed_text(canvas.x(x), 3); };
  const auto sy = [&](double y) { return fixed_text(canvas.y(y), 3); };
  auto lines = [&](const char* colour, double stroke, auto&& pairs) {
    out << "<g stroke=\"" << colour << "\" stroke-width=\"" << fixed_text(stroke, 1) << "\">\n";
    for (const auto& e : pairs) {
      const Vec<2>&a = picture.sites[e[0]], &b = picture.sites[e[1]];
      if (!canvas.shows(a, b)) continue;
      out << "<line x1=\"" << sx(a.x()) << "\" y1=\"" << sy(a.y()) << "\" x2=\"" << sx(b.x())
          << "\" y2=\"" << sy(b.y()) << "\"/>\n";
    }
    out << "</g>\n";
  };
  lines("#1f4fd1", 0.8, picture.edges);
  lines("#1e8c3a", 1.8, picture.boundary);
  const double r = std::clamp(300.0 / std::sqrt(double(picture.sites.size()) + 1), 0.8, 3.0);
  auto dots = [&](const char* colour, std::span<const Vec<2>> points) {
    out << "<g fill=\"" << colour << "\">\n";
    for (const Vec<2>& p : points) {
      if (!canvas.shows(p, p)) continue;
      out << "<circle cx=\"" << sx(p.x()) << "\" cy=\"" << sy(p.y()) << "\" r=\""
          << fixed_text(r, 2) << "\"/>\n";
    }
    out << "</g>\n";
  };
  dots("#95a5a6", picture.ghosts);
  dots("#000000", picture.sites);
  out << "</svg>\n";
}

}  // namespace cdf
