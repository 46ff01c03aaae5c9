/// @file
/// Tetrahedra over sites as a VTK XML unstructured grid (VTK_TETRA cells), for ParaView.
#pragma once

#include <array>
#include <cstdint>
#include <ostream>
#include <span>

#include "core/types.h"

namespace cdf {

/// Every site is a point (duplicates stay, unused); each tetrahedron, positively oriented in the
/// sense of orientation<3>, a cell of positive volume in VTK's sense.
void write_tetrahedra_vtu(std::span<const Vec<3>> sites,
                          std::span<const std::array<std::uint32_t, 4>> tetrahedra,
                          std::ostream& out);

}  // namespace cdf
