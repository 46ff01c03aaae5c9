#include "dim2/mesh_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <utility>

#include "tests/dim2/mesh_oracle.h"

namespace cdf {
namespace {

PolygonMesh one_polygon(const std::vector<Vec<2>>& ring) {
  PolygonMesh m;
  m.nodes = ring;
  m.levels.assign(ring.size(), 0);
  m.polygon_begin = {0, static_cast<std::uint32_t>(ring.size())};
  for (std::uint32_t i = 0; i < ring.size(); ++i) m.polygon_nodes.push_back(i);
  return m;
}

/// The triangles are n - 2, none turns right, and as a chain their boundary is the polygon's:
/// each ring edge once, each diagonal once each way. Triangles that turn left and cover the
/// boundary once cover the inside once.
void expect_triangulates(const PolygonMesh& m) {
  std::vector<std::array<std::uint32_t, 3>> triangles;
  triangulate_polygon(m, 0, triangles);
  const std::size_t n = m.polygon_nodes.size();
  ASSERT_EQ(triangles.size(), n - 2);
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> chain;
  for (const auto& t : triangles) {
    EXPECT_GE(test::exact_orient(m.nodes[t[0]], m.nodes[t[1]], m.nodes[t[2]]), 0);
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      if (chain.count({b, a}) != 0) {
        if (--chain[{b, a}] == 0) chain.erase({b, a});
      } else {
        ++chain[{a, b}];
      }
    }
  }
  ASSERT_EQ(chain.size(), n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::pair<std::uint32_t, std::uint32_t> edge{i, std::uint32_t((i + 1) % n)};
    EXPECT_EQ(chain.count(edge), 1u) << "ring edge " << i;
  }
}

TEST(TriangulatePolygon, RandomStarPolygons) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> radius(0.2, 1.0);
  for (const int n : {3, 4, 5, 17, 200, 3000}) {
    std::vector<Vec<2>> ring;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n, r = radius(rng);
      ring.push_back({r * std::cos(a), r * std::sin(a)});
    }
    expect_triangulates(one_polygon(ring));
  }
}

/// A comb on the pixel grid: long collinear runs and many reflex corners, as image cases give.
TEST(TriangulatePolygon, AStaircaseCombWithCollinearRuns) {
  for (const int teeth : {1, 3, 400}) {
    std::vector<Vec<2>> ring;
    for (int x = 0; x <= 2 * teeth; ++x) ring.push_back({double(x), 0});
    for (int t = teeth - 1; t >= 0; --t) {
      const double x = 2 * t + 1;
      for (int y = 1; y <= 5; ++y) ring.push_back({x + 1, double(y)});
      ring.push_back({x, 5});
      for (int y = 4; y >= 1; --y) ring.push_back({x, double(y)});
    }
    ring.push_back({0, 1});
    expect_triangulates(one_polygon(ring));
  }
}

}  // namespace
}  // namespace cdf
