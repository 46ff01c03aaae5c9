#include "algorithms/surface_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "algorithms/cases.h"
#include "core/errors.h"
#include "core/random_points.h"
#include "core/robust_predicates.h"
#include "dim2/generators.h"
#include "dim2/image_surface.h"
#include "dim2/mesh_quality.h"
#include "tests/dim2/mesh_oracle.h"

namespace cdf {
namespace {

/// Distance from x to the nearest surface point, by brute force.
double surface_distance(const PointSet<2>& points, const Vec<2>& x) {
  double best = HUGE_VAL;
  for (const Vec<2>& p : points.coords()) best = std::min(best, (p - x).squaredNorm());
  return std::sqrt(best);
}

/// The properties every surface mesh must have, whatever its input.
void expect_sound(const SurfaceMesh& r, double min_leaf) {
  test::expect_valid_subdivision(r.mesh);
  // A node of level k sits in a leaf holding d_k, at most min_leaf wide: within a diagonal.
  const double diagonal = std::sqrt(2.0) * min_leaf;
  std::size_t far = 0;
  for (std::size_t n = 0; n < r.mesh.nodes.size(); ++n) {
    const int k = r.mesh.levels[n];
    if (k == merged_level) continue;
    ASSERT_GE(k, 0);
    ASSERT_LT(k, static_cast<int>(r.levels.size()));
    if (std::abs(surface_distance(*r.points, r.mesh.nodes[n]) - r.levels[k]) > diagonal) ++far;
  }
  EXPECT_EQ(far, 0u) << "nodes farther than a leaf diagonal from their level";
  // No polygon has a corner only a rounding wide, nor an area doubles cannot tell from zero.
  std::size_t slivers = 0, flat = 0;
  for (std::size_t p = 0; p < r.mesh.polygon_count(); ++p) {
    const std::uint32_t b = r.mesh.polygon_begin[p], n = r.mesh.polygon_begin[p + 1] - b;
    for (std::uint32_t i = 0; i < n; ++i) {
      const Vec<2>& u = r.mesh.nodes[r.mesh.polygon_nodes[b + (i + n - 1) % n]];
      const Vec<2>& v = r.mesh.nodes[r.mesh.polygon_nodes[b + i]];
      const Vec<2>& w = r.mesh.nodes[r.mesh.polygon_nodes[b + (i + 1) % n]];
      const Vec<2> back = u - v, ahead = w - v;
      const double cross = ahead.x() * back.y() - ahead.y() * back.x();
      slivers += ahead.dot(back) > 0 && orient(v, w, u) > 0 &&
                 std::abs(cross) <= 1e-9 * ahead.norm() * back.norm();
    }
    flat += !(polygon_area(r.mesh, p) > 0);
  }
  EXPECT_EQ(slivers, 0u) << "polygon corners narrower than 1e-9 radians";
  EXPECT_EQ(flat, 0u) << "polygons of no area in double precision";
  // The correspondence kinds partition the correspondence edges.
  const CorrespondenceKinds kinds = classify_correspondences(r.mesh);
  std::size_t correspondences = 0;
  for (const MeshEdge& e : r.mesh.edges) correspondences += e.kind == EdgeKind::correspondence;
  EXPECT_EQ(kinds.one_to_one + kinds.shock + kinds.fan + kinds.to_merged, correspondences);
  EXPECT_GT(r.mesh.polygon_count(), 0u);
}

class EveryCase : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryCase, IsAValidSubdivisionWithNodesOnTheirLevels) {
  const SurfaceCase c = surface_case(GetParam());
  const SurfaceMesh r = mesh_surface(c.surface, c.job);
  expect_sound(r, c.job.min_leaf);
  // Every level that fits in the root gets nodes.
  std::vector<int> per_level(r.levels.size(), 0);
  for (const int k : r.mesh.levels)
    if (k >= 0) ++per_level[k];
  EXPECT_GT(per_level[0], 0);
  EXPECT_GT(per_level[1], 0);
}

INSTANTIATE_TEST_SUITE_P(Thesis, EveryCase,
                         ::testing::Values("circle", "sine", "sine-coarse-subsampling",
                                           "sine-fine-leaf", "sine-levels", "rectangle-diamond",
                                           "donut", "branch", "naca0012", "viscous-line",
                                           "viscous-sine"),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

TEST(SurfaceMesh, ImageCasesHaveTheThesisSurfacePointCountsWithinAFifth) {
  for (const auto& [name, thesis] : std::vector<std::pair<std::string, double>>{
           {"rectangle-diamond", 1236}, {"donut", 1896}, {"branch", 1839}}) {
    const SurfaceCase c = surface_case(name);
    EXPECT_NEAR(double(c.surface.points.size()), thesis, 0.2 * thesis) << name;
  }
}

TEST(SurfaceMesh, JitteredCasesWithShiftedLevelsStayValid) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (const char* name : {"circle", "sine", "sine-levels", "viscous-line"}) {
    for (int trial = 0; trial < 2; ++trial) {
      SurfaceCase c = surface_case(name);
      const double jitter = 0.1 * c.job.min_leaf;
      std::vector<Vec<2>> moved;
      for (const Vec<2>& p : c.surface.points.coords())
        moved.push_back(p + jitter * Vec<2>(unit(rng), unit(rng)));
      c.surface.points = PointSet<2>(std::move(moved));
      const double shift = 1 + 0.1 * unit(rng);
      for (double& d : c.job.levels) d *= shift;
      const SurfaceMesh r = mesh_surface(c.surface, c.job);
      SCOPED_TRACE(std::string(name) + " trial " + std::to_string(trial));
      expect_sound(r, c.job.min_leaf);
    }
  }
}

TEST(SurfaceMesh, RandomPointCloudsWithEveryMergeKindStayValid) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    Surface s{uniform_points<2>(60 + 40 * seed, seed), {}};
    SurfaceJob job;
    job.levels = {0, 0.02, 0.05, 0.1};
    job.min_leaf = 0.02;
    job.subsamples = 1 + int(seed % 4);
    job.merge = {seed % 2 == 0, seed % 3 != 0};
    job.collapse = seed == 5 ? 0.004 : 0;
    const SurfaceMesh r = mesh_surface(s, job);
    SCOPED_TRACE("seed " + std::to_string(seed));
    expect_sound(r, job.min_leaf);
  }
}

