// STL and OBJ reading and surface sampling: read-back of written meshes, every bad record
// refused with its place, and samples on the triangles and within the spacing of every point
// of them.
#include "dim3/triangle_mesh.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstring>
#include <random>
#include <sstream>

#include "core/errors.h"
#include "dim3/generators.h"

namespace cdf {
namespace {

std::string ascii_stl(const TriangleMesh& mesh) {
  std::ostringstream out;
  out.precision(17);
  out << "solid test\n";
  for (const auto& t : mesh.triangles) {
    out << "  facet normal 0 0 0\n    outer loop\n";
    for (const std::uint32_t v : t)
      out << "      vertex " << mesh.vertices[v][0] << ' ' << mesh.vertices[v][1] << ' '
          << mesh.vertices[v][2] << "\n";
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid test\n";
  return out.str();
}

std::string binary_stl(const TriangleMesh& mesh) {
  std::string bytes(80, 's');  // a header that starts like ASCII must not fool the reader
  bytes.replace(0, 5, "solid");
  const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
  bytes.append(reinterpret_cast<const char*>(&count), 4);
  for (const auto& t : mesh.triangles) {
    std::array<float, 12> record{};
    for (int v = 0; v < 3; ++v)
      for (int i = 0; i < 3; ++i) record[3 + 3 * v + i] = float(mesh.vertices[t[v]][i]);
    bytes.append(reinterpret_cast<const char*>(record.data()), sizeof record);
    bytes.append(2, '\0');
  }
  return bytes;
}

TriangleMesh stl(const std::string& text) {
  std::istringstream in(text);
  return read_stl(in, "mesh.stl");
}

TriangleMesh obj(const std::string& text) {
  std::istringstream in(text);
  return read_obj(in, "mesh.obj");
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

/// Distance from x to the triangle abc, by projection and, outside it, its edges.
double triangle_distance(const Vec<3>& x, const Vec<3>& a, const Vec<3>& b, const Vec<3>& c) {
  const auto segment = [&](const Vec<3>& p, const Vec<3>& q) {
    const double s = std::clamp((x - p).dot(q - p) / (q - p).squaredNorm(), 0.0, 1.0);
    return (p + s * (q - p) - x).norm();
  };
  const Vec<3> n = (b - a).cross(c - a).normalized();
  const Vec<3> y = x - n * n.dot(x - a);
  const bool inside = n.dot((b - a).cross(y - a)) >= 0 && n.dot((c - b).cross(y - b)) >= 0 &&
                      n.dot((a - c).cross(y - c)) >= 0;
  if (inside) return (x - y).norm();
  return std::min({segment(a, b), segment(b, c), segment(c, a)});
}

double mesh_distance(const TriangleMesh& mesh, const Vec<3>& x) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles)
    best = std::min(
        best, triangle_distance(x, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]));
  return best;
}

/// Samples lie on the mesh, are distinct, include the vertices, and every point of every
/// triangle has one within the spacing.
void expect_sampled(const TriangleMesh& mesh, double spacing) {
  const PointSet<3> points = sample_surface(mesh, spacing);
  for (const Vec<3>& p : points.coords()) ASSERT_LT(mesh_distance(mesh, p), 1e-12);
  std::vector<std::array<double, 3>> sorted;
  for (const Vec<3>& p : points.coords()) sorted.push_back({p[0], p[1], p[2]});
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());
  for (const Vec<3>& v : mesh.vertices)
    EXPECT_TRUE(std::binary_search(sorted.begin(), sorted.end(), std::array{v[0], v[1], v[2]}));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 2000; ++k) {
    const auto& t = mesh.triangles[k % mesh.triangles.size()];
    double s = u(rng), r = u(rng);
    if (s + r > 1) s = 1 - s, r = 1 - r;
    const Vec<3> x = mesh.vertices[t[0]] + s * (mesh.vertices[t[1]] - mesh.vertices[t[0]]) +
                     r * (mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    double nearest = std::numeric_limits<double>::infinity();
    for (const Vec<3>& p : points.coords()) nearest = std::min(nearest, (p - x).norm());
    ASSERT_LE(nearest, spacing) << "at triangle " << k % mesh.triangles.size();
  }
}

TEST(TriangleMesh, StlReadsBackAsciiAndBinaryWithSharedVertices) {
  const TriangleMesh box = box_mesh(Vec<3>(-1, 0, 2), Vec<3>(1, 0.5, 3));
  for (const std::string& text : {ascii_stl(box), binary_stl(box)}) {
    const TriangleMesh back = stl(text);
    EXPECT_EQ(back.vertices.size(), 8u);
    ASSERT_EQ(back.triangles.size(), 12u);
    for (std::size_t t = 0; t < 12; ++t)
      for (int v = 0; v < 3; ++v)
        EXPECT_EQ(back.vertices[back.triangles[t][v]], box.vertices[box.triangles[t][v]]);
  }
}

