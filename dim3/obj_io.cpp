#include <charconv>

#include "core/errors.h"
#include "core/text_fields.h"
#include "core/text_out.h"
#include "dim3/triangle_mesh.h"

namespace cdf {
namespace {

/// The vertex of a face token "i", "i/t", "i//n" or "i/t/n": 1-based, or negative counting back
/// from the last vertex read.
std::uint32_t face_vertex(std::string_view token, std::size_t vertices, const std::string& where) {
  const std::string_view number = token.substr(0, token.find('/'));
  long long i = 0;
  const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), i);
  if (error != std::errc() || end != number.data() + number.size())
    throw InputError(where + ": " + quote_input(token) + " is not a vertex index");
  const long long n = static_cast<long long>(vertices);
  const long long zero_based = i > 0 ? i - 1 : n + i;
  if (i == 0 || zero_based < 0 || zero_based >= n)
    throw InputError(where + ": face index " + std::string(number) + " out of range (" +
                     std::to_string(vertices) + " vertices so far)");
  return static_cast<std::uint32_t>(zero_based);
}

}  // namespace

TriangleMesh read_obj(std::istream& in, const std::string& name) {
  TriangleMesh mesh;
  std::string line;
  std::size_t line_no = 0;
  std::vector<std::uint32_t> face;
  while (std::getline(in, line)) {
    ++line_no;
    const auto f = split_fields(std::string_view(line).substr(0, line.find('#')));
    if (f.empty()) continue;
    const std::string where = name + ":" + std::to_string(line_no);
    if (f[0] == "v") {
      if (f.size() < 4) throw InputError(where + ": a vertex needs three coordinates");
      mesh.vertices.emplace_back(parse_real(f[1], where), parse_real(f[2], where),
                                 parse_real(f[3], where));
    } else if (f[0] == "f") {
      if (f.size() < 4) throw InputError(where + ": a face needs at least three vertices");
      face.clear();
      for (std::size_t k = 1; k < f.size(); ++k)
        face.push_back(face_vertex(f[k], mesh.vertices.size(), where));
      for (std::size_t k = 1; k + 1 < face.size(); ++k)
        mesh.triangles.push_back({face[0], face[k], face[k + 1]});
    }
  }
  if (in.bad()) throw InputError(name + ": read error");
  if (mesh.triangles.empty()) throw InputError(name + ": no faces");
  return mesh;
}

void write_obj(const TriangleMesh& mesh, std::ostream& stream) {
  TextOut out(stream);
  for (const Vec<3>& v : mesh.vertices)
    out << "v " << real_text(v[0]) << ' ' << real_text(v[1]) << ' ' << real_text(v[2]) << '\n';
  for (const auto& t : mesh.triangles)
    out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
}

}  // namespace cdf
