// The 3D field at scale (sphere, torus, two nested shells) against brute force, and the offset
// surfaces built on it: nodes within a leaf diagonal of their level, exact wall distances, joins
// across faces on one level, and each offset of a closed surface one connected sheet per side.
#include "dim3/offset_surfaces.h"

#include <gtest/gtest.h>

#include "core/disjoint_sets.h"
#include "core/errors.h"
#include "core/predicates.h"
#include "core/refine.h"
#include "core/surface_out.h"
#include "dim3/generators.h"
#include "tests/core/field_invariants.h"
#include "tests/scale.h"

namespace cdf {
namespace {

PointSet<3> nested_shells(int n) {
  const PointSet<3> outer = sphere_points(Vec<3>::Constant(0.5), 0.4, n - n / 4);
  const PointSet<3> inner = sphere_points(Vec<3>::Constant(0.5), 0.2, n / 4);
  std::vector<Vec<3>> pts(outer.coords().begin(), outer.coords().end());
  pts.insert(pts.end(), inner.coords().begin(), inner.coords().end());
  std::vector<std::uint32_t> objects(outer.size(), 0);
  objects.resize(pts.size(), 1);
  return PointSet<3>(std::move(pts), std::move(objects));
}

struct Shape {
  std::string name;
  PointSet<3> points;
};

std::vector<Shape> shapes(int n) {
  return {{"sphere", sphere_points(Vec<3>::Constant(0.5), 0.4, n)},
          {"torus", torus_points(Vec<3>::Constant(0.5), 0.25, 0.1, n)},
          {"nested shells", nested_shells(n)}};
}

Field<3> level_field(const PointSet<3>& points, double min_leaf) {
  RefineOptions o;
  o.min_leaf = min_leaf;
  o.subsamples = 3;
  return refine_root_down(points, {Vec<3>::Zero(), 1}, o,
                          CrossesLevel(std::vector<double>{0, 0.02, 0.1}));
}

TEST(Field3d, InvariantsHoldAtScaleOnSurfaces) {
  for (const Shape& s : shapes(test::at_scale(20000))) {
    SCOPED_TRACE(s.name);
    const Field<3> field = level_field(s.points, 1.0 / 64);
    EXPECT_GT(field.tree().leaf_count(), 40000u);
    test::expect_field_invariants(field, 12, 5);
  }
}

TEST(Field3d, SurfaceOutEqualsRootDownOnSurfaces) {
  for (const Shape& s : shapes(2000)) {
    SCOPED_TRACE(s.name);
    const Field<3> down = level_field(s.points, 1.0 / 32);
    test::expect_same_field(compute_surface_out(s.points, Tree<3>(down.tree()), down.subsamples()),
                            down);
  }
}

/// Connected sheets of each level's joins.
std::vector<int> sheets_per_level(const OffsetSurfaces& s) {
  DisjointSets sets(s.nodes.size());
  for (const auto& [a, b] : s.edges) sets.join_under(a, b);
  std::vector<int> count(s.levels.size(), 0);
  for (std::uint32_t n = 0; n < s.nodes.size(); ++n)
    if (sets.find(n) == n) ++count[std::size_t(s.level[n])];
  return count;
}

TEST(OffsetSurfaces, NodesLieOnTheirLevelsAndEachSideIsOneSheet) {
  OffsetSurfaceJob job;
  job.levels = {0.05, 0.15, 0.45};
  job.min_leaf = 1.0 / 64;
  job.subsamples = 3;
  job.root = Cube<3>{Vec<3>::Constant(-0.5), 2};
  const struct {
    Shape shape;
    std::vector<int> sheets;  // per offset level: inside and outside, or outside only
  } cases[] = {
      {{"sphere", sphere_points(Vec<3>::Constant(0.5), 0.4, test::at_scale(6000))}, {2, 2, 1}},
      {{"torus", torus_points(Vec<3>::Constant(0.5), 0.25, 0.1, test::at_scale(6000))}, {2, 1, 1}}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.shape.name);
    const OffsetSurfaces s = offset_surfaces(c.shape.points, job);
    const Tree<3>& tree = s.field.tree();
    ASSERT_EQ(s.nodes.size(), s.level.size());
    ASSERT_EQ(s.nodes.size(), s.wall_distance.size());
    for (std::size_t n = 0; n < s.nodes.size(); n += 5) {
      double best = std::numeric_limits<double>::infinity();
      for (const Vec<3>& p : s.points->coords())
        best = std::min(best, (p - s.nodes[n]).squaredNorm());
      ASSERT_EQ(s.wall_distance[n], std::sqrt(best));
      const double diagonal = tree.side(tree.node(tree.locate(s.nodes[n])).level) * std::sqrt(3);
      ASSERT_LE(std::abs(s.wall_distance[n] - s.levels[std::size_t(s.level[n])]), diagonal);
    }
    ASSERT_TRUE(std::is_sorted(s.edges.begin(), s.edges.end()));
    for (const auto& [a, b] : s.edges) {
      ASSERT_LT(a, b);
      ASSERT_EQ(s.level[a], s.level[b]);
      const Box<3> ba = tree.box(tree.locate(s.nodes[a])), bb = tree.box(tree.locate(s.nodes[b]));
      int touching = 0, overlapping = 0;
      for (int i = 0; i < 3; ++i) {
        touching += ba.hi[i] == bb.lo[i] || bb.hi[i] == ba.lo[i];
        overlapping += ba.lo[i] < bb.hi[i] && bb.lo[i] < ba.hi[i];
      }
      ASSERT_EQ(touching, 1) << "joined leaves share a face";
      ASSERT_EQ(overlapping, 2);
    }
    const std::vector<int> sheets = sheets_per_level(s);
    EXPECT_EQ(std::vector<int>(sheets.begin() + 1, sheets.end()), c.sheets);
  }
}

TEST(OffsetSurfaces, RefusesBadInput) {
  OffsetSurfaceJob job;
  job.levels = {0.1};
  job.min_leaf = 0.05;
  const PointSet<3> points = sphere_points(Vec<3>::Zero(), 1, 100);
  EXPECT_THROW(offset_surfaces(PointSet<3>(), job), InputError);
  job.root = Cube<3>{Vec<3>::Zero(), 1};
  EXPECT_THROW(offset_surfaces(points, job), InputError);
  job.root.reset();
  job.levels = {0.2, 0.1};
  EXPECT_THROW(offset_surfaces(points, job), InputError);
  job.levels = {0.1};
  job.min_leaf = 0;
  EXPECT_THROW(offset_surfaces(points, job), InputError);
  job.min_leaf = 1e-3;
  job.max_leaves = 1000;
  EXPECT_THROW(offset_surfaces(points, job), LimitError);
}

}  // namespace
}  // namespace cdf
