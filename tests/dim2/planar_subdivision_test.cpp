#include "dim2/planar_subdivision.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/dim2/mesh_oracle.h"

namespace cdf {
namespace {

MeshGraph graph_of(const std::vector<Vec<2>>& nodes, const std::vector<MeshEdge>& edges) {
  MeshGraph g;
  for (std::uint32_t i = 0; i < nodes.size(); ++i) g.add_node(nodes[i], 1, i);
  for (const MeshEdge& e : edges) g.add_edge(e.a, e.b, e.kind);
  return g;
}

constexpr EdgeKind contour = EdgeKind::contour;
constexpr EdgeKind corr = EdgeKind::correspondence;

TEST(SegmentsConflict, DecidesCrossingsTouchesAndOverlapsExactly) {
  EXPECT_TRUE(segments_conflict({0, 0}, {1, 1}, {0, 1}, {1, 0}));
  EXPECT_FALSE(segments_conflict({0, 0}, {1, 0}, {0, 1}, {1, 1}));
  EXPECT_TRUE(segments_conflict({0, 0}, {2, 0}, {1, 0}, {1, 1}));   // an end on the interior
  EXPECT_FALSE(segments_conflict({0, 0}, {1, 0}, {1, 0}, {1, 1}));  // shared end only
  EXPECT_TRUE(segments_conflict({0, 0}, {2, 0}, {0, 0}, {1, 0}));   // collinear overlap
  EXPECT_FALSE(segments_conflict({0, 0}, {1, 0}, {0, 0}, {-1, 0}));
  // Nearly parallel segments a rounding away from touching.
  const double e = std::ldexp(1.0, -50);
  EXPECT_FALSE(segments_conflict({0, 0}, {1, 1}, {e, 0}, {1 + e, 1}));
  EXPECT_TRUE(segments_conflict({0, 0}, {1, 1}, {0.5, 0.5}, {1, 0}));
}

TEST(PlanarSubdivision, ASquareWithACrossingDiagonalPairKeepsOneDiagonal) {
  const auto m = planar_subdivision(graph_of({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0, 1, contour},
                                                                                {1, 2, contour},
                                                                                {2, 3, contour},
                                                                                {3, 0, contour},
                                                                                {0, 2, corr},
                                                                                {1, 3, corr}}));
  EXPECT_EQ(m.repairs.crossing, 1u);
  EXPECT_EQ(m.polygon_count(), 2u);
  test::expect_valid_subdivision(m);
}

TEST(PlanarSubdivision, HangingEdgesAndIsolatedNodesGo) {
  const auto m = planar_subdivision(
      graph_of({{0, 0}, {1, 0}, {0, 1}, {3, 3}, {5, 5}},
               {{0, 1, contour}, {1, 2, contour}, {2, 0, contour}, {2, 3, corr}}));
  EXPECT_EQ(m.repairs.hanging, 1u);
  EXPECT_EQ(m.repairs.isolated, 2u);
  EXPECT_EQ(m.nodes.size(), 3u);
  EXPECT_EQ(m.polygon_count(), 1u);
  test::expect_valid_subdivision(m);
}

TEST(PlanarSubdivision, ABridgeBetweenTwoTrianglesGoes) {
  const auto m = planar_subdivision(
      graph_of({{0, 0}, {1, 0}, {0, 1}, {3, 0}, {4, 0}, {3, 1}}, {{0, 1, contour},
                                                                  {1, 2, contour},
                                                                  {2, 0, contour},
                                                                  {3, 4, contour},
                                                                  {4, 5, contour},
                                                                  {5, 3, contour},
                                                                  {1, 3, corr}}));
  EXPECT_EQ(m.repairs.bridge, 1u);
  EXPECT_EQ(m.polygon_count(), 2u);
  test::expect_valid_subdivision(m);
}

TEST(PlanarSubdivision, ANestedSquareIsJoinedToTheOneAroundIt) {
  const auto m = planar_subdivision(graph_of(
      {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {3, 1}, {3, 3}, {1, 3}}, {{0, 1, contour},
                                                                         {1, 2, contour},
                                                                         {2, 3, contour},
                                                                         {3, 0, contour},
                                                                         {4, 5, contour},
                                                                         {5, 6, contour},
                                                                         {6, 7, contour},
                                                                         {7, 4, contour}}));
  EXPECT_EQ(m.repairs.hole, 2u);
  EXPECT_EQ(m.polygon_count(), 3u);  // the inner square and the ring split in two
  test::expect_valid_subdivision(m);
}

/// A square with a grid of unit squares inside: the inner ones are walled in by the outer ones,
/// so they are joined in later passes, once those around them have been (none removed).
TEST(PlanarSubdivision, SquaresWalledInByOthersAreJoinedInLaterPasses) {
  constexpr int rows = 12;
  std::vector<Vec<2>> nodes{{0, 0}, {3 * rows, 0}, {3 * rows, 3 * rows}, {0, 3 * rows}};
  std::vector<MeshEdge> edges{{0, 1, contour}, {1, 2, contour}, {2, 3, contour}, {3, 0, contour}};
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < rows; ++j) {
      const auto n = static_cast<std::uint32_t>(nodes.size());
      const double x = 3 * i + 1, y = 3 * j + 1;
      nodes.insert(nodes.end(), {{x, y}, {x + 1, y}, {x + 1, y + 1}, {x, y + 1}});
      for (std::uint32_t k = 0; k < 4; ++k) edges.push_back({n + k, n + (k + 1) % 4, contour});
    }
  }
  const auto m = planar_subdivision(graph_of(nodes, edges));
  EXPECT_EQ(m.repairs.island, 0u);
  EXPECT_EQ(m.repairs.isolated, 0u);
  EXPECT_EQ(m.repairs.hole, 2u * rows * rows);
  EXPECT_EQ(m.nodes.size(), nodes.size());
  test::expect_valid_subdivision(m);
}

