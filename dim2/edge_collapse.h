/// @file
/// Edge collapse (step 8 of thesis 4.1): nodes closer than a tolerance along an edge become one.
#pragma once

#include <cstddef>

#include "dim2/mesh_graph.h"

namespace cdf {

/// Merges the ends of every edge shorter than `tolerance` into the end of lower level (a merged
/// node yields to any level), which keeps its coordinates, so every node stays where its level
/// put it. Returns the number of nodes merged away. The merged-away nodes stay in the graph
/// without edges.
std::size_t collapse_short_edges(MeshGraph& graph, double tolerance);

}  // namespace cdf
