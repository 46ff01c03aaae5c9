#include "dim3/vdb_io.h"

#include <openvdb/io/Stream.h>
#include <openvdb/openvdb.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <string>

#include "core/errors.h"
#include "core/text_fields.h"

namespace cdf {

VdbSummary write_vdb(const Field<3>& field, const VdbBand& band, std::ostream& out) {
  assert(!band.levels.empty());
  openvdb::initialize();
  const Tree<3>& tree = field.tree();
  const auto leaves = tree.leaves();
  int finest = 0;
  for (const NodeId leaf : leaves) finest = std::max<int>(finest, tree.node(leaf).level);
  const double voxel = tree.side(finest);
  const double reach = band.half_width * voxel;
  const double top = *std::max_element(band.levels.begin(), band.levels.end());
  // OpenVDB refuses a transform whose voxel volume is within its tolerance of zero, and the grid
  // holds floats: either is bad input, refused before anything is written.
  if (voxel * voxel * voxel < 3 * openvdb::math::Tolerance<double>::value())
    throw InputError("--out-vdb: the finest leaf, " + format_real(voxel, 3) +
                     ", is below the smallest voxel OpenVDB takes (about 1.5e-05): scale the "
                     "points up");
  if (!(top + reach <= std::numeric_limits<float>::max()))
    throw InputError("--out-vdb: distances up to " + format_real(top + reach, 3) +
                     " overflow the grid's floats: scale the points down");
  auto grid = openvdb::FloatGrid::create(float(top + reach));
  grid->setName("distance");
  openvdb::math::Transform::Ptr transform = openvdb::math::Transform::createLinearTransform(voxel);
  const Vec<3>& lo = tree.root_lo();
  transform->postTranslate(
      openvdb::Vec3d(lo.x() + voxel / 2, lo.y() + voxel / 2, lo.z() + voxel / 2));
  grid->setTransform(transform);
  auto accessor = grid->getAccessor();
  const PointSet<3>& points = field.points();
  auto near_a_level = [&](double lo_d, double hi_d) {
    return std::any_of(band.levels.begin(), band.levels.end(),
                       [&](double d) { return lo_d <= d + reach && d - reach <= hi_d; });
  };
  for (const NodeId leaf : leaves) {
    // The leaf holds distances in [sqrt(dmin2), sqrt(dmax2)]: most leaves are nowhere near.
    if (!near_a_level(std::sqrt(field.dmin2(leaf)), std::sqrt(field.dmax2(leaf)))) continue;
    const Node<3>& node = tree.node(leaf);
    const auto per_axis = static_cast<std::int32_t>(std::uint64_t{1} << (finest - node.level));
    const std::int64_t shift = Tree<3>::cells(finest);
    const auto candidates = field.candidates(leaf);
    const std::int64_t voxels = std::int64_t(per_axis) * per_axis * per_axis;
    for (std::int64_t v = 0; v < voxels; ++v) {
      const openvdb::Coord ijk(std::int32_t(node.anchor[0] / shift + v % per_axis),
                               std::int32_t(node.anchor[1] / shift + v / per_axis % per_axis),
                               std::int32_t(node.anchor[2] / shift + v / per_axis / per_axis));
      const Vec<3> centre = lo + voxel * Vec<3>(ijk.x() + 0.5, ijk.y() + 0.5, ijk.z() + 0.5);
      // The centre lies in the leaf, so its nearest point is among the leaf's candidates.
      double best = std::numeric_limits<double>::infinity();
      for (const PointId p : candidates) best = std::min(best, dist2<3>(points[p], centre));
      const double d = std::sqrt(best);
      if (near_a_level(d, d)) accessor.setValue(ijk, float(d));
    }
  }
  openvdb::GridPtrVec grids{grid};
  openvdb::io::Stream(out).write(grids);
  return {voxel, std::size_t(grid->activeVoxelCount())};
}

}  // namespace cdf
