#include "dim2/voronoi_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/text_fields.h"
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

void write_voronoi_svg(const VoronoiPicture& picture, const Box<2>& view, std::ostream& out) {
  const SvgCanvas canvas(view);
  char buf[256];
  canvas.begin(out);
  if (picture.quadtree) canvas.leaves(*picture.quadtree, out);
  auto lines = [&](const char* colour, double stroke, auto&& pairs) {
    std::snprintf(buf, sizeof buf, "<g stroke=\"%s\" stroke-width=\"%.1f\">\n", colour, stroke);
    out << buf;
    for (const auto& e : pairs) {
      const Vec<2>&a = picture.sites[e[0]], &b = picture.sites[e[1]];
      if (!canvas.shows(a, b)) continue;
      std::snprintf(buf, sizeof buf, "<line x1=\"%.3f\" y1=\"%.3f\" x2=\"%.3f\" y2=\"%.3f\"/>\n",
                    canvas.x(a.x()), canvas.y(a.y()), canvas.x(b.x()), canvas.y(b.y()));
      out << buf;
    }
    out << "</g>\n";
  };
  lines("#1f4fd1", 0.8, picture.edges);
  lines("#1e8c3a", 1.8, picture.boundary);
  const double r = std::clamp(300.0 / std::sqrt(double(picture.sites.size()) + 1), 0.8, 3.0);
  auto dots = [&](const char* colour, std::span<const Vec<2>> points) {
    std::snprintf(buf, sizeof buf, "<g fill=\"%s\">\n", colour);
    out << buf;
    for (const Vec<2>& p : points) {
      if (!canvas.shows(p, p)) continue;
      std::snprintf(buf, sizeof buf, "<circle cx=\"%.3f\" cy=\"%.3f\" r=\"%.2f\"/>\n",
                    canvas.x(p.x()), canvas.y(p.y()), r);
      out << buf;
    }
    out << "</g>\n";
  };
  dots("#95a5a6", picture.ghosts);
  dots("#000000", picture.sites);
  out << "</svg>\n";
}

}  // namespace cdf
