#include "dim2/poly_io.h"

#include <gtest/gtest.h>

#include <sstream>

#include "core/errors.h"

namespace cdf::test {
namespace {

PolyFile read(const std::string& text) {
  std::istringstream in(text);
  return read_poly(in, "d.poly");
}

std::string error_of(const std::string& text) {
  try {
    read(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A unit square domain with a square hole, numbered from 1 as Triangle's examples are.
constexpr const char* square_with_hole =
    "# outer square, then the hole\n"
    "8 2 0 1\n"
    "1 0 0 1\n2 1 0 1\n3 1 1 1\n4 0 1 1\n"
    "5 0.4 0.4 2\n6 0.4 0.6 2\n7 0.6 0.6 2\n8 0.6 0.4 2\n"
    "8 1\n"
    "1 1 2\n2 2 3\n3 3 4\n4 4 1\n"
    "5 5 6\n6 6 7\n7 7 8\n8 8 5\n"
    "1\n1 0.5 0.5\n";

TEST(PolyIoTest, ReadsVerticesSegmentsAndHoles) {
  const PolyFile p = read(square_with_hole);
  ASSERT_EQ(p.vertices.size(), 8u);
  ASSERT_EQ(p.segments.size(), 8u);
  ASSERT_EQ(p.holes.size(), 1u);
  EXPECT_EQ(p.vertices[2], Vec<2>(1, 1));
  EXPECT_EQ(p.segments[4], (std::array<std::uint32_t, 2>{4, 5}));
  EXPECT_EQ(p.holes[0], Vec<2>(0.5, 0.5));
}

TEST(PolyIoTest, SamplesSegmentsWithOneObjectPerCurve) {
  const PolyFile p = read(square_with_hole);
  const PointSet<2> one = sample_segments(p, 1);
  ASSERT_EQ(one.size(), 8u);  // one point at the start of each segment: the vertices
  EXPECT_EQ(one[PointId(1)], Vec<2>(1, 0));
  EXPECT_EQ(one.object(PointId(0)), 0u);
  EXPECT_EQ(one.object(PointId(7)), 1u);
  const PointSet<2> four = sample_segments(p, 4);
  ASSERT_EQ(four.size(), 32u);
  EXPECT_EQ(four[PointId(1)], Vec<2>(0.25, 0));
}

TEST(PolyIoTest, SurfaceLinksFollowEachClosedCurve) {
  PolyFile square;
  square.vertices = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  square.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  const Surface s = poly_surface(square, 3);
  ASSERT_EQ(s.points.size(), 12u);
  ASSERT_EQ(s.links.size(), 12u);
  // Every point has two links and consecutive samples are a third of a side apart: one cycle.
  std::vector<int> degree(12, 0);
  for (const Link& l : s.links) {
    ++degree[l[0]];
    ++degree[l[1]];
    EXPECT_NEAR((s.points[PointId{l[0]}] - s.points[PointId{l[1]}]).norm(), 1.0 / 3, 1e-15);
  }
  for (const int d : degree) EXPECT_EQ(d, 2);
}

TEST(PolyIoTest, WrittenFilesReadBackExactly) {
  PolyFile p;
  p.vertices = {{0.1, 0.2}, {1.0 / 3, -2e-300}, {7, 1e300}};
  p.segments = {{0, 1}, {1, 2}, {2, 0}};
  p.holes = {{0.5, 0.25}};
  std::stringstream s;
  write_poly(p, s);
  const PolyFile back = read_poly(s, "back.poly");
  EXPECT_EQ(back.vertices, p.vertices);
  EXPECT_EQ(back.segments, p.segments);
  EXPECT_EQ(back.holes, p.holes);
}

TEST(PolyIoTest, BadInputNamesFileLineAndProblem) {
  EXPECT_EQ(error_of("3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n1 0\n0 0 3\n0\n"),
            "d.poly:6: segment 0 names vertex 3, which does not exist");
  EXPECT_EQ(error_of("3 3 0 0\n"), "d.poly:1: the dimension must be 2");
  EXPECT_EQ(error_of("0 2 0 0\n"), "d.poly:1: vertices in a separate .node file are not supported");
  EXPECT_EQ(error_of("3 2 0 0\n0 0 0\n1 nan 0\n"), "d.poly:3: 'nan' is not a finite number");
  EXPECT_EQ(error_of("3 2 0 0\n0 0 0\n1 1 0\n"), "d.poly:3: the file ends before the last vertex");
  EXPECT_EQ(error_of("2 2 0 0\n0 0 0\n2 1 0\n"), "d.poly:3: vertex 2 out of order");
  EXPECT_EQ(error_of("2 2 0 0\n0 0 0\n1 0 0\n1 0\n0 0 1\n0\n"),
            "d.poly:5: segment 0 has zero length");
  EXPECT_EQ(error_of("2 2 0 0\n0 0 0\n1 1 0\n"),
            "d.poly:3: the file ends before the segment count");
  EXPECT_EQ(error_of("2 2 1 0\n0 0 0\n"),
            "d.poly:2: a vertex needs a number, two coordinates and 1 attributes");
  EXPECT_EQ(error_of("x 2 0 0\n"), "d.poly:1: 'x' is not a whole number from 0 to 4294967295");
  EXPECT_THROW(read_poly_file("/nonexistent.poly"), InputError);
}

}  // namespace
}  // namespace cdf::test