/// Random points of several objects with every merge kind: merged nodes land on sub-box
/// midpoints that level nodes of the same or a neighbouring leaf also reach. Computed apart,
/// the two were an ulp apart and bounded polygons with corners of 1e-14 radians (22 here).
TEST(SurfaceMesh, MergedAndLevelNodesThatCoincideLeaveNoSlivers) {
  const PointSet<2> random = uniform_points<2>(300, 7);
  std::vector<std::uint32_t> objects;
  for (std::uint32_t p = 0; p < random.size(); ++p) objects.push_back(p % 5);
  const std::vector<Vec<2>> coords(random.coords().begin(), random.coords().end());
  SurfaceJob job;
  job.levels = {0, 0.02, 0.04, 0.08};
  job.min_leaf = 0.01;
  job.merge = {true, true};
  const SurfaceMesh r = mesh_surface({PointSet<2>(coords, objects), {}}, job);
  expect_sound(r, job.min_leaf);
}

TEST(SurfaceMesh, ObjectsOfAPointCloudAreItsSurfaceComponents) {
  // Two circles far apart, no object column: merging between needs the two objects.
  const PointSet<2> left = circle_points(Vec<2>(0, 0), 1, 60);
  const PointSet<2> right = circle_points(Vec<2>(5, 0), 1, 60);
  std::vector<Vec<2>> pts(left.coords().begin(), left.coords().end());
  pts.insert(pts.end(), right.coords().begin(), right.coords().end());
  SurfaceJob job;
  job.levels = {0, 0.5, 1, 2, 3};
  job.min_leaf = 0.2;
  job.merge.between = true;
  const SurfaceMesh r = mesh_surface({PointSet<2>(pts), {}}, job);
  EXPECT_EQ(r.points->object(PointId{0}), r.points->object(PointId{59}));
  EXPECT_NE(r.points->object(PointId{0}), r.points->object(PointId{60}));
  std::size_t merged = 0;
  for (const int k : r.mesh.levels) merged += k == merged_level;
  EXPECT_GT(merged, 0u) << "no merged nodes between the circles";
  for (std::size_t n = 0; n < r.mesh.nodes.size(); ++n) {
    if (r.mesh.levels[n] == merged_level) {
      EXPECT_NEAR(r.mesh.nodes[n].x(), 2.5, 0.3);
    }
  }
  expect_sound(r, job.min_leaf);
}

