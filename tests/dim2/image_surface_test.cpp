#include "dim2/image_surface.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "core/errors.h"

namespace cdf {
namespace {

GrayImage blank(int w, int h, std::uint8_t value = 255) {
  return {w, h, std::vector<std::uint8_t>(std::size_t(w) * h, value)};
}

void fill(GrayImage& image, int c0, int r0, int c1, int r1, std::uint8_t value = 0) {
  for (int r = r0; r < r1; ++r)
    for (int c = c0; c < c1; ++c) image.gray[std::size_t(r) * image.width + c] = value;
}

std::set<std::uint32_t> objects_of(const Surface& s) {
  std::set<std::uint32_t> ids;
  for (std::uint32_t p = 0; p < s.points.size(); ++p) ids.insert(s.points.object(PointId{p}));
  return ids;
}

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("cdf_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + name);
}

TEST(ImageSurface, ARectangleHasOnePointPerPixelFaceOnOneClosedCurve) {
  GrayImage image = blank(20, 10);
  fill(image, 3, 2, 10, 6);  // 7 x 4 pixels
  const Surface s = image_surface(image, {}, "test");
  EXPECT_EQ(s.points.size(), 2u * (7 + 4));
  EXPECT_EQ(s.links.size(), s.points.size());  // closed
  EXPECT_EQ(objects_of(s).size(), 1u);
  // Midpoints of faces, in pixel units with y up: x in {3, 10} or y in {4, 8}.
  for (const Vec<2>& p : s.points.coords()) {
    const bool vertical = (p.x() == 3 || p.x() == 10) && p.y() > 4 && p.y() < 8;
    const bool horizontal = (p.y() == 4 || p.y() == 8) && p.x() > 3 && p.x() < 10;
    EXPECT_TRUE(vertical || horizontal) << p.transpose();
  }
  // Consecutive points along the curve are half a pixel diagonal or one pixel apart.
  for (const Link& l : s.links) {
    const double d = (s.points[PointId{l[0]}] - s.points[PointId{l[1]}]).norm();
    EXPECT_TRUE(std::abs(d - 1) < 1e-12 || std::abs(d - std::sqrt(0.5)) < 1e-12) << d;
  }
}

TEST(ImageSurface, ARingHasTwoCurvesAndDiagonalPixelsAreOneObject) {
  GrayImage ring = blank(12, 12);
  fill(ring, 2, 2, 10, 10);
  fill(ring, 4, 4, 8, 8, 255);
  EXPECT_EQ(objects_of(image_surface(ring, {}, "ring")).size(), 2u);
  GrayImage diagonal = blank(6, 6);
  fill(diagonal, 1, 1, 2, 2);
  fill(diagonal, 2, 2, 3, 3);
  fill(diagonal, 3, 3, 4, 4);
  const Surface d = image_surface(diagonal, {}, "diagonal");
  EXPECT_EQ(objects_of(d).size(), 1u);
  EXPECT_EQ(d.points.size(), 12u);
}

TEST(ImageSurface, ThickSamplesEveryObjectPixelWithItsCurvesObject) {
  GrayImage image = blank(10, 10);
  fill(image, 1, 1, 4, 4);
  fill(image, 6, 6, 9, 8);
  const Surface s = image_surface(image, {-1, true}, "thick");
  EXPECT_EQ(s.points.size(), 2u * (3 + 3) + 2u * (3 + 2) + 9u + 6u);
  EXPECT_EQ(objects_of(s).size(), 2u);
}

TEST(ImageSurface, OtsuSplitsTwoGreyLevelsAndAnExplicitThresholdWins) {
  GrayImage image = blank(10, 10, 200);
  fill(image, 0, 0, 5, 10, 60);
  const int t = otsu_threshold(image);
  EXPECT_GE(t, 60);
  EXPECT_LT(t, 200);
  EXPECT_EQ(image_surface(image, {}, "otsu").points.size(), 2u * (5 + 10));
  EXPECT_EQ(otsu_threshold(blank(4, 4, 17)), -1);
  // One value: a dark image is one object filling the frame, a light one has none.
  EXPECT_EQ(image_surface(blank(3, 2, 0), {}, "black").points.size(), 2u * (3 + 2));
  EXPECT_THROW(image_surface(blank(3, 2, 200), {}, "light"), InputError);
  EXPECT_EQ(image_surface(image, {250, false}, "all").points.size(), 2u * (10 + 10));
}

TEST(ImageSurface, PngRoundTripAndBadFiles) {
  GrayImage image = blank(16, 9);
  fill(image, 2, 2, 7, 5);
  const auto png = temp_file("round.png");
  write_png(image, png.string());
  const GrayImage back = read_png(png.string());
  EXPECT_EQ(back.width, 16);
  EXPECT_EQ(back.height, 9);
  EXPECT_EQ(back.gray, image.gray);
  const auto white = temp_file("white.png");
  write_png(blank(8, 8), white.string());
  EXPECT_THROW(image_surface(read_png(white.string()), {}, white.string()), InputError);
  const auto text = temp_file("text.png");
  std::ofstream(text) << "not a png\n";
  EXPECT_THROW(read_png(text.string()), InputError);
  const auto truncated = temp_file("truncated.png");
  {
    std::ifstream in(png, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  EXPECT_THROW(read_png(truncated.string()), InputError);
  EXPECT_THROW(read_png("/nonexistent/x.png"), InputError);
  for (const auto& f : {png, white, text, truncated}) std::filesystem::remove(f);
}

}  // namespace
}  // namespace cdf
