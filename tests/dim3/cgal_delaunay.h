/// @file
/// The test oracle for 3D Delaunay edges: CGAL's Delaunay_triangulation_3 with exact predicates
/// (test and benchmark only; CGAL is GPL).
#pragma once

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/types.h"

namespace cdf::test {

/// The edges of CGAL's Delaunay tetrahedralisation of distinct sites, by site index, sorted.
inline std::vector<std::array<std::uint32_t, 2>> cgal_delaunay_edges(
    std::span<const Vec<3>> sites) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Vb = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, K>;
  using Tds = CGAL::Triangulation_data_structure_3<Vb>;
  using Delaunay = CGAL::Delaunay_triangulation_3<K, Tds>;
  std::vector<std::pair<K::Point_3, std::uint32_t>> points;
  points.reserve(sites.size());
  for (std::uint32_t i = 0; i < sites.size(); ++i)
    points.emplace_back(K::Point_3(sites[i][0], sites[i][1], sites[i][2]), i);
  const Delaunay dt(points.begin(), points.end());
  std::vector<std::array<std::uint32_t, 2>> edges;
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    const std::uint32_t a = e->first->vertex(e->second)->info();
    const std::uint32_t b = e->first->vertex(e->third)->info();
    edges.push_back({std::min(a, b), std::max(a, b)});
  }
  std::sort(edges.begin(), edges.end());
  return edges;
}

}  // namespace cdf::test
