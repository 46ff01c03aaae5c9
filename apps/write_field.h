/// @file
/// Writing a field's outputs (leaves CSV, VTU, SVG) through one staged commit.
#pragma once

#include <string>

#include "core/field.h"

namespace cdf::app {

struct FieldOutputs {
  std::string leaves, vtu, svg;  ///< empty: not written
};

/// @throw InputError if a file cannot be written, or an SVG is asked for in 3D
template <int D>
void write_field(const Field<D>& field, const FieldOutputs& out);

}  // namespace cdf::app
