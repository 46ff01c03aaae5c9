#include "dim2/delaunay.h"

#include <gtest/gtest.h>

#include "dim2/generators.h"
#include "tests/dim2/delaunay_oracle.h"

namespace cdf {
namespace {

std::vector<test::Edge> edges_of(const std::vector<Vec<2>>& sites) {
  std::vector<PointId> all(sites.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = PointId(i);
  std::vector<test::Edge> out;
  for (const DelaunayEdge& e : delaunay_edges(sites, all)) out.push_back({index(e.a), index(e.b)});
  return out;
}

TEST(Delaunay, MatchesBoostOnRandomAndDegenerateSites) {
  for (const char* kind : {"uniform", "clustered", "graded", "pairs", "circle", "lattice"}) {
    for (const int n : {3, 4, 10, 300, 3000}) {
      SCOPED_TRACE(std::string(kind) + " " + std::to_string(n));
      const auto sites = delaunay_sites(kind, n, 7u + unsigned(n));
      test::expect_delaunay(sites, edges_of(sites));
    }
  }
}

TEST(Delaunay, CollinearSitesGiveTheirChain) {
  std::vector<Vec<2>> sites;
  for (const int i : {5, 1, 9, 3, 7}) sites.emplace_back(2.0 * i, 1.0 * i);
  EXPECT_EQ(edges_of(sites), (std::vector<test::Edge>{{0, 3}, {0, 4}, {1, 3}, {2, 4}}));
}

TEST(Delaunay, ApexesAreTheThirdVerticesOfBothTriangles) {
  // A unit square's corners and its centre: four triangles around the centre.
  const std::vector<Vec<2>> sites = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}};
  const std::vector<PointId> all = {PointId(0), PointId(1), PointId(2), PointId(3), PointId(4)};
  for (const DelaunayEdge& e : delaunay_edges(sites, all)) {
    const bool spoke = index(e.b) == 4;
    EXPECT_EQ(e.apexes, spoke ? 2 : 1) << index(e.a) << "-" << index(e.b);
    for (int k = 0; k < e.apexes; ++k)
      EXPECT_EQ(index(e.apex[k]) == 4, !spoke) << index(e.a) << "-" << index(e.b);
  }
}

}  // namespace
}  // namespace cdf
