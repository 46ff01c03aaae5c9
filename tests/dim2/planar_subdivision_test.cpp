#include "dim2/planar_subdivision.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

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

/// Forty concentric thick C shapes in a square, their gaps on alternate sides: each is walled in
/// by the one around it, so a pass joins a layer or two, and the innermost need far more passes
/// than any fixed limit gave. Every one is joined, none removed.
TEST(PlanarSubdivision, ComponentsNestedLayersDeepAreAllJoined) {
  constexpr int layers = 40, arc = 32;
  constexpr double side = 3 * layers + 10;
  std::vector<Vec<2>> nodes{{-side, -side}, {side, -side}, {side, side}, {-side, side}};
  std::vector<MeshEdge> edges{{0, 1, contour}, {1, 2, contour}, {2, 3, contour}, {3, 0, contour}};
  for (int layer = 0; layer < layers; ++layer) {
    const double r = 3 + 3 * layer, gap = layer % 2 == 0 ? std::numbers::pi : 0;
    const auto n = static_cast<std::uint32_t>(nodes.size());
    for (const double radius : {r, r + 1}) {
      for (int i = 0; i <= arc; ++i) {
        const int k = radius == r ? i : arc - i;  // out along the inner arc, back along the outer
        const double t = gap + 0.35 + (2 * std::numbers::pi - 0.7) * k / arc;
        nodes.emplace_back(radius * std::cos(t), radius * std::sin(t));
      }
    }
    const auto size = static_cast<std::uint32_t>(nodes.size()) - n;
    for (std::uint32_t k = 0; k < size; ++k) edges.push_back({n + k, n + (k + 1) % size, contour});
  }
  const auto m = planar_subdivision(graph_of(nodes, edges));
  EXPECT_EQ(m.repairs.island, 0u);
  EXPECT_EQ(m.repairs.hole, 2u * layers);
  EXPECT_EQ(m.nodes.size(), nodes.size());
  test::expect_valid_subdivision(m);
}

/// A square cut by a thin slit, with a small square above the slit: the ring nodes nearest the
/// small square line the slit's far side, hidden behind its near side, so every nearest pair is
/// blocked. The square is still joined, by pairs farther off, not removed.
TEST(PlanarSubdivision, AnIslandWhoseNearestRingNodesAreHiddenIsJoinedNotRemoved) {
  constexpr int hidden = 150;  // nodes along the slit's far side, far more than one pass tries
  std::vector<Vec<2>> nodes{{0, -10}, {20, -10}, {20, 10}, {0, 10}, {0, 0.01}, {15, 0.01}};
  for (int i = 0; i <= hidden; ++i) nodes.emplace_back(15.0 * (hidden - i) / hidden, -0.01);
  const auto ring = static_cast<std::uint32_t>(nodes.size());
  std::vector<MeshEdge> edges;
  for (std::uint32_t k = 0; k < ring; ++k) edges.push_back({k, (k + 1) % ring, contour});
  nodes.insert(nodes.end(), {{7, 0.5}, {8, 0.5}, {8, 1.5}, {7, 1.5}});
  for (std::uint32_t k = 0; k < 4; ++k) edges.push_back({ring + k, ring + (k + 1) % 4, contour});
  const auto m = planar_subdivision(graph_of(nodes, edges));
  EXPECT_EQ(m.repairs.island, 0u);
  EXPECT_EQ(m.repairs.hole, 2u);
  EXPECT_EQ(m.nodes.size(), nodes.size());
  EXPECT_EQ(m.polygon_count(), 3u);
  test::expect_valid_subdivision(m);
}

/// Random graphs tangled every way at once: edges to near and far nodes on a lattice (collinear
/// overlaps, ends on other edges) or off it, so that crossings, hanging chains, bridges, pinches
/// and nested components follow one another over many passes, each pass re-walking only the
/// faces the last one changed (with assertions on, every live half-edge is checked to lie on
/// a traced face after each pass).
TEST(PlanarSubdivision, RandomTangledGraphsBecomeValidSubdivisions) {
  Repairs seen;
  for (std::uint32_t seed = 1; seed <= 12; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> lattice(0, 14);
    std::uniform_real_distribution<double> jitter(-0.3, 0.3);
    const bool on_lattice = seed % 2 == 1;
    std::vector<Vec<2>> nodes;
    for (int i = 0; i < 160; ++i) {
      Vec<2> x(lattice(rng), lattice(rng));
      if (!on_lattice) x += Vec<2>(jitter(rng), jitter(rng));
      nodes.push_back(x);
    }
    std::vector<MeshEdge> edges;
    std::uniform_int_distribution<std::uint32_t> any(0, nodes.size() - 1);
    const EdgeKind kinds[] = {EdgeKind::surface, contour, EdgeKind::merged, corr};
    for (std::uint32_t a = 0; a < nodes.size(); ++a) {
      // Two edges to the nearest of a few random nodes, now and then one to any node.
      for (int k = 0; k < 2; ++k) {
        std::uint32_t b = any(rng);
        for (int t = 0; t < 6; ++t) {
          const std::uint32_t c = any(rng);
          if (c != a && dist2<2>(nodes[a], nodes[c]) < dist2<2>(nodes[a], nodes[b])) b = c;
        }
        if (b != a) edges.push_back({a, b, kinds[rng() % 4]});
      }
      if (rng() % 8 == 0) edges.push_back({a, any(rng), corr});
    }
    // Small triangles on their own, most of them inside some face: components to join.
    std::uniform_real_distribution<double> place(1, 13);
    for (int t = 0; t < 6; ++t) {
      const Vec<2> c(place(rng), place(rng));
      const auto n = static_cast<std::uint32_t>(nodes.size());
      nodes.insert(nodes.end(), {c, c + Vec<2>(0.2, 0.05), c + Vec<2>(0.1, 0.2)});
      for (std::uint32_t k = 0; k < 3; ++k) edges.push_back({n + k, n + (k + 1) % 3, contour});
    }
    std::erase_if(edges, [](const MeshEdge& e) { return e.a == e.b; });
    const auto m = planar_subdivision(graph_of(nodes, edges));
    SCOPED_TRACE("seed " + std::to_string(seed));
    test::expect_valid_subdivision(m);
    seen.crossing += m.repairs.crossing;
    seen.hanging += m.repairs.hanging;
    seen.bridge += m.repairs.bridge;
    seen.pinch += m.repairs.pinch;
    seen.hole += m.repairs.hole;
  }
  // Every kind of repair the loop makes was needed somewhere.
  EXPECT_GT(seen.crossing, 0u);
  EXPECT_GT(seen.hanging, 0u);
  EXPECT_GT(seen.bridge, 0u);
  EXPECT_GT(seen.pinch, 0u);
  EXPECT_GT(seen.hole, 0u);
}

/// A triangle whose apex lies 1e-13 above its base, on a square's top edge: valid in exact
/// arithmetic, but its corners are only a rounding wide. The base goes, and the apex becomes a
/// corner of the square.
TEST(PlanarSubdivision, ASliverIsJoinedToThePolygonBeyondItsLongestEdge) {
  const auto m = planar_subdivision(
      graph_of({{0, 0}, {1, 0}, {1, -1}, {0, -1}, {0.5, 1e-13}}, {{0, 1, contour},
                                                                  {1, 2, contour},
                                                                  {2, 3, contour},
                                                                  {3, 0, contour},
                                                                  {0, 4, corr},
                                                                  {4, 1, corr}}));
  EXPECT_EQ(m.repairs.sliver, 1u);
  EXPECT_EQ(m.polygon_count(), 1u);
  EXPECT_EQ(m.nodes.size(), 5u);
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
