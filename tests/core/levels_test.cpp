#include "core/levels.h"

#include <gtest/gtest.h>

#include "core/errors.h"

namespace cdf::test {
namespace {

TEST(LevelsTest, ListsGetTheSurfaceAsLevelZero) {
  EXPECT_EQ(parse_levels("0.7,2,5"), (std::vector<double>{0, 0.7, 2, 5}));
  EXPECT_EQ(parse_levels("0,1"), (std::vector<double>{0, 1}));
}

TEST(LevelsTest, GeometricSpacing) {
  const auto l = parse_levels("geom:0.005,1.1,20");
  ASSERT_EQ(l.size(), 21u);
  EXPECT_EQ(l[0], 0);
  EXPECT_EQ(l[1], 0.005);
  for (std::size_t k = 2; k < l.size(); ++k)
    EXPECT_NEAR((l[k] - l[k - 1]) / (l[k - 1] - l[k - 2]), 1.1, 1e-9);
}

TEST(LevelsTest, BadLevelsAreRejected) {
  EXPECT_THROW(parse_levels("1,0.5"), InputError);
  EXPECT_THROW(parse_levels("1,1"), InputError);
  EXPECT_THROW(parse_levels("-1,2"), InputError);
  EXPECT_THROW(parse_levels("1,nan"), InputError);
  EXPECT_THROW(parse_levels("1,,2"), InputError);
  EXPECT_THROW(parse_levels(""), InputError);
  EXPECT_THROW(parse_levels("geom:0,1.1,3"), InputError);
  EXPECT_THROW(parse_levels("geom:1,1.1,2.5"), InputError);
  EXPECT_THROW(parse_levels("geom:1,1.1"), InputError);
  EXPECT_THROW(parse_levels("geom:1,1e300,10"), InputError);
}

}  // namespace
}  // namespace cdf::test
