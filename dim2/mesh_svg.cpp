#include "dim2/mesh_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cdf {
namespace {

bool meets(const Box<2>& a, const Box<2>& b) {
  return a.lo.x() <= b.hi.x() && b.lo.x() <= a.hi.x() && a.lo.y() <= b.hi.y() &&
         b.lo.y() <= a.hi.y();
}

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
  const Vec<2> extent = view.hi - view.lo;
  const double scale = 800 / extent.maxCoeff();
  const double width = extent.x() * scale, height = extent.y() * scale;
  const auto sx = [&](double x) { return (x - view.lo.x()) * scale; };
  const auto sy = [&](double y) { return height - (y - view.lo.y()) * scale; };
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
                "viewBox=\"0 0 %.3f %.3f\">\n<rect width=\"100%%\" height=\"100%%\" "
                "fill=\"#ffffff\"/>\n",
                width, height, width, height);
  out << buf << "<g fill=\"none\" stroke=\"#e74c3c\" stroke-width=\"0.3\">\n";
  const Tree<2>& tree = field.tree();
  for (const NodeId n : tree.leaves()) {
    const Box<2> b = tree.box(n);
    if (!meets(b, view)) continue;
    std::snprintf(buf, sizeof buf, "<rect x=\"%.3f\" y=\"%.3f\" width=\"%.3f\" height=\"%.3f\"/>\n",
                  sx(b.lo.x()), sy(b.hi.y()), (b.hi.x() - b.lo.x()) * scale,
                  (b.hi.y() - b.lo.y()) * scale);
    out << buf;
  }
  out << "</g>\n";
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
      if (!meets({a.cwiseMin(b), a.cwiseMax(b)}, view)) continue;
      std::snprintf(buf, sizeof buf, "<line x1=\"%.3f\" y1=\"%.3f\" x2=\"%.3f\" y2=\"%.3f\"/>\n",
                    sx(a.x()), sy(a.y()), sx(b.x()), sy(b.y()));
      out << buf;
    }
    out << "</g>\n";
  }
  out << "<g fill=\"#000000\">\n";
  const double r = 1.2;
  for (const Vec<2>& p : field.points().coords()) {
    if (!meets({p, p}, view)) continue;
    std::snprintf(buf, sizeof buf, "<circle cx=\"%.3f\" cy=\"%.3f\" r=\"%.1f\"/>\n", sx(p.x()),
                  sy(p.y()), r);
    out << buf;
  }
  out << "</g>\n</svg>\n";
}

}  // namespace cdf
