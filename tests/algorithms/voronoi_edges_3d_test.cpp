// 3D Voronoi-dual edges end to end: input indices kept through the Morton order, duplicates
// mapped to their first index, against CGAL on the distinct sites; bad input refused.
#include "algorithms/voronoi_edges_3d.h"

#include <gtest/gtest.h>

#include <random>

#include "core/errors.h"
#include "tests/dim3/cgal_delaunay.h"
#include "tests/point_sets.h"

namespace cdf {
namespace {

TEST(VoronoiEdges3d, InputIndicesAndDuplicatesAsCgalSeesThem) {
  const PointSet<3> base = test::clustered<3>(3000, 11);
  std::vector<Vec<3>> distinct(base.coords().begin(), base.coords().end());
  // Every tenth site again, later in the input: its edges must name the first copy.
  std::vector<Vec<3>> sites = distinct;
  for (std::size_t i = 0; i < distinct.size(); i += 10) sites.push_back(distinct[i]);
  std::shuffle(sites.begin() + std::ptrdiff_t(distinct.size()), sites.end(), std::mt19937(3));
  const VoronoiEdges3d mesh = voronoi_edges_3d(sites);
  EXPECT_EQ(mesh.site_count, distinct.size());
  EXPECT_EQ(mesh.duplicates, sites.size() - distinct.size());
  EXPECT_EQ(mesh.edges, test::cgal_delaunay_edges(distinct));
  for (const auto& t : mesh.tetrahedra)
    for (const std::uint32_t v : t) ASSERT_LT(v, distinct.size());
}

TEST(VoronoiEdges3d, RefusesTooFewFlatOrOutsideSites) {
  const std::vector<Vec<3>> three = {Vec<3>(0, 0, 0), Vec<3>(1, 0, 0), Vec<3>(0, 1, 0),
                                     Vec<3>(0, 1, 0)};
  EXPECT_THROW(voronoi_edges_3d(three), InputError);
  std::vector<Vec<3>> flat;
  for (int k = 0; k < 30; ++k) flat.emplace_back(k % 6, k / 6, 2.0);
  EXPECT_THROW(voronoi_edges_3d(flat), InputError);
  const std::vector<Vec<3>> four = {Vec<3>(0, 0, 0), Vec<3>(1, 0, 0), Vec<3>(0, 1, 0),
                                    Vec<3>(0, 0, 1)};
  EXPECT_EQ(voronoi_edges_3d(four).edges.size(), 6u);
  EXPECT_THROW(voronoi_edges_3d(four, Cube<3>{Vec<3>::Zero(), 0.5}), InputError);
  EXPECT_THROW(voronoi_edges_3d({}), InputError);
}

}  // namespace
}  // namespace cdf
