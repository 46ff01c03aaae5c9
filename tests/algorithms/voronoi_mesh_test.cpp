#include "algorithms/voronoi_mesh.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "tests/dim2/delaunay_oracle.h"

namespace cdf {
namespace {

std::vector<test::Edge> edges_of(const VoronoiMesh& mesh) {
  return {mesh.edges.begin(), mesh.edges.end()};
}

TEST(VoronoiMesh, IsTheDelaunayTriangulationOnRandomAndDegenerateSites) {
  for (const char* kind : {"uniform", "clustered", "graded", "pairs", "circle", "lattice"})
    for (const int n : {3, 4, 10, 100, 2000}) {
      SCOPED_TRACE(std::string(kind) + " " + std::to_string(n));
      const auto sites = test::grid_sites(kind, n, 11u + unsigned(n));
      const VoronoiMesh mesh = mesh_voronoi(sites, {});
      test::expect_delaunay(sites, edges_of(mesh));
      EXPECT_EQ(mesh.counts.duplicates, 0u);
    }
}

TEST(VoronoiMesh, MatchesBoostOnTwentyThousandSites) {
  for (const char* kind : {"uniform", "graded"}) {
    SCOPED_TRACE(kind);
    const auto sites = test::grid_sites(kind, 20000, 5);
    test::expect_delaunay(sites, edges_of(mesh_voronoi(sites, {})));
  }
}

TEST(VoronoiMesh, FindsTheEdgesOutsideATightRoot) {
  // The root is the sites' bounding square: every Voronoi edge between hull sites whose
  // circumcentres lie outside it is found all the same (thesis Fig. 5.23 lost them).
  for (const unsigned seed : {1u, 2u, 3u}) {
    const auto sites = test::grid_sites("uniform", 200, seed);
    Box<2> box{sites[0], sites[0]};
    for (const auto& s : sites) box = {box.lo.cwiseMin(s), box.hi.cwiseMax(s)};
    VoronoiJob job;
    job.root = Cube<2>{box.lo, (box.hi - box.lo).maxCoeff()};
    const VoronoiMesh mesh = mesh_voronoi(sites, job);
    EXPECT_GT(mesh.counts.outside_sites, 0u);
    test::expect_delaunay(sites, edges_of(mesh));
  }
}

TEST(VoronoiMesh, TrianglesCoverTheHullCounterClockwise) {
  const auto sites = test::grid_sites("lattice", 400, 1);
  const VoronoiMesh mesh = mesh_voronoi(sites, {});
  EXPECT_EQ(mesh.triangles.size(), 2 * sites.size() - 2 - test::hull_sites(sites));
  for (const auto& t : mesh.triangles) EXPECT_GT(orient(sites[t[0]], sites[t[1]], sites[t[2]]), 0);
}

TEST(VoronoiMesh, MergesDuplicatesKeepingTheFirstIndex) {
  std::vector<Vec<2>> sites = {{0, 0}, {4, 0}, {0, 4}, {4, 0}, {3, 3}, {0, 0}};
  const VoronoiMesh mesh = mesh_voronoi(sites, {});
  EXPECT_EQ(mesh.counts.duplicates, 2u);
  EXPECT_EQ(edges_of(mesh), (std::vector<test::Edge>{{0, 1}, {0, 2}, {0, 4}, {1, 4}, {2, 4}}));
}

TEST(VoronoiMesh, CollinearSitesGiveTheirChain) {
  std::vector<Vec<2>> sites;
  for (const int i : {4, 0, 2, 1, 3}) sites.emplace_back(3.0 * i, -1.0 * i);
  const VoronoiMesh mesh = mesh_voronoi(sites, {});
  EXPECT_EQ(edges_of(mesh), (std::vector<test::Edge>{{0, 4}, {1, 3}, {2, 3}, {2, 4}}));
  EXPECT_TRUE(mesh.triangles.empty());
}

TEST(VoronoiMesh, RefusesBadInput) {
  EXPECT_THROW(mesh_voronoi(std::vector<Vec<2>>{{0, 0}, {1, 1}}, {}), InputError);
  EXPECT_THROW(mesh_voronoi(std::vector<Vec<2>>{{0, 0}, {1, 1}, {1, 1}, {0, 0}}, {}), InputError);
  const std::vector<Vec<2>> line = {{0, 0}, {1, 1}, {2, 2}, {3, 3}};
  VoronoiJob hole;
  hole.segments = {{0, 1}, {1, 2}, {2, 0}};
  EXPECT_THROW(mesh_voronoi(line, hole), InputError);
  VoronoiJob outside;
  outside.root = Cube<2>{{0, 0}, 2};
  EXPECT_THROW(mesh_voronoi(line, outside), InputError);
  VoronoiJob missing;
  missing.segments = {{0, 9}};
  EXPECT_THROW(mesh_voronoi(line, missing), InputError);
}

}  // namespace
}  // namespace cdf
