#include <bit>
#include <cmath>
#include <cstring>
#include <iterator>
#include <sstream>
#include <unordered_map>

#include "core/errors.h"
#include "core/text_fields.h"
#include "dim3/triangle_mesh.h"

namespace cdf {
namespace {

/// STL repeats a vertex in every facet; one index per distinct position rebuilds the mesh.
class VertexMerger {
 public:
  explicit VertexMerger(TriangleMesh& mesh) : mesh_(mesh) {}
  std::uint32_t add(const Vec<3>& x) {
    // Adding zero turns -0 into +0, so the bits name the position.
    const std::array<double, 3> key{x[0] + 0.0, x[1] + 0.0, x[2] + 0.0};
    const auto [it, fresh] = index_.try_emplace(key, std::uint32_t(mesh_.vertices.size()));
    if (fresh) mesh_.vertices.push_back(x);
    return it->second;
  }

 private:
  struct Hash {
    std::size_t operator()(const std::array<double, 3>& k) const {
      std::size_t h = 0;
      for (double c : k) h = (h ^ std::bit_cast<std::uint64_t>(c)) * 0x9E3779B97F4A7C15ULL;
      return h ^ (h >> 29);
    }
  };
  TriangleMesh& mesh_;
  std::unordered_map<std::array<double, 3>, std::uint32_t, Hash> index_;
};

TriangleMesh read_binary(const std::string& bytes, std::uint32_t count, const std::string& name) {
  static_assert(std::endian::native == std::endian::little, "binary STL is little-endian");
  TriangleMesh mesh;
  VertexMerger merger(mesh);
  mesh.triangles.reserve(count);
  for (std::uint32_t t = 0; t < count; ++t) {
    const char* record = bytes.data() + 84 + std::size_t{50} * t;
    std::array<std::uint32_t, 3> tri{};
    for (int v = 0; v < 3; ++v) {
      std::array<float, 3> xyz{};
      std::memcpy(xyz.data(), record + 12 + std::ptrdiff_t{12} * v, sizeof xyz);
      for (float c : xyz)
        if (!std::isfinite(c))
          throw InputError(name + ": triangle " + std::to_string(t + 1) +
                           " has a NaN or infinite coordinate");
      tri[v] = merger.add(Vec<3>(xyz[0], xyz[1], xyz[2]));
    }
    mesh.triangles.push_back(tri);
  }
  return mesh;
}

TriangleMesh read_ascii(const std::string& bytes, const std::string& name) {
  TriangleMesh mesh;
  VertexMerger merger(mesh);
  std::istringstream in(bytes);
  std::string line;
  std::size_t line_no = 0;
  std::vector<std::uint32_t> facet;  // vertices of the open facet
  bool in_solid = false, in_facet = false;
  while (std::getline(in, line)) {
    ++line_no;
    const auto f = split_fields(line);
    if (f.empty()) continue;
    const std::string where = name + ":" + std::to_string(line_no);
    const std::string_view word = f[0];
    const auto expect = [&](bool ok, const char* what) {
      if (!ok) throw InputError(where + ": " + quote_input(word) + " where " + what);
    };
    if (word == "solid") {
      expect(!in_solid, "the solid is still open");
      in_solid = true;
    } else if (word == "endsolid") {
      expect(in_solid && !in_facet, "a facet is still open");
      in_solid = false;
    } else if (word == "facet") {
      expect(in_solid && !in_facet, "a facet must be inside a solid, not another facet");
      in_facet = true;
      facet.clear();
    } else if (word == "outer" || word == "endloop") {
      expect(in_facet, "no facet is open");
    } else if (word == "vertex") {
      expect(in_facet, "no facet is open");
      if (f.size() != 4) throw InputError(where + ": a vertex needs three coordinates");
      if (facet.size() == 3) throw InputError(where + ": a facet has more than three vertices");
      facet.push_back(merger.add(
          Vec<3>(parse_real(f[1], where), parse_real(f[2], where), parse_real(f[3], where))));
    } else if (word == "endfacet") {
      expect(in_facet, "no facet is open");
      if (facet.size() != 3)
        throw InputError(where + ": a facet has " + std::to_string(facet.size()) +
                         " vertices, not three");
      mesh.triangles.push_back({facet[0], facet[1], facet[2]});
      in_facet = false;
    } else {
      throw InputError(where + ": unknown STL keyword " + quote_input(word));
    }
  }
  if (in_facet)
    throw InputError(name + ":" + std::to_string(line_no) + ": the file ends inside a facet");
  return mesh;
}

}  // namespace

TriangleMesh read_stl(std::istream& in, const std::string& name) {
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(name + ": read error");
  std::uint32_t count = 0;
  if (bytes.size() >= 84) std::memcpy(&count, bytes.data() + 80, sizeof count);
  const bool binary_size = bytes.size() >= 84 && bytes.size() == 84 + std::size_t{50} * count;
  const std::size_t start = bytes.find_first_not_of(" \t\r\n");
  // Binary headers may begin with "solid" too; text has no NUL, binary records nearly always do.
  const bool ascii = !binary_size && start != std::string::npos &&
                     bytes.compare(start, 5, "solid") == 0 && bytes.find('\0') == std::string::npos;
  if (!binary_size && !ascii) {
    if (bytes.size() < 84)
      throw InputError(name + ": " + std::to_string(bytes.size()) +
                       " bytes: neither ASCII STL nor a binary STL header");
    throw InputError(name + ": truncated binary STL: the header promises " + std::to_string(count) +
                     " triangles (" + std::to_string(84 + std::size_t{50} * count) +
                     " bytes), the file has " + std::to_string(bytes.size()));
  }
  TriangleMesh mesh = binary_size ? read_binary(bytes, count, name) : read_ascii(bytes, name);
  if (mesh.triangles.empty()) throw InputError(name + ": no triangles");
  return mesh;
}

}  // namespace cdf
