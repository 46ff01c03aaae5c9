/// @file
/// Normal correspondences (thesis 3.5, steps 6 and 7 of 4.1): nodes on neighbouring levels
/// joined through the field's correspondences rather than through derivatives.
#pragma once

#include <cstddef>

#include "dim2/offset_contours.h"

namespace cdf {

struct CorrespondenceSearch {
  std::size_t vanishing = 0;  ///< nodes whose front found no node on the next level
  std::size_t unmatched = 0;  ///< nodes that found no node on the previous level
};

/// Joins every node of level k >= 1 to the nearest node of level k - 1 (thesis 4.1 step 6), found
/// by the flood fill of thesis 3.5.1: from the node's leaf through all-neighbours sharing one of
/// its correspondences (the narrowed candidates of NearestCandidates) whose bounds meet the band
/// between the two levels. A node of level k that no
/// node above chose is joined forward to its nearest node of level k + 1 by the same search (a
/// 2-1 shock there), or else to the nearest merged node before the next level; finding neither
/// is a vanishing front. A merged node is joined backward, to the
/// highest level below its own distance (step 7).
CorrespondenceSearch correspond(const ContourSetting& s, MeshGraph& graph);

}  // namespace cdf
