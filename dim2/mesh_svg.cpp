#include "dim2/mesh_svg.h"

#include <algorithm>
#include <cmath>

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
  const auto sx = [&](double x) { return fixed_text(canvas.x(x), 3); };
  const auto sy = [&](double y) { return fixed_text(canvas.y(y), 3); };
  TextOut text(out);
  canvas.begin(text);
  canvas.leaves(field.tree(), text);
  for (const EdgeKind kind : {EdgeKind::correspondence, EdgeKind::joining, EdgeKind::merged,
                              EdgeKind::contour, EdgeKind::surface}) {
    const double stroke = kind == EdgeKind::surface ? 1.6 : 0.9;
    text << "<g stroke=\"" << colour(kind) << "\" stroke-width=\"" << fixed_text(stroke, 1)
         << "\">\n";
    for (const MeshEdge& e : mesh.edges) {
      if (e.kind != kind) continue;
      const Vec<2>& a = mesh.nodes[e.a];
      const Vec<2>& b = mesh.nodes[e.b];
      if (!canvas.shows(a, b)) continue;
      text << "<line x1=\"" << sx(a.x()) << "\" y1=\"" << sy(a.y()) << "\" x2=\"" << sx(b.x())
           << "\" y2=\"" << sy(b.y()) << "\"/>\n";
    }
    text << "</g>\n";
  }
  text << "<g fill=\"#000000\">\n";
  const double r = 1.2;
  for (const Vec<2>& p : field.points().coords()) {
    if (!canvas.shows(p, p)) continue;
    text << "<circle cx=\"" << sx(p.x()) << "\" cy=\"" << sy(p.y()) << "\" r=\"" << fixed_text(r, 1)
         << "\"/>\n";
  }
  text << "</g>\n</svg>\n";
}

}  // namespace cdf
