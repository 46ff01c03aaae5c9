/// @file
/// Writing a field's outputs (leaves CSV, VTU, SVG) through one staged commit.
#pragma once

#include <string>
#include <vector>

#include "core/field.h"

namespace cdf::app {

struct FieldOutputs {
  std::string leaves, vtu, svg, vdb;  ///< empty: not written
  std::vector<double> vdb_levels;     ///< the .vdb's band lies around these distances
  double vdb_half_width = 3;          ///< in voxels
};

/// @throw InputError if a file cannot be written, an SVG is asked for in 3D or a VDB in 2D
template <int D>
void write_field(const Field<D>& field, const FieldOutputs& out);

}  // namespace cdf::app
