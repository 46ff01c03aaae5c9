#include "dim2/half_edge_faces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "dim2/planar_subdivision.h"

namespace cdf {
namespace {

/// A jittered n x n grid of nodes, its cells' sides and in some cells a diagonal: planar,
/// connected.
struct GridGraph {
  std::vector<Vec<2>> xy;
  std::vector<MeshEdge> edges;
};

GridGraph grid_graph(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::bernoulli_distribution coin, diagonal(0.3);
  GridGraph g;
  const auto id = [n](int i, int j) { return static_cast<std::uint32_t>(i * n + j); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) g.xy.emplace_back(i + jitter(rng), j + jitter(rng));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i + 1 < n) g.edges.push_back({id(i, j), id(i + 1, j), EdgeKind::contour});
      if (j + 1 < n) g.edges.push_back({id(i, j), id(i, j + 1), EdgeKind::contour});
      if (i + 1 < n && j + 1 < n && diagonal(rng))
        g.edges.push_back(coin(rng) ? MeshEdge{id(i, j), id(i + 1, j + 1), EdgeKind::contour}
                                    : MeshEdge{id(i + 1, j), id(i, j + 1), EdgeKind::contour});
    }
  }
  return g;
}

/// The live graph's components with an edge, its nodes with an edge, and its cut edges, by
/// brute force: without a cut edge there are more components, counting as one each the nodes
/// it leaves without an edge.
struct Census {
  std::size_t components = 0, nodes = 0, edges = 0;
  std::set<std::uint32_t> cut_edges;
};

