/// @file
/// Offset nodes (thesis 3.3.1, carried to any D): one node per leaf per distance level the leaf
/// surely holds, at the mean of the midpoints of its sub-boxes that hold it, and the joins
/// between face-neighbouring leaves whose holding sub-boxes touch across the shared face
/// (thesis 3.3.2). In 2D they are the offset contours, in 3D the offset surfaces' points.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/field.h"
#include "core/leaf_adjacency.h"
#include "core/nearest_candidates.h"

namespace cdf {

template <int D>
struct OffsetNodes {
  std::vector<Vec<D>> position;
  std::vector<int> level;                           ///< index into the levels, 1 and on
  std::vector<std::uint32_t> leaf;                  ///< dense leaf number
  std::vector<std::array<std::uint32_t, 2>> joins;  ///< node pairs, one level, a < b

  std::size_t size() const { return position.size(); }
};

/// The surface's nodes, level 0: one per leaf holding counted surface points (each point in the
/// leaf `locate` gives), at their mean.
template <int D>
struct SurfaceNodes {
  std::vector<Vec<D>> position;
  std::vector<std::uint32_t> leaf;           ///< dense leaf number, ascending
  std::vector<std::uint32_t> leaf_of_point;  ///< every point's dense leaf, counted or not
};

/// @param counted per point, whether it counts towards a node (all of them when empty)
template <int D>
SurfaceNodes<D> surface_nodes(const Field<D>& field, const LeafAdjacency<D>& adjacency,
                              std::span<const char> counted = {});

/// The nodes of levels 1 and on, in leaf order and ascending level within a leaf; joins in
/// order of their first node.
/// @param levels distances, ascending, levels[0] = 0 the surface (which gets no node here)
/// @param subsamples sub-boxes per axis, 1 to CellEvaluator<D>::max_subsamples
template <int D>
OffsetNodes<D> offset_nodes(const Field<D>& field, const LeafAdjacency<D>& adjacency,
                            const NearestCandidates<D>& nearest, std::span<const double> levels,
                            int subsamples);

extern template SurfaceNodes<2> surface_nodes(const Field<2>&, const LeafAdjacency<2>&,
                                              std::span<const char>);
extern template SurfaceNodes<3> surface_nodes(const Field<3>&, const LeafAdjacency<3>&,
                                              std::span<const char>);
extern template OffsetNodes<2> offset_nodes(const Field<2>&, const LeafAdjacency<2>&,
                                            const NearestCandidates<2>&, std::span<const double>,
                                            int);
extern template OffsetNodes<3> offset_nodes(const Field<3>&, const LeafAdjacency<3>&,
                                            const NearestCandidates<3>&, std::span<const double>,
                                            int);

}  // namespace cdf
