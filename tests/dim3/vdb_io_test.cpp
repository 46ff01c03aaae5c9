#include "dim3/vdb_io.h"

#include <gtest/gtest.h>
#include <openvdb/io/Stream.h>
#include <openvdb/openvdb.h>

#include <random>
#include <sstream>

#include "core/errors.h"
#include "core/predicates.h"
#include "core/refine.h"
#include "dim3/generators.h"

namespace cdf {
namespace {

double brute_distance(const PointSet<3>& points, const Vec<3>& x) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec<3>& p : points.coords()) best = std::min(best, dist2<3>(p, x));
  return std::sqrt(best);
}

TEST(VdbIo, ReadsBackAsTheExactDistanceInTheBand) {
  const PointSet<3> points = sphere_points(Vec<3>(0.5, 0.5, 0.5), 0.3, 500);
  const std::vector<double> levels = {0.05, 0.1};
  RefineOptions options;
  options.min_leaf = 0.02;
  const Field<3> field =
      refine_root_down(points, {Vec<3>(0, 0, 0), 1}, options, CrossesLevel(levels));
  std::stringstream file;
  const VdbSummary summary = write_vdb(field, {levels, 3}, file);
  ASSERT_GT(summary.active_voxels, 0u);

  openvdb::initialize();
  std::istream& in = file;
  openvdb::io::Stream stream(in);
  const auto grids = stream.getGrids();
  ASSERT_EQ(grids->size(), 1u);
  const auto grid = openvdb::gridPtrCast<openvdb::FloatGrid>((*grids)[0]);
  ASSERT_TRUE(grid);
  EXPECT_EQ(grid->getName(), "distance");
  EXPECT_EQ(std::size_t(grid->activeVoxelCount()), summary.active_voxels);
  EXPECT_DOUBLE_EQ(grid->voxelSize().x(), summary.voxel);
  const double reach = 3 * summary.voxel;
  auto in_band = [&](double d, double slack) {
    return std::any_of(levels.begin(), levels.end(),
                       [&](double l) { return std::abs(d - l) <= reach + slack; });
  };
  // Every active voxel holds the distance from its centre to the nearest point, in the band.
  std::size_t checked = 0;
  for (auto it = grid->cbeginValueOn(); it && checked < 3000; ++it, ++checked) {
    const openvdb::Vec3d w = grid->indexToWorld(it.getCoord());
    const double d = brute_distance(points, Vec<3>(w.x(), w.y(), w.z()));
    ASSERT_NEAR(*it, d, 1e-6 * (1 + d));
    ASSERT_TRUE(in_band(d, 1e-6));
  }
  // And every voxel of the root whose centre is in the band (clearly) is active.
  std::mt19937_64 rng(3);
  const auto cells = std::int32_t(std::lround(1 / summary.voxel));
  std::uniform_int_distribution<std::int32_t> coord(0, cells - 1);
  const auto accessor = grid->getConstAccessor();
  for (int k = 0; k < 20000; ++k) {
    const openvdb::Coord ijk(coord(rng), coord(rng), coord(rng));
    const openvdb::Vec3d w = grid->indexToWorld(ijk);
    const double d = brute_distance(points, Vec<3>(w.x(), w.y(), w.z()));
    if (in_band(d, -1e-6)) {
      ASSERT_TRUE(accessor.isValueOn(ijk)) << ijk;
    }
  }
}

// Voxels OpenVDB's transform refuses, and distances beyond its floats, are bad input: refused
// with nothing written, as the command line needs.
TEST(VdbIo, RefusesVoxelsAndDistancesOpenVdbCannotHold) {
  for (const double scale : {1e-6, 1e40}) {
    const PointSet<3> points = sphere_points(Vec<3>(0.5, 0.5, 0.5) * scale, 0.3 * scale, 50);
    const std::vector<double> levels = {0.1 * scale};
    RefineOptions options;
    options.min_leaf = 0.1 * scale;
    const Field<3> field =
        refine_root_down(points, {Vec<3>(0, 0, 0), scale}, options, CrossesLevel(levels));
    std::stringstream file;
    EXPECT_THROW(write_vdb(field, {levels, 3}, file), InputError) << scale;
    EXPECT_TRUE(file.str().empty());
  }
}

}  // namespace
}  // namespace cdf