std::size_t components_of(const HalfEdgeFaces& g, std::uint32_t without, std::size_t& nodes) {
  std::vector<std::uint32_t> parent(g.xy().size());
  for (std::uint32_t v = 0; v < parent.size(); ++v) parent[v] = v;
  const auto find = [&](std::uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  std::vector<char> touched(g.xy().size(), 0);
  for (std::uint32_t e = 0; e < g.edges().size(); ++e) {
    if (!g.alive(e) || e == without) continue;
    touched[g.edges()[e].a] = touched[g.edges()[e].b] = 1;
    parent[find(g.edges()[e].a)] = find(g.edges()[e].b);
  }
  std::size_t components = 0;
  nodes = 0;
  for (std::uint32_t v = 0; v < parent.size(); ++v) {
    nodes += touched[v];
    components += touched[v] && find(v) == v;
  }
  return components;
}

Census census(const HalfEdgeFaces& g) {
  Census c;
  c.components = components_of(g, HalfEdgeFaces::none, c.nodes);
  for (std::uint32_t e = 0; e < g.edges().size(); ++e) {
    if (!g.alive(e)) continue;
    ++c.edges;
    std::size_t nodes = 0;
    if (components_of(g, e, nodes) + (c.nodes - nodes) > c.components) c.cut_edges.insert(e);
  }
  return c;
}

/// Euler's formula per component: E - V + 2 face cycles, one of them unbounded; the face cycles
/// use every live half-edge once; bounded faces turn counter-clockwise, the others do not.
void expect_faces_match_euler(const HalfEdgeFaces& g, const Census& c) {
  std::size_t faces = 0, bounded = 0, half_edges = 0;
  for (std::uint32_t f = 0; f < g.face_count(); ++f) {
    if (!g.face_alive(f)) continue;
    ++faces;
    std::uint32_t lowest = HalfEdgeFaces::none;
    g.for_each_half_edge(f, [&](std::uint32_t h) { lowest = std::min(lowest, h); });
    EXPECT_EQ(g.face_first(f), lowest) << "face " << f;
    bounded += g.bounded(f);
    half_edges += g.face_size(f);
    // Qualified: in a unity build, a neighbouring test's helper of that name would hide it.
    const double area = cdf::ring_area(g.xy(), g.face_nodes(f));
    if (g.bounded(f)) {
      EXPECT_GT(area, 0) << "face " << f;
    } else {
      EXPECT_LE(area, 0) << "face " << f;
    }
  }
  EXPECT_EQ(faces, c.edges - c.nodes + 2 * c.components);
  EXPECT_EQ(bounded, c.edges - c.nodes + c.components);
  EXPECT_EQ(half_edges, 2 * c.edges);
}

TEST(HalfEdgeFaces, TracedFacesMatchEulerAndCutEdgesAsEdgesAreKilledAndAdded) {
  for (const unsigned seed : {1u, 2u, 3u, 4u, 5u, 6u}) {
    SCOPED_TRACE(seed);
    std::mt19937 rng(seed);
    const GridGraph grid = grid_graph(9, rng);
    HalfEdgeFaces g(grid.xy, grid.edges, std::vector<char>(grid.edges.size(), 1));
    g.update();
    EXPECT_EQ(g.remove_hanging(), 0u);
    g.trace_faces();
    {
      const Census c = census(g);
      EXPECT_TRUE(c.cut_edges.empty());
      EXPECT_TRUE(g.bridges().empty());
      expect_faces_match_euler(g, c);
    }
    std::vector<std::uint32_t> killed;
    std::size_t cut_edges = 0, bridges = 0;
    for (int step = 0; step < 60; ++step) {
      SCOPED_TRACE(step);
      std::vector<std::uint32_t> live;
      for (std::uint32_t e = 0; e < g.edges().size(); ++e)
        if (g.alive(e)) live.push_back(e);
      if (live.empty()) break;
      const bool adding = step % 10 == 9 && !killed.empty();
      if (adding) {
        // Edges of the planar grid taken back in: a rebuild and a full trace.
        for (const std::uint32_t e : killed) g.add_edge(g.edges()[e]);
        killed.clear();
      } else {
        for (int k = 0; k < 3; ++k) {
          const std::uint32_t e = live[rng() % live.size()];
          if (!g.alive(e)) continue;
          g.kill(e);
          killed.push_back(e);
        }
      }
      g.update();
      g.remove_hanging();
      g.trace_faces();
      if (step % 3 == 0) {
        g.number_faces();
        for (std::uint32_t f = 1; f < g.face_count(); ++f)
          EXPECT_LT(g.face_first(f - 1), g.face_first(f));
      }
      const Census c = census(g);
      expect_faces_match_euler(g, c);
      // A full trace finds every cut edge; a retrace those on the faces it walks.
      const std::set<std::uint32_t> found(g.bridges().begin(), g.bridges().end());
      cut_edges += c.cut_edges.size();
      bridges += found.size();
      if (adding) {
        EXPECT_EQ(found, c.cut_edges);
      } else {
        EXPECT_TRUE(
            std::includes(c.cut_edges.begin(), c.cut_edges.end(), found.begin(), found.end()));
      }
    }
    EXPECT_EQ(bridges > 0, cut_edges > 0);
  }
}

TEST(HalfEdgeFaces, DumbbellsHandleIsItsBridgesAndFallsAwayWithABell) {
  // Two unit squares joined through node 8 by edges 3-8 and 8-4.
  const std::vector<Vec<2>> xy{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {3, 0},
                               {4, 0}, {4, 1}, {3, 1}, {2, .5}};
  std::vector<MeshEdge> edges;
  for (const auto& [a, b] :
       {std::pair{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {2, 8}, {8, 7}})
    edges.push_back({std::uint32_t(a), std::uint32_t(b), EdgeKind::contour});
  HalfEdgeFaces g(xy, edges, std::vector<char>(edges.size(), 1));
  g.update();
  EXPECT_EQ(g.remove_hanging(), 0u);
  g.trace_faces();
  const std::set<std::uint32_t> found(g.bridges().begin(), g.bridges().end());
  EXPECT_EQ(found, (std::set<std::uint32_t>{8, 9}));
  expect_faces_match_euler(g, census(g));
  std::size_t bounded = 0;
  for (std::uint32_t f = 0; f < g.face_count(); ++f) bounded += g.bounded(f);
  EXPECT_EQ(bounded, 2u);
  // Without a side of the first square, the rest of it and the handle hang: five more go.
  g.kill(0);
  g.update();
  EXPECT_EQ(g.remove_hanging(), 5u);
  g.trace_faces();
  g.number_faces();
  EXPECT_EQ(g.face_count(), 2u);
  expect_faces_match_euler(g, census(g));
}

}  // namespace
}  // namespace cdf
