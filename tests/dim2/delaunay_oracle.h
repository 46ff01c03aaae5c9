/// @file
/// The independent oracle of the Voronoi-dual tests: Boost.Polygon's construct_voronoi on
/// integer sites, with its merging of nearby Voronoi vertices switched off, so that every pair
/// sharing a Voronoi edge is an edge (co-circular sites add edges of zero length).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <boost/polygon/voronoi.hpp>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "core/robust_predicates.h"
#include "core/types.h"

namespace cdf::test {

using Edge = std::array<std::uint32_t, 2>;

/// Boost's traits with vertex merging off: its topology is exact for integer input.
struct ExactVoronoiTraits {
  using coordinate_type = double;
  using cell_type = boost::polygon::voronoi_cell<double>;
  using vertex_type = boost::polygon::voronoi_vertex<double>;
  using edge_type = boost::polygon::voronoi_edge<double>;
  struct vertex_equality_predicate_type {
    bool operator()(const vertex_type&, const vertex_type&) const { return false; }
  };
};

/// What the oracle says of the sites' Delaunay edges, i < j.
struct OracleEdges {
  std::vector<Edge> voronoi;   ///< pairs whose Voronoi cells share an edge of positive length
  std::vector<Edge> optional;  ///< other pairs around a Voronoi vertex of four or more cells
};

/// @pre the sites have integer coordinates of magnitude below 2^31 and are distinct
inline OracleEdges boost_delaunay_edges(const std::vector<Vec<2>>& sites) {
  std::vector<boost::polygon::point_data<int>> points;
  for (const auto& s : sites) points.emplace_back(int(s.x()), int(s.y()));
  boost::polygon::voronoi_diagram<double, ExactVoronoiTraits> vd;
  boost::polygon::construct_voronoi(points.begin(), points.end(), &vd);
  // Co-circular sites give Voronoi vertices at one position joined by edges of zero length
  // (decided exactly: the sites of the triangles on both sides are co-circular). Those edges
  // are optional, as is every other pair around the vertices they join.
  std::map<const void*, const void*> parent;
  auto find = [&](const void* v) {
    while (parent.count(v) && parent[v] != v) v = parent[v];
    return v;
  };
  std::set<Edge> edges;
  auto site = [&](const auto* edge) { return sites[edge->cell()->source_index()]; };
  for (const auto& e : vd.edges()) {
    const auto i = std::uint32_t(e.cell()->source_index());
    const auto j = std::uint32_t(e.twin()->cell()->source_index());
    const bool zero = e.vertex0() && e.vertex1() &&
                      lifted_sign<2>({site(&e), site(e.twin()), site(e.next()->twin())},
                                     site(e.prev()->twin())) == 0;
    if (zero)
      parent[find(e.vertex0())] = find(e.vertex1());
    else
      edges.insert({std::min(i, j), std::max(i, j)});
  }
  std::map<const void*, std::set<std::uint32_t>> around;
  for (const auto& e : vd.edges())
    if (e.vertex0()) around[find(e.vertex0())].insert(std::uint32_t(e.cell()->source_index()));
  std::set<Edge> optional;
  for (const auto& [at, cells] : around) {
    if (cells.size() < 4) continue;
    for (auto a = cells.begin(); a != cells.end(); ++a)
      for (auto b = std::next(a); b != cells.end(); ++b)
        if (!edges.count({*a, *b})) optional.insert({*a, *b});
  }
  return {{edges.begin(), edges.end()}, {optional.begin(), optional.end()}};
}

/// Sites on the integer grid [0, 2^20)^2: `kind` uniform, close pairs on a finer grid ("pairs"),
/// clustered about five centres, graded towards the curve y = 0.3 sin(x) + 0.5 (spacing growing
/// geometrically away from it), or a square lattice (co-circular everywhere).
inline std::vector<Vec<2>> grid_sites(const std::string& kind, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g(0, 1);
  const double scale = 1 << 20;
  std::set<std::pair<long, long>> seen;
  std::vector<Vec<2>> out;
  auto add = [&](double x, double y) {
    const long ix = std::clamp(long(x * scale), 0L, long(scale) - 1);
    const long iy = std::clamp(long(y * scale), 0L, long(scale) - 1);
    if (seen.insert({ix, iy}).second) out.emplace_back(double(ix), double(iy));
  };
  if (kind == "pairs") {
    // Pairs one unit apart on a grid of 2^30: Voronoi edges 2^-30 of the extent long, below
    // the quadtree's deepest level.
    std::uniform_int_distribution<long> coord(0, (1L << 30) - 2);
    for (int k = 0; int(out.size()) < n; ++k) {
      const long x = coord(rng), y = coord(rng);
      out.emplace_back(double(x), double(y));
      out.emplace_back(double(x + (k % 2)), double(y + 1 - (k % 2)));
    }
    return out;
  }
  if (kind == "circle") {
    // All 324 integer points of the circle of radius 5 * 13 * 17 * 29: co-circular, one
    // Voronoi vertex shared by every cell (n is ignored).
    const long r = 5 * 13 * 17 * 29, c = 1 << 19;
    for (long x = -r; x <= r; ++x) {
      const auto y = long(std::llround(std::sqrt(double(r * r - x * x))));
      if (x * x + y * y != r * r) continue;
      out.emplace_back(double(c + x), double(c + y));
      if (y != 0) out.emplace_back(double(c + x), double(c - y));
    }
    return out;
  }
  if (kind == "lattice") {
    const int m = std::max(2, int(std::sqrt(double(n))));
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) add((i + 0.5) / m, (j + 0.5) / m);
    return out;
  }
  std::vector<Vec<2>> centres(5);
  for (auto& c : centres) c = {0.2 + 0.6 * u(rng), 0.2 + 0.6 * u(rng)};
  for (int k = 0; int(out.size()) < n && k < 20 * n; ++k) {
    if (kind == "uniform") {
      add(u(rng), u(rng));
    } else if (kind == "clustered") {
      const Vec<2>& c = centres[k % 5];
      add(c.x() + 0.03 * g(rng), c.y() + 0.03 * g(rng));
    } else {
      const double x = u(rng), side = u(rng) < 0.5 ? -1 : 1;
      add(x, 0.5 + 0.3 * std::sin(6 * x) + side * 1e-5 * std::pow(1.3, 40 * u(rng)));
    }
  }
  return out;
}

