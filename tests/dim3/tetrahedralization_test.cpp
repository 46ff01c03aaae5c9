// The exact 3D Delaunay tetrahedralisation against CGAL's: the same edges in general position
// and, both perturbing the in-sphere test alike, on co-spherical lattices and nearly degenerate
// inputs too, whatever the insertion order; there also by the properties any valid one has:
// positive tetrahedra filling the hull, and empty circumspheres.
#include "dim3/tetrahedralization.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numeric>
#include <random>

#include "core/robust_predicates.h"
#include "dim3/generators.h"
#include "tests/dim3/cgal_delaunay.h"
#include "tests/point_sets.h"

namespace cdf {
namespace {

std::vector<std::uint32_t> identity(std::size_t n) {
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  return order;
}

/// Every tetrahedron positive with no site strictly inside its sphere, and their volumes add up
/// to `hull_volume`: a Delaunay tetrahedralisation.
void expect_delaunay(std::span<const Vec<3>> sites, const Tetrahedralization& t,
                     double hull_volume) {
  double volume = 0;
  for (const auto& v : t.tetrahedra) {
    const std::array<Vec<3>, 4> s{sites[v[0]], sites[v[1]], sites[v[2]], sites[v[3]]};
    ASSERT_EQ(orientation<3>(s), 1);
    volume += std::abs((s[0] - s[3]).dot((s[1] - s[3]).cross(s[2] - s[3]))) / 6;
    for (const Vec<3>& x : sites) ASSERT_LE(lifted_sign<3>(s, x), 0);
  }
  EXPECT_NEAR(volume, hull_volume, 1e-9 * hull_volume);
}

TEST(Tetrahedralization, SameEdgesAsCgalInGeneralPosition) {
  const std::vector<std::pair<std::string, PointSet<3>>> inputs = {
      {"uniform 5", test::uniform<3>(5, 1)},
      {"uniform 200", test::uniform<3>(200, 2)},
      {"uniform 5000", test::uniform<3>(5000, 3)},
      {"clustered 5000", test::clustered<3>(5000, 4)},
      {"sphere 2000", test::on_sphere<3>(2000, 5)},
      {"fibonacci sphere", sphere_points(Vec<3>::Constant(0.5), 0.4, 3000)}};
  for (const auto& [name, points] : inputs) {
    SCOPED_TRACE(name);
    const std::vector<Vec<3>> sites = test::coords(points);
    std::vector<std::uint32_t> order = identity(sites.size());
    std::shuffle(order.begin(), order.end(), std::mt19937(7));
    const auto t = delaunay_tetrahedralization(sites, order);
    ASSERT_TRUE(t);
    EXPECT_EQ(t->edges, test::cgal_delaunay_edges(sites));
  }
}

/// The tetrahedra, each as a sorted quadruple, sorted: equal for equal tetrahedralisations.
std::vector<std::array<std::uint32_t, 4>> canonical(const Tetrahedralization& t) {
  std::vector<std::array<std::uint32_t, 4>> out = t.tetrahedra;
  for (auto& v : out) std::sort(v.begin(), v.end());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Tetrahedralization, CoSphericalLatticesGetCgalsWhateverTheOrder) {
  for (const int n : {2, 3, 6}) {
    std::vector<Vec<3>> sites;
    for (int x = 0; x < n; ++x)
      for (int y = 0; y < n; ++y)
        for (int z = 0; z < n; ++z) sites.emplace_back(x, y, z);
    const auto first = delaunay_tetrahedralization(sites, identity(sites.size()));
    ASSERT_TRUE(first);
    EXPECT_EQ(first->edges, test::cgal_delaunay_edges(sites));
    for (const unsigned seed : {1u, 2u, 3u}) {
      std::vector<std::uint32_t> order = identity(sites.size());
      std::shuffle(order.begin(), order.end(), std::mt19937(seed));
      const auto t = delaunay_tetrahedralization(sites, order);
      ASSERT_TRUE(t);
      EXPECT_EQ(canonical(*t), canonical(*first));
      expect_delaunay(sites, *t, std::pow(n - 1, 3));
      // Every lattice edge of unit length is a Delaunay edge of any valid tetrahedralisation.
      std::size_t unit = 0;
      for (const auto& [a, b] : t->edges) unit += (sites[a] - sites[b]).squaredNorm() == 1;
      EXPECT_EQ(unit, std::size_t(3 * n * n * (n - 1)));
    }
  }
}

TEST(Tetrahedralization, CoSphericalAndCoplanarNeighbours) {
  // The 8 corners of a cube and its centre, then points on the cube's faces (co-planar with
  // hull faces, on circumcircles) and on its edges.
  std::vector<Vec<3>> sites;
  sites.reserve(14);
  for (int k = 0; k < 8; ++k) sites.emplace_back(k & 1, (k >> 1) & 1, (k >> 2) & 1);
  sites.emplace_back(0.5, 0.5, 0.5);
  sites.emplace_back(0.5, 0.5, 0);
  sites.emplace_back(0.5, 0, 0);
  sites.emplace_back(1, 0.25, 0.75);
  sites.emplace_back(2, 0, 0);  // on the line of a hull edge, outside it
  sites.emplace_back(0, 2, 0);
  const auto edges = test::cgal_delaunay_edges(sites);
  for (unsigned seed = 0; seed < 20; ++seed) {
    std::vector<std::uint32_t> order = identity(sites.size());
    std::shuffle(order.begin(), order.end(), std::mt19937(seed));
    const auto t = delaunay_tetrahedralization(sites, order);
    ASSERT_TRUE(t);
    EXPECT_EQ(t->edges, edges);
    // The hull: the unit cube and a pyramid of volume 1/3 over each face the outer two see.
    expect_delaunay(sites, *t, 1 + 2.0 / 3);
  }
}

/// The volume of the convex hull of a point set whose hull is the box [lo, hi].
double box_volume(std::span<const Vec<3>> sites) {
  Vec<3> lo = sites[0], hi = sites[0];
  for (const Vec<3>& x : sites) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  return (hi - lo).prod();
}

TEST(Tetrahedralization, NearlyDegenerateInputsGetAValidOne) {
  std::mt19937_64 rng(9);
  // A lattice with some points one ulp off (nearly co-spherical and co-planar everywhere),
  // sites on three planes through the cube (co-planar subsets) and its corners, and a lattice
  // far from the origin.
  std::vector<Vec<3>> jittered, planes, far;
  for (int x = 0; x < 5; ++x) {
    for (int y = 0; y < 5; ++y) {
      for (int z = 0; z < 5; ++z) {
        Vec<3> p(x, y, z);
        if (rng() % 3 == 0) {
          const int axis = int(rng() % 3);
          p[axis] = std::nextafter(p[axis], rng() % 2 ? 10.0 : -10.0);
        }
        jittered.push_back(p);
        // Steps of 2^-10 at 1e9 are exact: an exactly co-spherical lattice at a large offset.
        far.push_back(Vec<3>(1e9, -1e9, 3e9) + Vec<3>(x, y, z) / 1024);
      }
    }
  }
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 600; ++k) {
    const double a = u(rng), b = u(rng);
    planes.push_back(k % 3 == 0 ? Vec<3>(0.5, a, b)
                                : (k % 3 == 1 ? Vec<3>(a, 0.5, b) : Vec<3>(a, b, 0.5)));
  }
  for (int k = 0; k < 8; ++k) planes.emplace_back(k & 1, (k >> 1) & 1, (k >> 2) & 1);
  for (const auto* sites : {&jittered, &planes, &far}) {
    std::vector<std::uint32_t> order = identity(sites->size());
    std::shuffle(order.begin(), order.end(), rng);
    const auto t = delaunay_tetrahedralization(*sites, order);
    ASSERT_TRUE(t);
    EXPECT_EQ(t->edges, test::cgal_delaunay_edges(*sites));
    // The jittered lattice's hull is within ulps of the 4-cube: the volume check is loose there.
    expect_delaunay(*sites, *t, box_volume(*sites));
  }
}

TEST(Tetrahedralization, CoplanarSitesHaveNone) {
  std::vector<Vec<3>> sites;
  sites.reserve(20);
  for (int k = 0; k < 20; ++k) {
    const int column = k % 5, row = k / 5;
    sites.emplace_back(column, row, 0.25 * column + 0.5 * row);
  }
  EXPECT_FALSE(delaunay_tetrahedralization(sites, identity(sites.size())));
  const std::vector<Vec<3>> line = {Vec<3>(0, 0, 0), Vec<3>(1, 1, 1), Vec<3>(2, 2, 2),
                                    Vec<3>(0, 0, 1)};
  EXPECT_FALSE(delaunay_tetrahedralization(line, identity(4)));
}

}  // namespace
}  // namespace cdf
