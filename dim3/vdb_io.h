/// @file
/// The octree field as an OpenVDB FloatGrid (`.vdb`, which Houdini, Blender and ParaView load):
/// the exact unsigned distance sampled at the centres of voxels the size of the finest leaf, in a
/// narrow band around the chosen levels. OpenVDB stays behind this interface, in one source file.
#pragma once

#include <cstddef>
#include <ostream>
#include <span>

#include "core/field.h"

namespace cdf {

struct VdbBand {
  std::span<const double> levels;  ///< distances (not squared); the band lies around each
  double half_width = 3;           ///< in voxels: |distance - level| <= half_width * voxel
};

struct VdbSummary {
  double voxel = 0;  ///< edge length: the side of the field's finest leaf
  std::size_t active_voxels = 0;
};

/// Writes one grid named "distance": voxel (i, j, k) centred at root_lo + (i + 1/2, j + 1/2,
/// k + 1/2) voxel, holding the exact distance from its centre to the nearest point, active in
/// the band; the background (inactive) value is the largest level plus the half-width.
/// @pre band.levels is not empty
VdbSummary write_vdb(const Field<3>& field, const VdbBand& band, std::ostream& out);

}  // namespace cdf