/// Sites on the convex hull, collinear ones included: a triangulation has 3n - 3 - h edges.
/// @pre the sites do not all lie on one line
inline std::size_t hull_sites(std::vector<Vec<2>> p) {
  std::sort(p.begin(), p.end(), [](const Vec<2>& a, const Vec<2>& b) {
    return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
  });
  std::vector<Vec<2>> hull;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t base = hull.size();
    for (const Vec<2>& x : p) {
      while (hull.size() >= base + 2 && orient(hull[hull.size() - 2], hull.back(), x) < 0)
        hull.pop_back();
      hull.push_back(x);
    }
    hull.pop_back();
    std::reverse(p.begin(), p.end());
  }
  return hull.size();
}

/// `ours` is a Delaunay triangulation of the sites: it holds every pair sharing a Voronoi edge,
/// other edges only between co-circular sites around one Voronoi vertex, and as many edges as a
/// triangulation has. For sites in general position this is equality with the oracle.
inline void expect_delaunay(const std::vector<Vec<2>>& sites, const std::vector<Edge>& ours) {
  const OracleEdges oracle = boost_delaunay_edges(sites);
  std::vector<Edge> missing, extra, not_allowed;
  std::set_difference(oracle.voronoi.begin(), oracle.voronoi.end(), ours.begin(), ours.end(),
                      std::back_inserter(missing));
  std::set_difference(ours.begin(), ours.end(), oracle.voronoi.begin(), oracle.voronoi.end(),
                      std::back_inserter(extra));
  std::set_difference(extra.begin(), extra.end(), oracle.optional.begin(), oracle.optional.end(),
                      std::back_inserter(not_allowed));
  EXPECT_TRUE(missing.empty()) << missing.size() << " Delaunay edges missing, first "
                               << missing[0][0] << "-" << missing[0][1];
  EXPECT_TRUE(not_allowed.empty()) << not_allowed.size() << " edges are not Delaunay, first "
                                   << not_allowed[0][0] << "-" << not_allowed[0][1];
  const std::size_t n = sites.size();
  bool collinear = true;
  for (std::size_t k = 2; k < n && collinear; ++k)
    collinear = orient(sites[0], sites[1], sites[k]) == 0;
  EXPECT_EQ(ours.size(), collinear ? n - 1 : 3 * n - 3 - hull_sites(sites))
      << "not a triangulation";
}

/// For sites Boost cannot take (not integers): the triangles are counter-clockwise, as many as a
/// triangulation of the hull has, and no site lies strictly inside any circumcircle (exact).
inline void expect_empty_circles(const std::vector<Vec<2>>& sites,
                                 const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  EXPECT_EQ(triangles.size(), 2 * sites.size() - 2 - hull_sites(sites));
  std::size_t inside = 0;
  for (const auto& t : triangles) {
    ASSERT_GT(orient(sites[t[0]], sites[t[1]], sites[t[2]]), 0);
    for (const Vec<2>& x : sites)
      inside += lifted_sign<2>({sites[t[0]], sites[t[1]], sites[t[2]]}, x) > 0;
  }
  EXPECT_EQ(inside, 0u) << "sites inside circumcircles";
}

}  // namespace cdf::test
