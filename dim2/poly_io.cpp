#include "dim2/poly_io.h"

#include <fstream>

#include "core/disjoint_sets.h"
#include "core/errors.h"
#include "core/text_fields.h"

namespace cdf {
namespace {

/// Lines with content, comments removed, each with its line number.
class Lines {
 public:
  Lines(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}

  /// The next line's fields. @throw InputError at the end of the file, naming `wanted`
  std::vector<std::string_view> next(const char* wanted) {
    while (std::getline(in_, text_)) {
      ++line_;
      auto fields = split_fields(std::string_view(text_).substr(0, text_.find('#')));
      if (!fields.empty()) return fields;
    }
    throw InputError(name_ + ":" + std::to_string(line_) + ": the file ends before " + wanted);
  }
  std::string where() const { return name_ + ":" + std::to_string(line_); }

 private:
  std::istream& in_;
  std::string name_, text_;
  std::size_t line_ = 0;
};

std::uint32_t count(const std::vector<std::string_view>& f, std::size_t k, const Lines& lines,
                    const char* what) {
  if (f.size() <= k) throw InputError(lines.where() + ": missing " + what);
  return parse_index(f[k], lines.where());
}

}  // namespace

PolyFile read_poly(std::istream& in, const std::string& name) {
  Lines lines(in, name);
  PolyFile poly;
  auto f = lines.next("the vertex count");
  const std::uint32_t n = count(f, 0, lines, "the vertex count");
  if (n == 0)
    throw InputError(lines.where() + ": vertices in a separate .node file are not supported");
  if (f.size() > 1 && parse_index(f[1], lines.where()) != 2)
    throw InputError(lines.where() + ": the dimension must be 2");
  const std::uint32_t attributes = f.size() > 2 ? parse_index(f[2], lines.where()) : 0;
  std::uint32_t first = 0;
  for (std::uint32_t k = 0; k < n; ++k) {
    f = lines.next("the last vertex");
    if (f.size() < 3 + std::size_t(attributes))
      throw InputError(lines.where() + ": a vertex needs a number, two coordinates and " +
                       std::to_string(attributes) + " attributes");
    const std::uint32_t id = parse_index(f[0], lines.where());
    if (k == 0) first = id;
    if (first > 1 || id != first + k)
      throw InputError(lines.where() + ": vertex " + std::string(f[0]) + " out of order");
    poly.vertices.emplace_back(parse_real(f[1], lines.where()), parse_real(f[2], lines.where()));
  }
  f = lines.next("the segment count");
  const std::uint32_t m = count(f, 0, lines, "the segment count");
  for (std::uint32_t k = 0; k < m; ++k) {
    f = lines.next("the last segment");
    if (f.size() < 3)
      throw InputError(lines.where() + ": a segment needs a number and two vertices");
    std::array<std::uint32_t, 2> s{};
    for (int e = 0; e < 2; ++e) {
      const std::uint32_t v = parse_index(f[1 + e], lines.where());
      if (v < first || v - first >= n)
        throw InputError(lines.where() + ": segment " + std::string(f[0]) + " names vertex " +
                         std::string(f[1 + e]) + ", which does not exist");
      s[e] = v - first;
    }
    if (poly.vertices[s[0]] == poly.vertices[s[1]])
      throw InputError(lines.where() + ": segment " + std::string(f[0]) + " has zero length");
    poly.segments.push_back(s);
  }
  f = lines.next("the hole count");
  const std::uint32_t h = count(f, 0, lines, "the hole count");
  for (std::uint32_t k = 0; k < h; ++k) {
    f = lines.next("the last hole");
    if (f.size() < 3)
      throw InputError(lines.where() + ": a hole needs a number and two coordinates");
    poly.holes.emplace_back(parse_real(f[1], lines.where()), parse_real(f[2], lines.where()));
  }
  return poly;
}

PolyFile read_poly_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open for reading");
  return read_poly(in, path);
}

void write_poly(const PolyFile& poly, std::ostream& out) {
  out << "# vertices: number x y\n" << poly.vertices.size() << " 2 0 0\n";
  for (std::size_t i = 0; i < poly.vertices.size(); ++i)
    out << i + 1 << ' ' << real_text(poly.vertices[i].x()) << ' ' << real_text(poly.vertices[i].y())
        << '\n';
  out << "# segments: number from to\n" << poly.segments.size() << " 0\n";
  for (std::size_t j = 0; j < poly.segments.size(); ++j)
    out << j + 1 << ' ' << poly.segments[j][0] + 1 << ' ' << poly.segments[j][1] + 1 << '\n';
  out << "# holes: number x y\n" << poly.holes.size() << '\n';
  for (std::size_t k = 0; k < poly.holes.size(); ++k)
    out << k + 1 << ' ' << real_text(poly.holes[k].x()) << ' ' << real_text(poly.holes[k].y())
        << '\n';
}

PointSet<2> sample_segments(const PolyFile& poly, int per_segment) {
  // Curves are the connected components of the segment graph (union-find over vertices).
  DisjointSets curves_of(poly.vertices.size());
  for (const auto& s : poly.segments) curves_of.join_under(s[1], s[0]);
  std::vector<std::uint32_t> curve(poly.vertices.size(), UINT32_MAX);
  std::uint32_t curves = 0;
  std::vector<Vec<2>> pts;
  std::vector<std::uint32_t> objects;
  for (const auto& s : poly.segments) {
    std::uint32_t& c = curve[curves_of.find(s[0])];
    if (c == UINT32_MAX) c = curves++;
    const Vec<2>& a = poly.vertices[s[0]];
    const Vec<2>& b = poly.vertices[s[1]];
    for (int k = 0; k < per_segment; ++k) {
      pts.push_back(a + (b - a) * (double(k) / per_segment));
      objects.push_back(c);
    }
  }
  return PointSet<2>(std::move(pts), std::move(objects));
}

Surface poly_surface(const PolyFile& poly, int per_segment) {
  Surface s{sample_segments(poly, per_segment), {}};
  const auto n = static_cast<std::uint32_t>(per_segment);
  std::vector<std::uint32_t> at_vertex(poly.vertices.size(), UINT32_MAX);
  for (std::uint32_t i = 0; i < poly.segments.size(); ++i)
    if (at_vertex[poly.segments[i][0]] == UINT32_MAX) at_vertex[poly.segments[i][0]] = i * n;
  for (std::uint32_t i = 0; i < poly.segments.size(); ++i) {
    link_chain(s.links, i * n, n, false);
    const std::uint32_t end = at_vertex[poly.segments[i][1]];
    if (end != UINT32_MAX) s.links.push_back({i * n + n - 1, end});
  }
  return s;
}

}  // namespace cdf