TEST(TriangleMesh, StlRefusesTruncatedAndMalformedRecords) {
  const TriangleMesh box = box_mesh(Vec<3>(0, 0, 0), Vec<3>(1, 1, 1));
  const std::string binary = binary_stl(box);
  EXPECT_NE(error_of([&] {
              stl(binary.substr(0, binary.size() - 7));
            }).find("mesh.stl: truncated binary STL: the header promises 12 triangles"),
            std::string::npos);
  EXPECT_EQ(error_of([&] { stl(std::string(40, '\0')); }),
            "mesh.stl: 40 bytes: neither ASCII STL nor a binary STL header");
  const std::string ascii = ascii_stl(box);
  EXPECT_EQ(error_of([&] { stl(ascii.substr(0, ascii.find("endloop"))); }),
            "mesh.stl:7: the file ends inside a facet");
  std::string nan = ascii;
  nan.replace(nan.find("vertex ") + 7, 1, "nan");
  EXPECT_NE(error_of([&] { stl(nan); }).find("mesh.stl:4:"), std::string::npos);
  std::string two = ascii;
  two.erase(two.find("      vertex"),
            two.find('\n', two.find("      vertex")) + 1 - two.find("      vertex"));
  EXPECT_EQ(error_of([&] { stl(two); }), "mesh.stl:7: a facet has 2 vertices, not three");
  EXPECT_EQ(error_of([&] { stl("solid empty\nendsolid empty\n"); }), "mesh.stl: no triangles");
  std::string nan_binary = binary;
  const float bad = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(nan_binary.data() + 84 + 50 + 16, &bad, 4);
  EXPECT_EQ(error_of([&] { stl(nan_binary); }),
            "mesh.stl: triangle 2 has a NaN or infinite coordinate");
}

TEST(TriangleMesh, ObjTakesEveryIndexFormAndFansPolygons) {
  const TriangleMesh m =
      obj("# a square and a non-manifold fin\nmtllib x.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
          "vt 0 0\nvn 0 0 1\ng square\nf 1/1/1 2/1/1 3//1 4\nv 0.5 0.5 1\nf -5 -3 -1\n"
          "f 1 3 5\nf 1 3 2\n");
  EXPECT_EQ(m.vertices.size(), 5u);
  const std::vector<std::array<std::uint32_t, 3>> expected = {
      {0, 1, 2}, {0, 2, 3}, {0, 2, 4}, {0, 2, 4}, {0, 2, 1}};
  EXPECT_EQ(m.triangles, expected);
}

TEST(TriangleMesh, ObjRefusesBadIndicesAndNumbers) {
  EXPECT_EQ(error_of([] { obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"); }),
            "mesh.obj:4: face index 4 out of range (3 vertices so far)");
  EXPECT_EQ(error_of([] { obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n"); }),
            "mesh.obj:4: face index -4 out of range (3 vertices so far)");
  EXPECT_EQ(error_of([] { obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"); }),
            "mesh.obj:4: face index 0 out of range (3 vertices so far)");
  EXPECT_EQ(error_of([] { obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n"); }),
            "mesh.obj:4: a face needs at least three vertices");
  EXPECT_NE(error_of([] { obj("v 0 inf 0\n"); }).find("mesh.obj:1:"), std::string::npos);
  EXPECT_EQ(error_of([] { obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n"); }),
            "mesh.obj:4: 'x' is not a vertex index");
  EXPECT_EQ(error_of([] { obj("v 0 0 0\n"); }), "mesh.obj: no faces");
}

TEST(TriangleMesh, SamplesCoverBoxesWingsAndSlivers) {
  expect_sampled(box_mesh(Vec<3>(0, 0, 0), Vec<3>(1, 0.5, 0.25)), 0.07);
  expect_sampled(naca_wing_mesh(0.12, 2, 40), 0.05);
  TriangleMesh sliver;
  sliver.vertices = {Vec<3>(0, 0, 0), Vec<3>(5, 0, 0), Vec<3>(2.5, 1e-3, 0), Vec<3>(2.5, 0, 1)};
  sliver.triangles = {{0, 1, 2}, {0, 3, 0}};  // a thin triangle and a degenerate one
  expect_sampled(sliver, 0.1);
  EXPECT_LT(sample_surface(sliver, 0.1).size(), 200u);
}

TEST(TriangleMesh, RefusesASpacingThatWouldExhaustMemory) {
  const TriangleMesh box = box_mesh(Vec<3>(0, 0, 0), Vec<3>(1, 1, 1));
  EXPECT_EQ(error_of([&] { sample_surface(box, 1e-300); }),
            "--spacing 1e-300 would sample more than 134217728 surface points; raise the "
            "spacing");
  EXPECT_NE(error_of([&] { sample_surface(box, std::nan("")); }), "no error");
  EXPECT_NE(error_of([&] { sample_surface(box, 0); }), "no error");
}

}  // namespace
}  // namespace cdf
