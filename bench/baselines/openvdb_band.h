/// @file
/// (c) OpenVDB's narrow-band unsigned distance to points: tools::ParticlesToLevelSet with
/// radius 0 and setRmin(0), which stamps h |x - p| into every voxel within the half-width.
/// All OpenVDB code is behind this interface, in one translation unit (it compiles for minutes).
#pragma once

#include <memory>
#include <vector>

#include "core/types.h"

namespace cdf::bench {

class OpenVdbBand {
 public:
  /// Builds the band on `threads` TBB threads. Points of a 2D problem are given with z = 0 and
  /// `slab` set: every voxel off the z = 0 layer is then deactivated and pruned, the one-voxel
  /// slab that is OpenVDB's way to hold a 2D field.
  OpenVdbBand(const std::vector<Vec<3>>& points, double voxel, double half_width_voxels,
              int threads, bool slab);
  ~OpenVdbBand();
  OpenVdbBand(const OpenVdbBand&) = delete;
  OpenVdbBand& operator=(const OpenVdbBand&) = delete;

  std::size_t bytes() const;
  std::size_t active_voxels() const;
  /// Trilinear interpolation between voxel centres (bilinear within the slab).
  double sample(const Vec<3>& x) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cdf::bench
