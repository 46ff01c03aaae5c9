// 3D Voronoi-dual edges end to end: the octree's search and incremental insertion both give
// CGAL's edges, in general position and on co-spherical inputs (both perturb alike), whatever
// the root; input indices kept through the Morton order, duplicates mapped to their first
// index; bad input refused.
#include "algorithms/voronoi_edges_3d.h"

#include <gtest/gtest.h>

#include <random>

#include "core/errors.h"
#include "core/robust_predicates.h"
#include "dim3/generators.h"
#include "tests/dim3/cgal_delaunay.h"
#include "tests/point_sets.h"
#include "tests/scale.h"

namespace cdf {
namespace {

std::vector<Vec<3>> lattice(int n) {
  std::vector<Vec<3>> sites;
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y)
      for (int z = 0; z < n; ++z) sites.emplace_back(x, y, z);
  return sites;
}

/// Integer points exactly on the sphere |x| = 15 (x^2 + y^2 + z^2 = 225), and its centre's
/// neighbourhood empty: every site is nearest to the centre, one leaf's list holds them all.
std::vector<Vec<3>> on_one_sphere() {
  std::vector<Vec<3>> sites;
  for (int x = -15; x <= 15; ++x)
    for (int y = -15; y <= 15; ++y)
      for (int z = -15; z <= 15; ++z)
        if (x * x + y * y + z * z == 225) sites.emplace_back(x, y, z);
  return sites;
}

VoronoiJob3d with(Voronoi3dMethod method, const std::optional<Cube<3>>& root = std::nullopt) {
  VoronoiJob3d job;
  job.method = method;
  job.root = root;
  return job;
}

TEST(VoronoiEdges3d, BothMethodsGiveCgalsEdges) {
  std::mt19937_64 rng(5);
  std::vector<Vec<3>> jittered = lattice(7);
  for (Vec<3>& p : jittered)
    if (rng() % 3 == 0) p[int(rng() % 3)] += (rng() % 2 ? 1 : -1) * 0x1p-40;
  // Far from 1 both ways: products overflow or underflow double, the exact stage decides.
  std::vector<Vec<3>> huge = test::coords(test::uniform<3>(300, 8)), tiny = huge;
  for (Vec<3>& p : huge) p *= 1e150;
  for (Vec<3>& p : tiny) p *= 1e-150;
  const std::vector<std::pair<std::string, std::vector<Vec<3>>>> inputs = {
      {"uniform", test::coords(test::uniform<3>(test::at_scale(5000), 1))},
      {"clustered", test::coords(test::clustered<3>(test::at_scale(5000), 2))},
      {"random sphere", test::coords(test::on_sphere<3>(test::at_scale(2000), 3))},
      {"fibonacci sphere",
       test::coords(sphere_points(Vec<3>::Constant(0.5), 0.4, test::at_scale(3000)))},
      {"lattice 10^3", lattice(10)},
      {"jittered lattice 7^3", jittered},
      {"one sphere", on_one_sphere()},
      {"uniform 300 at 1e150", huge},
      {"uniform 300 at 1e-150", tiny}};
  for (const auto& [name, sites] : inputs) {
    SCOPED_TRACE(name);
    const auto expected = test::cgal_delaunay_edges(sites);
    const VoronoiEdges3d octree = voronoi_edges_3d(sites, with(Voronoi3dMethod::octree));
    EXPECT_EQ(octree.edges, expected);
    EXPECT_GT(octree.leaves, 1u);
    EXPECT_EQ(voronoi_edges_3d(sites, with(Voronoi3dMethod::incremental)).edges, expected);
    if (name == "one sphere") {
      EXPECT_GT(octree.triangulated_leaves, 0u);
    }
  }
}

TEST(VoronoiEdges3d, AClusterFarBelowTheRootsScaleStaysCheap) {
  // 200 sites 1e-6 across and four 1e7 away: the cluster, seen from afar, is a long list the
  // loose bound cannot shorten, and is cut by dominance instead of splitting down to the far rule.
  std::vector<Vec<3>> sites = test::coords(test::uniform<3>(200, 4));
  for (Vec<3>& p : sites) p *= 1e-6;
  for (const Vec<3>& far :
       {Vec<3>(1e7, 0, 0), Vec<3>(0, 1e7, 0), Vec<3>(0, 0, 1e7), Vec<3>(1e7, 1e7, 1e7)})
    sites.push_back(far);
  const VoronoiEdges3d octree = voronoi_edges_3d(sites, with(Voronoi3dMethod::octree));
  EXPECT_EQ(octree.edges, test::cgal_delaunay_edges(sites));
  EXPECT_LT(octree.leaves, 50 * sites.size());
}

TEST(VoronoiEdges3d, TheOctreeFindsEdgesOutsideATightRoot) {
  // Sites on the root's faces and corners: hull tetrahedra have their circumcentres far outside
  // (or on the boundary), where only the sites whose cells cross it decide them.
  for (const auto& sites : {lattice(5), test::coords(test::uniform<3>(2000, 7))}) {
    Vec<3> lo = sites[0], hi = sites[0];
    for (const Vec<3>& x : sites) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
    const Cube<3> tight{lo, (hi - lo).maxCoeff()};
    const VoronoiEdges3d mesh = voronoi_edges_3d(sites, with(Voronoi3dMethod::octree, tight));
    EXPECT_EQ(mesh.edges, test::cgal_delaunay_edges(sites));
    EXPECT_GT(mesh.shared_sites, 0u);
  }
}

TEST(VoronoiEdges3d, InputIndicesAndDuplicatesAsCgalSeesThem) {
  const PointSet<3> base = test::clustered<3>(3000, 11);
  const std::vector<Vec<3>> distinct = test::coords(base);
  // Every tenth site again, later in the input: its edges must name the first copy.
  std::vector<Vec<3>> sites = distinct;
  for (std::size_t i = 0; i < distinct.size(); i += 10) sites.push_back(distinct[i]);
  std::shuffle(sites.begin() + std::ptrdiff_t(distinct.size()), sites.end(), std::mt19937(3));
  for (const auto method : {Voronoi3dMethod::octree, Voronoi3dMethod::incremental}) {
    const VoronoiEdges3d mesh = voronoi_edges_3d(sites, with(method));
    EXPECT_EQ(mesh.site_count, distinct.size());
    EXPECT_EQ(mesh.duplicates, sites.size() - distinct.size());
    EXPECT_EQ(mesh.edges, test::cgal_delaunay_edges(distinct));
    for (const auto& t : mesh.tetrahedra) {
      for (const std::uint32_t v : t) ASSERT_LT(v, distinct.size());
      ASSERT_GT(orient(sites[t[0]], sites[t[1]], sites[t[2]], sites[t[3]]), 0);
    }
  }
}

TEST(VoronoiEdges3d, RefusesTooFewFlatOrOutsideSites) {
  const std::vector<Vec<3>> three = {Vec<3>(0, 0, 0), Vec<3>(1, 0, 0), Vec<3>(0, 1, 0),
                                     Vec<3>(0, 1, 0)};
  std::vector<Vec<3>> flat;
  flat.reserve(30);
  for (int k = 0; k < 30; ++k) flat.emplace_back(k % 6, k / 6, 2.0);
  const std::vector<Vec<3>> four = {Vec<3>(0, 0, 0), Vec<3>(1, 0, 0), Vec<3>(0, 1, 0),
                                    Vec<3>(0, 0, 1)};
  for (const auto method : {Voronoi3dMethod::octree, Voronoi3dMethod::incremental}) {
    EXPECT_THROW(voronoi_edges_3d(three, with(method)), InputError);
    EXPECT_THROW(voronoi_edges_3d(flat, with(method)), InputError);
    EXPECT_EQ(voronoi_edges_3d(four, with(method)).edges.size(), 6u);
    EXPECT_THROW(voronoi_edges_3d(four, with(method, Cube<3>{Vec<3>::Zero(), 0.5})), InputError);
    EXPECT_THROW(voronoi_edges_3d({}, with(method)), InputError);
  }
}

}  // namespace
}  // namespace cdf