TEST(PlanarSubdivision, TwoSquaresMeetingAtACornerAreTwoPolygons) {
  const auto m = planar_subdivision(
      graph_of({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {2, 1}, {2, 2}, {1, 2}}, {{0, 1, contour},
                                                                          {1, 2, contour},
                                                                          {2, 3, contour},
                                                                          {3, 0, contour},
                                                                          {2, 4, contour},
                                                                          {4, 5, contour},
                                                                          {5, 6, contour},
                                                                          {6, 2, contour}}));
  EXPECT_EQ(m.polygon_count(), 2u);
  EXPECT_EQ(m.repairs.total(), 0u);
  test::expect_valid_subdivision(m);
}

TEST(PlanarSubdivision, CoincidentNodesBecomeOne) {
  const auto m = planar_subdivision(
      graph_of({{0, 0}, {1, 0}, {0, 1}, {1, 0}},
               {{0, 1, contour}, {1, 2, contour}, {2, 3, corr}, {3, 0, corr}, {2, 0, contour}}));
  EXPECT_EQ(m.repairs.coincident, 1u);
  EXPECT_EQ(m.nodes.size(), 3u);
  EXPECT_EQ(m.edges.size(), 3u);
  test::expect_valid_subdivision(m);
}

// The lowest level represents coincident nodes, merged nodes last; -0 and +0 are one point.
TEST(PlanarSubdivision, CoincidentNodesKeepTheLowestLevel) {
  for (const int first : {3, merged_level}) {
    MeshGraph g;
    g.add_node({0, 0}, 1, 0);
    g.add_node({1, 0}, first, 1);
    g.add_node({0, 1}, 1, 2);
    g.add_node({1, -0.0}, 2, 3);
    g.add_node({1, 0}, merged_level, 4);
    for (const auto& [a, b] : {std::pair{0u, 1u}, {1u, 2u}, {2u, 0u}, {3u, 2u}, {4u, 0u}})
      g.add_edge(a, b, contour);
    const auto m = planar_subdivision(g);
    EXPECT_EQ(m.repairs.coincident, 2u);
    ASSERT_EQ(m.nodes.size(), 3u);
    const auto at = std::find(m.nodes.begin(), m.nodes.end(), Vec<2>(1, 0));
    ASSERT_NE(at, m.nodes.end());
    EXPECT_EQ(m.levels[at - m.nodes.begin()], 2);
    test::expect_valid_subdivision(m);
  }
}

}  // namespace
}  // namespace cdf
