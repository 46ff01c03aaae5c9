/// @file
/// The checks of the Voronoi-dual tests against the oracle (boost_delaunay.h) and, for sites
/// that are not integers, against the empty-circle property.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "core/robust_predicates.h"
#include "core/types.h"
#include "tests/dim2/boost_delaunay.h"

namespace cdf::test {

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