TEST(SurfaceMesh, InteriorMaximumOfACircleIsAtItsCentre) {
  SurfaceJob job;
  job.levels = {0, 0.3, 0.6, 1.2};
  job.min_leaf = 0.1;
  job.merge.interior = true;
  const SurfaceMesh r = mesh_surface({circle_points(Vec<2>(4, 4), 1, 80), {}}, job);
  std::size_t found = 0;
  for (std::size_t n = 0; n < r.mesh.nodes.size(); ++n) {
    if (r.mesh.levels[n] != merged_level) continue;
    ++found;
    EXPECT_LT((r.mesh.nodes[n] - Vec<2>(4, 4)).norm(), 0.2);
  }
  EXPECT_GT(found, 0u);
}

TEST(SurfaceMesh, AFarLevelOverASmallSurfaceIsMeshedAsFans) {
  // Every outer node corresponds to one of few surface nodes: long fans that crowd the crossing
  // test's grid, which the sweep decides instead.
  SurfaceJob job;
  job.levels = {0, 10};
  job.min_leaf = 0.025;
  const SurfaceMesh r = mesh_surface({circle_points(Vec<2>(0, 0), 1, 60), {}}, job);
  expect_sound(r, job.min_leaf);
  EXPECT_EQ(r.mesh.repairs.crossing, 0u);
  EXPECT_GT(classify_correspondences(r.mesh).fan, 1200u);
}

TEST(SurfaceMesh, SegmentsDefineTheSurfaceEdges) {
  // The airfoil from segments: its surface edges join surface nodes a few leaves apart.
  const SurfaceCase c = surface_case("naca0012");
  const SurfaceMesh r = mesh_surface(c.surface, c.job);
  std::size_t surface_edges = 0;
  for (const MeshEdge& e : r.mesh.edges) {
    if (e.kind != EdgeKind::surface) continue;
    ++surface_edges;
    EXPECT_EQ(r.mesh.levels[e.a], 0);
    EXPECT_EQ(r.mesh.levels[e.b], 0);
    // Consecutive surface nodes are a few leaves apart at most.
    EXPECT_LT((r.mesh.nodes[e.a] - r.mesh.nodes[e.b]).norm(), 4 * c.job.min_leaf);
  }
  EXPECT_GT(surface_edges, 100u);
}

