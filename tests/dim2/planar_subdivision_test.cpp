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

constexpr EdgeKind contour = EdgeKind::contour;
constexpr EdgeKind corr = EdgeKind::correspondence;

/// A graph drawn node by node and ring by ring, all nodes on one level.
struct Drawing {
  std::vector<Vec<2>> nodes;
  std::vector<MeshEdge> edges;

  /// Appends the closed ring through `corners` as contour edges.
  void ring(const std::vector<Vec<2>>& corners) {
    const auto first = static_cast<std::uint32_t>(nodes.size());
    const auto size = static_cast<std::uint32_t>(corners.size());
    nodes.insert(nodes.end(), corners.begin(), corners.end());
    for (std::uint32_t k = 0; k < size; ++k)
      edges.push_back({first + k, first + (k + 1) % size, contour});
  }
  PolygonMesh subdivision() const {
    MeshGraph g;
    for (std::uint32_t i = 0; i < nodes.size(); ++i) g.add_node(nodes[i], 1, i);
    for (const MeshEdge& e : edges) g.add_edge(e.a, e.b, e.kind);
    return planar_subdivision(g);
  }
};

const std::vector<Vec<2>> unit_square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};

TEST(PlanarSubdivision, ASquareWithACrossingDiagonalPairKeepsOneDiagonal) {
  Drawing d;
  d.ring(unit_square);
  d.edges.insert(d.edges.end(), {{0, 2, corr}, {1, 3, corr}});
  const auto m = d.subdivision();
  EXPECT_EQ(m.repairs.crossing, 1u);
  EXPECT_EQ(m.polygon_count(), 2u);
  test::expect_valid_subdivision(m);
}

TEST(PlanarSubdivision, HangingEdgesAndIsolatedNodesGo) {
  Drawing d;
  d.ring({{0, 0}, {1, 0}, {0, 1}});
  d.nodes.insert(d.nodes.end(), {{3, 3}, {5, 5}});
  d.edges.push_back({2, 3, corr});
  const auto m = d.subdivision();
  EXPECT_EQ(m.repairs.hanging, 1u);
  EXPECT_EQ(m.repairs.isolated, 2u);
  EXPECT_EQ(m.nodes.size(), 3u);
  EXPECT_EQ(m.polygon_count(), 1u);
  test::expect_valid_subdivision(m);
}

TEST(PlanarSubdivision, ABridgeBetweenTwoTrianglesGoes) {
  Drawing d;
  d.ring({{0, 0}, {1, 0}, {0, 1}});
  d.ring({{3, 0}, {4, 0}, {3, 1}});
  d.edges.push_back({1, 3, corr});
  const auto m = d.subdivision();
  EXPECT_EQ(m.repairs.bridge, 1u);
  EXPECT_EQ(m.polygon_count(), 2u);
  test::expect_valid_subdivision(m);
}

TEST(PlanarSubdivision, ANestedSquareIsJoinedToTheOneAroundIt) {
  Drawing d;
  d.ring({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  d.ring({{1, 1}, {3, 1}, {3, 3}, {1, 3}});
  const auto m = d.subdivision();
  EXPECT_EQ(m.repairs.hole, 2u);
  EXPECT_EQ(m.polygon_count(), 3u);  // the inner square and the ring split in two
  test::expect_valid_subdivision(m);
}

/// A square with a grid of unit squares inside: the inner ones are walled in by the outer ones,
/// so they are joined in later passes, once those around them have been (none removed).
TEST(PlanarSubdivision, SquaresWalledInByOthersAreJoinedInLaterPasses) {
  constexpr int rows = 12;
  Drawing d;
  d.ring({{0, 0}, {3 * rows, 0}, {3 * rows, 3 * rows}, {0, 3 * rows}});
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < rows; ++j) {
      const double x = 3 * i + 1, y = 3 * j + 1;
      d.ring({{x, y}, {x + 1, y}, {x + 1, y + 1}, {x, y + 1}});
    }
  }
  const auto m = d.subdivision();
  EXPECT_EQ(m.repairs.island, 0u);
  EXPECT_EQ(m.repairs.isolated, 0u);
  EXPECT_EQ(m.repairs.hole, 2u * rows * rows);
  EXPECT_EQ(m.nodes.size(), d.nodes.size());
  test::expect_valid_subdivision(m);
}

