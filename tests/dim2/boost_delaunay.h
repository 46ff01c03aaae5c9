/// @file
/// The independent oracle of the Voronoi-dual tests and benchmarks: Boost.Polygon's
/// construct_voronoi on integer sites, with its merging of nearby Voronoi vertices switched off,
/// so that every pair sharing a Voronoi edge is an edge (co-circular sites add edges of zero
/// length, told apart exactly).
#pragma once

#include <algorithm>
#include <array>
#include <boost/polygon/voronoi.hpp>
#include <cstdint>
#include <map>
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
  struct vertex_equality_predicate_type {  // NOLINT(readability-identifier-naming): Boost's name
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
  points.reserve(sites.size());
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

}  // namespace cdf::test
