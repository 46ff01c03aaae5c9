#include "dim2/voronoi_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/text_fields.h"

namespace cdf {

void write_voronoi_edges(std::span<const std::array<std::uint32_t, 2>> edges, std::ostream& out) {
  out << "i,j\n";
  for (const auto& e : edges) out << e[0] << ',' << e[1] << '\n';
}

void write_triangles_vtu(std::span<const Vec<2>> sites,
                         std::span<const std::array<std::uint32_t, 3>> triangles,
                         std::ostream& out) {
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
         "<UnstructuredGrid>\n<Piece NumberOfPoints=\""
      << sites.size() << "\" NumberOfCells=\"" << triangles.size()
      << "\">\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec<2>& x : sites) out << format_real(x.x()) << ' ' << format_real(x.y()) << " 0\n";
  out << "</DataArray>\n</Points>\n<Cells>\n"
         "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& t : triangles) out << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t k = 1; k <= triangles.size(); ++k) out << 3 * k << '\n';
  out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < triangles.size(); ++k) out << "5\n";
  out << "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

namespace {

/// Whether the box spanned by a and b meets the view: what lies outside is not written.
bool in_view(const Box<2>& view, const Vec<2>& a, const Vec<2>& b) {
  return std::max(a.x(), b.x()) >= view.lo.x() && std::min(a.x(), b.x()) <= view.hi.x() &&
         std::max(a.y(), b.y()) >= view.lo.y() && std::min(a.y(), b.y()) <= view.hi.y();
}

}  // namespace

void write_voronoi_svg(const VoronoiPicture& picture, const Box<2>& view, std::ostream& out) {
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
  out << buf;
  if (picture.quadtree) {
    out << "<g fill=\"none\" stroke=\"#e74c3c\" stroke-width=\"0.3\">\n";
    const Tree<2>& tree = picture.quadtree->tree();
    for (const NodeId n : tree.leaves()) {
      const Box<2> b = tree.box(n);
      if (!in_view(view, b.lo, b.hi)) continue;
      std::snprintf(buf, sizeof buf,
                    "<rect x=\"%.3f\" y=\"%.3f\" width=\"%.3f\" height=\"%.3f\"/>\n", sx(b.lo.x()),
                    sy(b.hi.y()), (b.hi.x() - b.lo.x()) * scale, (b.hi.y() - b.lo.y()) * scale);
      out << buf;
    }
    out << "</g>\n";
  }
  auto lines = [&](const char* colour, double stroke, auto&& pairs) {
    std::snprintf(buf, sizeof buf, "<g stroke=\"%s\" stroke-width=\"%.1f\">\n", colour, stroke);
    out << buf;
    for (const auto& e : pairs) {
      const Vec<2>&a = picture.sites[e[0]], &b = picture.sites[e[1]];
      if (!in_view(view, a, b)) continue;
      std::snprintf(buf, sizeof buf, "<line x1=\"%.3f\" y1=\"%.3f\" x2=\"%.3f\" y2=\"%.3f\"/>\n",
                    sx(a.x()), sy(a.y()), sx(b.x()), sy(b.y()));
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
      if (!in_view(view, p, p)) continue;
      std::snprintf(buf, sizeof buf, "<circle cx=\"%.3f\" cy=\"%.3f\" r=\"%.2f\"/>\n", sx(p.x()),
                    sy(p.y()), r);
      out << buf;
    }
    out << "</g>\n";
  };
  dots("#95a5a6", picture.ghosts);
  dots("#000000", picture.sites);
  out << "</svg>\n";
}

}  // namespace cdf