/// Forty concentric thick C shapes in a square, their gaps on alternate sides: each is walled in
/// by the one around it, so a pass joins a layer or two, and the innermost need far more passes
/// than any fixed limit gave. Every one is joined, none removed.
TEST(PlanarSubdivision, ComponentsNestedLayersDeepAreAllJoined) {
  constexpr int layers = 40, arc = 32;
  constexpr double side = 3 * layers + 10;
  Drawing d;
  d.ring({{-side, -side}, {side, -side}, {side, side}, {-side, side}});
  for (int layer = 0; layer < layers; ++layer) {
    const double r = 3 + 3 * layer, gap = layer % 2 == 0 ? std::numbers::pi : 0;
    std::vector<Vec<2>> shape;
    for (const double radius : {r, r + 1}) {
      for (int i = 0; i <= arc; ++i) {
        const int k = radius == r ? i : arc - i;  // out along the inner arc, back along the outer
        const double t = gap + 0.35 + (2 * std::numbers::pi - 0.7) * k / arc;
        shape.emplace_back(radius * std::cos(t), radius * std::sin(t));
      }
    }
    d.ring(shape);
  }
  const auto m = d.subdivision();
  EXPECT_EQ(m.repairs.island, 0u);
  EXPECT_EQ(m.repairs.hole, 2u * layers);
  EXPECT_EQ(m.nodes.size(), d.nodes.size());
  test::expect_valid_subdivision(m);
}

/// A square cut by a thin slit, with a small square above the slit: the ring nodes nearest the
/// small square line the slit's far side, hidden behind its near side, so every nearest pair is
/// blocked. The square is still joined, by pairs farther off, not removed.
TEST(PlanarSubdivision, AnIslandWhoseNearestRingNodesAreHiddenIsJoinedNotRemoved) {
  constexpr int hidden = 150;  // nodes along the slit's far side, far more than one pass tries
  std::vector<Vec<2>> slit{{0, -10}, {20, -10}, {20, 10}, {0, 10}, {0, 0.01}, {15, 0.01}};
  for (int i = 0; i <= hidden; ++i) slit.emplace_back(15.0 * (hidden - i) / hidden, -0.01);
  Drawing d;
  d.ring(slit);
  d.ring({{7, 0.5}, {8, 0.5}, {8, 1.5}, {7, 1.5}});
  const auto m = d.subdivision();
  EXPECT_EQ(m.repairs.island, 0u);
  EXPECT_EQ(m.repairs.hole, 2u);
  EXPECT_EQ(m.nodes.size(), d.nodes.size());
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
    Drawing d;
    std::vector<Vec<2>>& nodes = d.nodes;
    for (int i = 0; i < 160; ++i) {
      Vec<2> x(lattice(rng), lattice(rng));
      if (!on_lattice) x += Vec<2>(jitter(rng), jitter(rng));
      nodes.push_back(x);
    }
    std::vector<MeshEdge>& edges = d.edges;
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
      d.ring({c, c + Vec<2>(0.2, 0.05), c + Vec<2>(0.1, 0.2)});
    }
    std::erase_if(edges, [](const MeshEdge& e) { return e.a == e.b; });
    const auto m = d.subdivision();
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
  Drawing d;
  d.ring({{0, 0}, {1, 0}, {1, -1}, {0, -1}});
  d.nodes.emplace_back(0.5, 1e-13);
  d.edges.insert(d.edges.end(), {{0, 4, corr}, {4, 1, corr}});
  const auto m = d.subdivision();
  EXPECT_EQ(m.repairs.sliver, 1u);
  EXPECT_EQ(m.polygon_count(), 1u);
  EXPECT_EQ(m.nodes.size(), 5u);
  test::expect_valid_subdivision(m);
}

TEST(PlanarSubdivision, TwoSquaresMeetingAtACornerAreTwoPolygons) {
  Drawing d;
  d.ring(unit_square);
  d.nodes.insert(d.nodes.end(), {{2, 1}, {2, 2}, {1, 2}});
  d.edges.insert(d.edges.end(),
                 {{2, 4, contour}, {4, 5, contour}, {5, 6, contour}, {6, 2, contour}});
  const auto m = d.subdivision();
  EXPECT_EQ(m.polygon_count(), 2u);
  EXPECT_EQ(m.repairs.total(), 0u);
  test::expect_valid_subdivision(m);
}

TEST(PlanarSubdivision, CoincidentNodesBecomeOne) {
  Drawing d;
  d.ring({{0, 0}, {1, 0}, {0, 1}});
  d.nodes.emplace_back(1, 0);
  d.edges.insert(d.edges.end(), {{2, 3, corr}, {3, 0, corr}});
  const auto m = d.subdivision();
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
