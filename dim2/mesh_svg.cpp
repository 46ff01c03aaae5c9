#include "dim2/mesh_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dim2/svg_canvas.h"

namespace cdf {
namespace {

const char* colour(EdgeKind kind) {
  switch (kind) {
    case EdgeKind::surface:
      return "#1e8c3a";
    case EdgeKind::contour:
      return "#1f4fd1";
    case EdgeKind::merged:
      return "#e67e22";
    case EdgeKind::correspondence:
      return "#8e44ad";
    case EdgeKind::joining:
      break;
  }
  return "#7f8c8d";
}

}  // namespace

void write_mesh_svg(const Field<2>& field, const PolygonMesh& mesh,
                    const std::optional<Box<2>>& window, std::ostream& out) {
  const Box<2> view = window ? *window : field.tree().root_box();
  const SvgCanvas canvas(view);
  const auto sx = [&](double x) { return canvas.x(x); };
  const auto sy = [&](double y) { return canvas.y(y); };
  char buf[256];
  canvas.begin(out);
  canvas.leaves(field.tree(), out);
  for (const EdgeKind kind : {EdgeKind::correspondence, EdgeKind::joining, EdgeKind::merged,
                              EdgeKind::contour, EdgeKind::surface}) {
    const double stroke = kind == EdgeKind::surface ? 1.6 : 0.9;
    std::snprintf(buf, sizeof buf, "<g stroke=\"%s\" stroke-width=\"%.1f\">\n", colour(kind),
                  stroke);
    out << buf;
    for (const MeshEdge& e : mesh.edges) {
      if (e.kind != kind) continue;
      const Vec<2>& a = mesh.nodes[e.a];
      const Vec<2>& b = mesh.nodes[e.b];
      if (!canvas.shows(a, b)) continue;
      std::snprintf(buf, sizeof buf, "<line x1=\"%.3f\" y1=\"%.3f\" x2=\"%.3f\" y2=\"%.3f\"/>\n",
                    sx(a.x()), sy(a.y()), sx(b.x()), sy(b.y()));
      out << buf;
    }
    out << "</g>\n";
  }
  out << "<g fill=\"#000000\">\n";
  const double r = 1.2;
  for (const Vec<2>& p : field.points().coords()) {
    if (!canvas.shows(p, p)) continue;
    std::snprintf(buf, sizeof buf, "<circle cx=\"%.3f\" cy=\"%.3f\" r=\"%.1f\"/>\n", sx(p.x()),
                  sy(p.y()), r);
    out << buf;
  }
  out << "</g>\n</svg>\n";
}

}  // namespace cdf
