#include "bench/baselines/openvdb_band.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/ParticlesToLevelSet.h>
#include <openvdb/tools/Prune.h>
#include <tbb/global_control.h>

namespace cdf::bench {
namespace {

/// The particle list interface ParticlesToLevelSet reads: its names are OpenVDB's.
// NOLINTBEGIN(readability-identifier-naming)
struct Particles {
  const std::vector<Vec<3>>& points;
  using PosType = openvdb::Vec3R;
  std::size_t size() const { return points.size(); }
  void getPos(std::size_t n, openvdb::Vec3R& p) const {
    p = openvdb::Vec3R(points[n][0], points[n][1], points[n][2]);
  }
  void getPosRad(std::size_t n, openvdb::Vec3R& p, openvdb::Real& r) const {
    getPos(n, p);
    r = 0;
  }
};
// NOLINTEND(readability-identifier-naming)

}  // namespace

struct OpenVdbBand::Impl {
  openvdb::FloatGrid::Ptr grid;
};

OpenVdbBand::OpenVdbBand(const std::vector<Vec<3>>& points, double voxel, double half_width_voxels,
                         int threads, bool slab)
    : impl_(std::make_unique<Impl>()) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  openvdb::initialize();
  impl_->grid = openvdb::createLevelSet<openvdb::FloatGrid>(voxel, half_width_voxels);
  openvdb::tools::ParticlesToLevelSet<openvdb::FloatGrid> raster(*impl_->grid);
  raster.setRmin(0);  // otherwise particles under 1.5 voxels are silently dropped
  raster.rasterizeSpheres(Particles{points}, 0.0);
  raster.finalize();
  if (slab) {
    for (auto it = impl_->grid->tree().beginValueOn(); it; ++it)
      if (it.getCoord().z() != 0) it.setValueOff();
    openvdb::tools::pruneInactive(impl_->grid->tree());
  }
}

OpenVdbBand::~OpenVdbBand() = default;

std::size_t OpenVdbBand::bytes() const {
  return impl_->grid->memUsage();
}
std::size_t OpenVdbBand::active_voxels() const {
  return impl_->grid->activeVoxelCount();
}

double OpenVdbBand::sample(const Vec<3>& x) const {
  const openvdb::tools::GridSampler<openvdb::FloatGrid, openvdb::tools::BoxSampler> s(*impl_->grid);
  return s.wsSample(openvdb::Vec3R(x[0], x[1], x[2]));
}

}  // namespace cdf::bench
