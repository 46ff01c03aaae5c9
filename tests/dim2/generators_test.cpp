#include "dim2/generators.h"

#include <gtest/gtest.h>

namespace cdf::test {
namespace {

TEST(GeneratorsTest, RectanglesAndEllipsesLieOnTheirCurves) {
  const PointSet<2> r = rectangle_points(Vec<2>(1, 2), Vec<2>(4, 3), 0.25);
  EXPECT_EQ(r.size(), 2u * (12 + 4));
  EXPECT_EQ(r[PointId{0}], Vec<2>(1, 2));
  for (const Vec<2>& p : r.coords())
    EXPECT_TRUE(p.x() == 1 || p.x() == 4 || p.y() == 2 || p.y() == 3) << p.transpose();
  const PointSet<2> e = ellipse_points(Vec<2>(1, 1), 3, 2, 40);
  ASSERT_EQ(e.size(), 40u);
  for (const Vec<2>& p : e.coords()) {
    const double u = (p.x() - 1) / 3, v = (p.y() - 1) / 2;
    EXPECT_NEAR(u * u + v * v, 1, 1e-14);
  }
}

}  // namespace
}  // namespace cdf::test
