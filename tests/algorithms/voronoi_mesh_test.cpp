#include "algorithms/voronoi_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "algorithms/cases.h"
#include "core/errors.h"
#include "dim2/generators.h"
#include "dim2/segment_conflict.h"
#include "tests/dim2/delaunay_oracle.h"

namespace cdf {
namespace {

std::vector<test::Edge> edges_of(const VoronoiMesh& mesh) {
  return {mesh.edges.begin(), mesh.edges.end()};
}

TEST(VoronoiMesh, IsTheDelaunayTriangulationOnRandomAndDegenerateSites) {
  for (const char* kind : {"uniform", "clustered", "graded", "pairs", "circle", "lattice"}) {
    for (const int n : {3, 4, 10, 100, 2000}) {
      SCOPED_TRACE(std::string(kind) + " " + std::to_string(n));
      const auto sites = delaunay_sites(kind, n, 11u + unsigned(n));
      const VoronoiMesh mesh = mesh_voronoi(sites, {});
      test::expect_delaunay(sites, edges_of(mesh));
      EXPECT_EQ(mesh.counts.duplicates, 0u);
    }
  }
}

TEST(VoronoiMesh, IsDelaunayOnRoundedCoCircularSites) {
  // Regular polygons and a rotated lattice in doubles: co-circular but for the last bits, so
  // every decision falls to the exact stage.
  for (const int n : {40, 97, 400}) {
    SCOPED_TRACE(n);
    std::vector<Vec<2>> sites;
    if (n == 400) {
      for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 20; ++j)
          sites.emplace_back(std::cos(0.5) * i - std::sin(0.5) * j,
                             std::sin(0.5) * i + std::cos(0.5) * j);
    } else {
      for (int k = 0; k < n; ++k)
        sites.emplace_back(std::cos(2 * M_PI * k / n), std::sin(2 * M_PI * k / n));
    }
    const VoronoiMesh mesh = mesh_voronoi(sites, {});
    test::expect_empty_circles(sites, mesh.triangles);
    EXPECT_EQ(mesh.edges.size(), 3 * sites.size() - 3 - test::hull_sites(sites));
  }
}

TEST(VoronoiMesh, MatchesBoostOnTwentyThousandSites) {
  for (const char* kind : {"uniform", "clustered", "graded", "lattice"}) {
    SCOPED_TRACE(kind);
    const auto sites = delaunay_sites(kind, 20000, 5);
    test::expect_delaunay(sites, edges_of(mesh_voronoi(sites, {})));
  }
}

TEST(VoronoiMesh, ClustersFarBelowTheRootsScaleStayCheap) {
  // Clusters of 100 sites, 1e-9 to 1e-3 across, in the unit square: seen from afar, each is a
  // long list the loose bound cannot shorten, which made annuli of about 38,000 leaves per
  // octave of distance (some 2M leaves here) before the dominance cut took such lists.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Vec<2>> sites;
  for (const double scale : {1e-9, 1e-7, 1e-5, 1e-3}) {
    const Vec<2> corner(unit(rng), unit(rng));
    for (int i = 0; i < 100; ++i) sites.push_back(corner + scale * Vec<2>(unit(rng), unit(rng)));
  }
  const VoronoiMesh mesh = mesh_voronoi(sites, {});
  test::expect_empty_circles(sites, mesh.triangles);  // Boost takes integers only
  EXPECT_LT(mesh.tree.leaf_count(), 100 * sites.size());
}

TEST(VoronoiMesh, AClusterDoublesCannotOrderFromAfarStaysCheap) {
  // 100 sites 1e-9 across and four 5e9 away: from most of the root their squared distances
  // differ below their rounding, so no cut or split parts them; cells that far stop splitting
  // and the leaves' exact test decides (873,562 leaves and 47 s before).
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Vec<2>> sites;
  sites.reserve(104);
  for (int i = 0; i < 100; ++i) sites.push_back(1e-9 * Vec<2>(unit(rng), unit(rng)));
  for (const Vec<2>& far :
       {Vec<2>(4.5e9, 4.5e9), Vec<2>(4.5e9, 5.5e9), Vec<2>(5.5e9, 5.5e9), Vec<2>(5.5e9, 4.5e9)})
    sites.push_back(far);
  const VoronoiMesh mesh = mesh_voronoi(sites, {});
  test::expect_empty_circles(sites, mesh.triangles);
  EXPECT_LT(mesh.tree.leaf_count(), 100 * sites.size());
}

TEST(VoronoiMesh, FindsTheEdgesOutsideATightRoot) {
  // The root is the sites' bounding square: every Voronoi edge between hull sites whose
  // circumcentres lie outside it is found all the same (thesis Fig. 5.23 lost them).
  for (const unsigned seed : {1u, 2u, 3u}) {
    const auto sites = delaunay_sites("uniform", 200, seed);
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
  const auto sites = delaunay_sites("lattice", 400, 1);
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

/// The signed area the triangles cover.
double area_of(const std::vector<Vec<2>>& sites,
               const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  double area = 0;
  for (const auto& t : triangles) {
    const Vec<2>&a = sites[t[0]], &b = sites[t[1]], &c = sites[t[2]];
    area += ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x()) / 2;
  }
  return area;
}

/// The hole properties: every boundary segment an edge, no triangle inside a hole (right of the
/// boundary), and the triangles tiling the rest of the hull.
void expect_holes_kept(const VoronoiInput& input, const VoronoiMesh& mesh, double hole_area) {
  EXPECT_GT(mesh.counts.ghosts, 0u);
  EXPECT_EQ(mesh.counts.missing_segments, 0u);
  for (const auto& s : input.segments)
    EXPECT_TRUE(std::binary_search(mesh.edges.begin(), mesh.edges.end(),
                                   std::array{std::min(s[0], s[1]), std::max(s[0], s[1])}))
        << s[0] << "-" << s[1];
  // No edge crosses a boundary segment (they may share an end).
  for (const auto& e : mesh.edges) {
    for (const auto& s : input.segments) {
      if (std::min(s[0], s[1]) == e[0] && std::max(s[0], s[1]) == e[1]) continue;
      EXPECT_FALSE(segments_conflict(input.sites[e[0]], input.sites[e[1]], input.sites[s[0]],
                                     input.sites[s[1]]))
          << e[0] << "-" << e[1] << " crosses " << s[0] << "-" << s[1];
    }
  }
  // A triangle on a segment lies on its left, the domain side.
  for (const auto& t : mesh.triangles)
    for (const auto& s : input.segments)
      for (int i = 0; i < 3; ++i)
        if (t[i] == s[1] && t[(i + 1) % 3] == s[0]) ADD_FAILURE() << "triangle in a hole";
  const double hull = area_of(input.sites, mesh_voronoi(input.sites, {}).triangles);
  EXPECT_NEAR(area_of(input.sites, mesh.triangles), hull - hole_area, 1e-9 * hull);
}

double ring_area(const std::vector<Vec<2>>& sites, const std::vector<BoundarySegment>& ring) {
  double a = 0;
  for (const auto& s : ring)
    a += sites[s[0]].x() * sites[s[1]].y() - sites[s[1]].x() * sites[s[0]].y();
  return std::abs(a) / 2;
}

TEST(VoronoiMesh, KeepsTheHoleOfTheThesisCase) {
  const VoronoiCase c = voronoi_case("voronoi-hole");
  const VoronoiMesh mesh = mesh_voronoi(c.input.sites, c.job);
  expect_holes_kept(c.input, mesh, ring_area(c.input.sites, c.input.segments));
  EXPECT_EQ(mesh.counts.hole_triangles, 0u);
}

/// Random sites around a rotated hexagonal hole (clockwise: the domain outside, on the left)
/// whose sides are sampled at the sites' spacing; no site within `margin` of its corners' circle.
VoronoiInput hexagon_hole(unsigned seed, double margin) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec<2>> corners;
  const double turn = u(rng);
  for (int k = 5; k >= 0; --k)
    corners.emplace_back(0.5 + 0.25 * std::cos(turn + k * M_PI / 3),
                         0.5 + 0.25 * std::sin(turn + k * M_PI / 3));
  PolyFile poly;
  for (std::size_t k = 0; k < 6; ++k)
    for (int i = 0; i < 5; ++i)
      poly.vertices.push_back(corners[k] + (corners[(k + 1) % 6] - corners[k]) * (i / 5.0));
  for (std::uint32_t i = 0; i < 30; ++i) poly.segments.push_back({i, (i + 1) % 30});
  std::vector<Vec<2>> sites;
  while (sites.size() < 400) {
    const Vec<2> x(u(rng), u(rng));
    if ((x - Vec<2>(0.5, 0.5)).norm() > 0.25 + margin) sites.push_back(x);
  }
  return with_boundary(sites, poly);
}

TEST(VoronoiMesh, KeepsRandomPolygonalHoles) {
  for (const unsigned seed : {1u, 2u, 3u, 4u}) {
    const VoronoiInput input = hexagon_hole(seed, 0.03);
    VoronoiJob job;
    job.segments = input.segments;
    const VoronoiMesh mesh = mesh_voronoi(input.sites, job);
    expect_holes_kept(input, mesh, ring_area(input.sites, input.segments));
  }
}

/// A site just outside one side of the hole makes that side no Delaunay edge: the hole is still
/// removed, and the flood from the other sides does not run through the gap into the domain.
TEST(VoronoiMesh, AHoleWithASideMissingKeepsTheDomain) {
  for (const unsigned seed : {1u, 2u, 3u, 4u}) {
    VoronoiInput input = hexagon_hole(seed, 0.03);
    const auto& side = input.segments[7];
    const Vec<2> a = input.sites[side[0]], b = input.sites[side[1]];
    const Vec<2> out(-(b - a).y(), (b - a).x());  // the domain's side: left of a -> b
    input.sites.push_back(0.5 * (a + b) + 0.05 * out);
    VoronoiJob job;
    job.segments = input.segments;
    const VoronoiMesh mesh = mesh_voronoi(input.sites, job);
    EXPECT_GE(mesh.counts.missing_segments, 1u) << seed;
    const double hull = area_of(input.sites, mesh_voronoi(input.sites, {}).triangles);
    const double hole = ring_area(input.sites, input.segments);
    // Only the few triangles the missing side passes through may fall either way.
    EXPECT_NEAR(area_of(input.sites, mesh.triangles), hull - hole, 0.05 * hole) << seed;
  }
}

TEST(VoronoiMesh, RecoversTheAirfoilTrailingEdge) {
  const VoronoiCase c = voronoi_case("naca0012-combined");
  const VoronoiMesh mesh = mesh_voronoi(c.input.sites, c.job);
  expect_holes_kept(c.input, mesh, ring_area(c.input.sites, c.input.segments));
}

TEST(VoronoiMesh, RefusesOverlappingHoles) {
  PolyFile poly;
  poly.vertices = {{0.2, 0.2}, {0.2, 0.6}, {0.6, 0.6}, {0.6, 0.2},
                   {0.4, 0.4}, {0.4, 0.8}, {0.8, 0.8}, {0.8, 0.4}};
  poly.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}};
  const VoronoiInput input = with_boundary({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, poly);
  VoronoiJob job;
  job.segments = input.segments;
  EXPECT_THROW(mesh_voronoi(input.sites, job), InputError);
}

}  // namespace
}  // namespace cdf
