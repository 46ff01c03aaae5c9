/// @file
/// The crossing-free subset the planar repair keeps: each segment, in priority order, unless it
/// conflicts with one kept before it.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "dim2/segment_conflict.h"

namespace cdf {

/// How keep_crossing_free finds the segments a segment conflicts with.
enum class CrossingSearch {
  automatic,  ///< by_grid, unless its cells would hold too many pairs
  by_grid,    ///< a uniform grid of the kept segments
  by_sweep,   ///< a sweep first finds the segments in any conflict; the grid decides only those
};

/// Whether each segment of `by_priority` is kept: unless it conflicts with a kept one before it.
/// Every search gives the same answer. A grid tests a segment against the kept ones in the cells
/// it passes, which adds up to the density of segments along it: where long segments crowd
/// (fans of correspondences to a far level), the sweep's order along the line is cheaper.
std::vector<char> keep_crossing_free(std::span<const Segment> by_priority,
                                     CrossingSearch search = CrossingSearch::automatic);

/// Whether each segment conflicts with any other: a sweep that drops one segment of every pair
/// it finds (so that no two it keeps cross behind it), then the kept ones not yet in a conflict
/// against the dropped, by sweeps over both while the dropped are many and a grid for the rest.
std::vector<char> conflicting_segments(std::span<const Segment> segments);

}  // namespace cdf
