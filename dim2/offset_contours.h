/// @file
/// Contouring (thesis 3.3, step 5 of 4.1): one node per leaf per level it holds, and the edges
/// along each level between neighbouring leaves.
#pragma once

#include <span>
#include <vector>

#include "core/field.h"
#include "core/leaf_adjacency.h"
#include "core/nearest_candidates.h"
#include "dim2/mesh_graph.h"
#include "dim2/surface.h"

namespace cdf {

struct ContourSetting {
  const Field<2>& field;
  const LeafAdjacency<2>& adjacency;
  const NearestCandidates<2>& nearest;  ///< the correspondences the flood fills follow
  std::span<const double> levels;       ///< distances, ascending, levels[0] = 0 the surface
  int subsamples;                       ///< sub-boxes per axis
};

/// Level-0 nodes, one per leaf holding surface points (each point counted in the leaf `locate`
/// gives), at the mean of its points; when the surface has links, of its linked points only
/// (the others thicken the surface, thesis 5.1.4). The edges follow the surface's links when it has
/// them, else 8-connectivity: face neighbours, and corner neighbours no shared face neighbour joins
/// already (thesis 3.3.2).
void contour_surface(const ContourSetting& s, const Surface& surface, MeshGraph& graph);

/// Nodes of levels 1 and on: in every leaf whose bounds hold d_k^2, the mean of the midpoints
/// of the sub-boxes that surely hold the level (no node when none does). Face neighbours on a
/// level are joined when a sub-box of one holding it touches one of the other holding it across
/// their shared face (thesis 3.3.2).
void contour_offsets(const ContourSetting& s, MeshGraph& graph);

/// Joins the nodes of `level` in face-neighbouring leaves, and in corner-neighbouring leaves
/// that no leaf with such a node neighbours on a face of both.
void connect_eight(const LeafAdjacency<2>& adjacency, int level, EdgeKind kind, MeshGraph& graph);

/// The object of every point: the connected component of the surface edges its leaf's node is
/// in (thesis 3.4.2), numbered from 0 in order of first appearance.
std::vector<std::uint32_t> surface_components(const Field<2>& field,
                                              const LeafAdjacency<2>& adjacency,
                                              const MeshGraph& graph);

}  // namespace cdf
