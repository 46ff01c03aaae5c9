/// @file
/// Merged regions (thesis 3.4, step 4 of 4.1): where fronts collapse inside an object (local
/// maxima of the distance) and where the fronts of different objects meet.
#pragma once

#include "dim2/offset_contours.h"

namespace cdf {

struct MergeKinds {
  bool interior = false;  ///< leaves whose dmin2 is no smaller than any neighbour's
  bool between = false;   ///< leaves where the nearest points of different objects meet
};

/// Adds one node of level merged_level per merged leaf strictly off the surface and nearer than
/// the largest level, at the midpoint of the sub-box with the greatest minimum distance (for a
/// leaf between objects, among the sub-boxes whose corners have nearest points of different
/// objects, so the node lies on their bisector to a sub-box), and joins them by
/// 8-connectivity. The exact dmin2 decides the local maxima (thesis 3.4).
void contour_merged(const ContourSetting& s, MergeKinds kinds, MeshGraph& graph);

}  // namespace cdf