TEST(SurfaceMesh, CorrespondencesAreClassifiedByTheirEndsDegrees) {
  // Level 0: a, b, c, d; level 1: e, f, g, h; merged: m.
  //   a-e, a-f: a fan (1-2); b-g, c-g: a shock (2-1); d-h: 1-1; m-e: to a merged node.
  PolygonMesh mesh;
  mesh.levels = {0, 0, 0, 0, 1, 1, 1, 1, merged_level};
  mesh.nodes.assign(mesh.levels.size(), Vec<2>::Zero());
  constexpr EdgeKind c = EdgeKind::correspondence;
  mesh.edges = {{0, 4, c},
                {0, 5, c},
                {1, 6, c},
                {2, 6, c},
                {3, 7, c},
                {4, 8, c},
                {4, 5, EdgeKind::contour},
                {0, 1, EdgeKind::surface}};
  const CorrespondenceKinds kinds = classify_correspondences(mesh);
  EXPECT_EQ(kinds.fan, 2u);
  EXPECT_EQ(kinds.shock, 2u);
  EXPECT_EQ(kinds.one_to_one, 1u);
  EXPECT_EQ(kinds.to_merged, 1u);
}

/// A thick checkerboard makes hundreds of nested components, most walled in by others: every
/// one is joined (none removed), and the mesh is sound. Joining used to test every pair of
/// island and ring nodes, and a 64 x 64 board took 15 s.
TEST(SurfaceMesh, ACheckerboardImageKeepsEveryComponent) {
  GrayImage board;
  board.width = board.height = 24;
  for (int row = 0; row < board.height; ++row)
    for (int column = 0; column < board.width; ++column)
      board.gray.push_back((row + column) % 2 ? 255 : 0);
  SurfaceJob job;
  job.levels = {1, 2, 3};
  job.min_leaf = 0.5;
  const SurfaceMesh r = mesh_surface(image_surface(board, {127, true}, "board"), job);
  expect_sound(r, job.min_leaf);
  EXPECT_GT(r.mesh.repairs.hole, 100u);
  EXPECT_EQ(r.mesh.repairs.island, 0u);
  EXPECT_EQ(r.mesh.repairs.isolated, 0u);
}

/// Random pixels: contours of neighbouring specks cross, and the repair removes dozens of
/// bridges and pinches, pass after pass, before components are joined. Those passes used to
/// count against the joining passes, so every nested component was removed untried.
TEST(SurfaceMesh, ANoiseImageKeepsEveryComponent) {
  GrayImage noise;
  noise.width = noise.height = 48;
  std::minstd_rand rng(1);
  for (int i = 0; i < noise.width * noise.height; ++i)
    noise.gray.push_back((rng() >> 16) & 1 ? 255 : 0);
  SurfaceJob job;
  job.levels = {1, 2, 4};
  job.min_leaf = 0.5;
  const SurfaceMesh r = mesh_surface(image_surface(noise, {127, false}, "noise"), job);
  expect_sound(r, job.min_leaf);
  EXPECT_GT(r.mesh.repairs.bridge + r.mesh.repairs.pinch, 16u);
  EXPECT_GT(r.mesh.repairs.hole, 0u);
  EXPECT_EQ(r.mesh.repairs.island, 0u);
}

TEST(SurfaceMesh, BadInputIsRefused) {
  SurfaceJob job;
  job.levels = {0, 1, 2};
  job.min_leaf = 0.1;
  EXPECT_THROW(mesh_surface({}, job), InputError);
  const Surface s{circle_points(Vec<2>(0, 0), 1, 20), {}};
  job.levels = {0, 2, 1};
  EXPECT_THROW(mesh_surface(s, job), InputError);
  job.levels = {0, -1};
  EXPECT_THROW(mesh_surface(s, job), InputError);
  job.levels = {0, NAN};
  EXPECT_THROW(mesh_surface(s, job), InputError);
  job.levels = {0, 1};
  job.min_leaf = 0;
  EXPECT_THROW(mesh_surface(s, job), InputError);
  job.min_leaf = 0.1;
  job.root = Cube<2>{Vec<2>(0, 0), 2};  // the circle of radius 1 about the origin sticks out
  EXPECT_THROW(mesh_surface(s, job), InputError);
  job.root.reset();
  job.min_leaf = 1e-6;
  job.max_leaves = 1000;
  EXPECT_THROW(mesh_surface(s, job), LimitError);
}

}  // namespace
}  // namespace cdf
