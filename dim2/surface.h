/// @file
/// A 2D surface as the meshing algorithms take it: discrete points with object ids and, when the
/// input knows them, the links between points adjacent along the surface. Segments and images
/// know their connectivity (thesis 5.1.5); a bare point cloud does not.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/point_set.h"

namespace cdf {

using Link = std::array<std::uint32_t, 2>;

struct Surface {
  PointSet<2> points;
  std::vector<Link> links;  ///< empty for a point cloud: connectivity then comes from contouring
};

/// Links i to i + 1 for i in [first, first + count - 1), and the last back to the first when
/// `closed`.
void link_chain(std::vector<Link>& links, std::uint32_t first, std::uint32_t count, bool closed);

/// A surface of several closed or open chains, each its own object: the points of chain c are
/// contiguous and in order.
struct ChainSet {
  std::vector<Vec<2>> points;
  std::vector<std::uint32_t> objects;
  std::vector<Link> links;

  /// Appends a chain as a new object.
  void add(const std::vector<Vec<2>>& chain, bool closed);
  /// Appends loose points to an existing object, with no links (a thick surface's body).
  void add_body(const std::vector<Vec<2>>& body, std::uint32_t object);
  std::uint32_t object_count() const { return next_object_; }
  /// @throw InputError for NaN or infinite coordinates
  Surface surface() const;

 private:
  std::uint32_t next_object_ = 0;
};

}  // namespace cdf
