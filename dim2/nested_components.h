/// @file
/// The planar repair's joins: a component of the graph nested in a bounded face of another
/// leaves that face with a hole, which two edges that cross nothing split into two simple faces.
#pragma once

#include <cstddef>

#include "dim2/half_edge_faces.h"

namespace cdf {

/// What one pass over the nested components did.
struct JoiningPass {
  std::size_t nested = 0;   ///< components found nested in a bounded face of another
  std::size_t added = 0;    ///< edges added to join them (two a component)
  std::size_t removed = 0;  ///< edges removed with the components no two edges could join
  bool changed() const { return added + removed > 0; }
};

/// Joins every component nested in a bounded face of another by two non-crossing edges (kind
/// `joining`). Components no two such edges reach are removed, and only when a pass joins none
/// or when `join` is false. The faces must be traced and numbered; the changes take effect at
/// the graph's next update().
JoiningPass join_nested_components(HalfEdgeFaces& graph, bool join);

}  // namespace cdf
