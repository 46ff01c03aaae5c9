/// @file
/// Ghost points that keep Delaunay edges from crossing holes (thesis 4.2.1-4.2.3): sites placed
/// just inside each hole, so that two sites on either side of it are no longer natural
/// neighbours, while the boundary segments themselves stay Delaunay edges.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/types.h"

namespace cdf {

/// Oriented boundary segments between sites: the domain lies to the left of a -> b.
using BoundarySegment = std::array<std::uint32_t, 2>;

/// One ghost per segment, on the hole side of its midpoint along the normal, at the apex of the
/// equilateral triangle over it: outside the segment's diametral circle, so the segment stays
/// Delaunay wherever the domain's own sites allow it. None where the boundary across the hole
/// is nearer than twice that depth: there the hole is thin, its far side's sites block edges
/// across it, and a ghost could only sit inside the segments' circles (the thesis offsets the
/// vertices "to lie just in the hole", which at corners and at a trailing edge does that).
std::vector<Vec<2>> ghost_points(std::span<const Vec<2>> sites,
                                 std::span<const BoundarySegment> segments);

/// Whether two segments cross, overlap or touch other than at a shared end: holes that overlap.
/// @return the first such pair found, or {-1, -1}
std::array<long, 2> first_conflicting_segments(std::span<const Vec<2>> sites,
                                               std::span<const BoundarySegment> segments);

}  // namespace cdf
