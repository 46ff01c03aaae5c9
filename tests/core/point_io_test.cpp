#include "core/point_io.h"

#include <gtest/gtest.h>

#include <sstream>

#include "core/errors.h"

namespace cdf::test {
namespace {

template <int D>
PointSet<D> read(const std::string& text) {
  std::istringstream in(text);
  return read_points<D>(in, "pts.txt");
}

/// The error message of reading `text`, or "" when it reads.
template <int D>
std::string error_of(const std::string& text) {
  try {
    read<D>(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PointIoTest, ReadsSeparatorsCommentsAndAHeader) {
  const auto p = read<2>("x,y\n# a comment\n1, 2\n3\t4  # trailing\n\n-5e-1 +6\n");
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[PointId(0)], Vec<2>(1, 2));
  EXPECT_EQ(p[PointId(2)], Vec<2>(-0.5, 6));
  EXPECT_FALSE(p.has_objects());
}

TEST(PointIoTest, ReadsObjectIdsAnd3D) {
  const auto p = read<3>("0 0 0 3\n1 1 1 4\n");
  ASSERT_TRUE(p.has_objects());
  EXPECT_EQ(p.object(PointId(1)), 4u);
}

TEST(PointIoTest, RealsReadBackExactly) {
  const auto p = read<2>("0.10000000000000001 3.3333333333333335\n");
  EXPECT_EQ(p[PointId(0)][0], 0.1);
  EXPECT_EQ(p[PointId(0)][1], 10.0 / 3);
}

TEST(PointIoTest, BadInputNamesFileLineAndProblem) {
  EXPECT_EQ(error_of<2>("1 2\n3 abc\n"), "pts.txt:2: 'abc' is not a number");
  EXPECT_EQ(error_of<2>("1 2\nnan 3\n"), "pts.txt:2: 'nan' is not a finite number");
  EXPECT_EQ(error_of<2>("inf 3\n"), "pts.txt:1: 'inf' is not a finite number");
  EXPECT_EQ(error_of<2>("1 2\n1 2 3 4\n"),
            "pts.txt:2: 4 fields; expected 2 coordinates and an optional object id");
  EXPECT_EQ(error_of<2>("1 2\n1 2 3\n"), "pts.txt:2: 3 fields where earlier lines have 2");
  EXPECT_EQ(error_of<2>("1 2 -1\n"), "pts.txt:1: '-1' is not a whole number from 0 to 4294967295");
  EXPECT_EQ(error_of<2>("# nothing\n\n"), "pts.txt: no points");
  EXPECT_EQ(error_of<2>("x y\n"), "pts.txt: no points");
  EXPECT_EQ(error_of<3>("1 2\n"),
            "pts.txt:1: 2 fields; expected 3 coordinates and an optional object id");
  EXPECT_EQ(error_of<2>("1 2\nx y\n"), "pts.txt:2: 'x' is not a number");
  EXPECT_EQ(error_of<2>("1.2.3 4\n"), "pts.txt:1: '1.2.3' is not a number");
  EXPECT_EQ(error_of<2>("1e999 4\n"), "pts.txt:1: '1e999' is not a number");
}

TEST(PointIoTest, MissingFile) {
  EXPECT_THROW(read_points_file<2>("/nonexistent/points.txt"), InputError);
}

}  // namespace
}  // namespace cdf::test
