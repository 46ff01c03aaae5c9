/// @file
/// The discrete surface points the field is built to: coordinates in one contiguous array, an
/// optional object id per point, indices in input order.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/box.h"
#include "core/types.h"

namespace cdf {

template <int D>
class PointSet {
 public:
  PointSet() = default;
  /// @param coords  the points, in input order
  /// @param objects empty, or one object id per point
  /// @throw InputError if a coordinate is NaN or infinite, or the sizes differ
  explicit PointSet(std::vector<Vec<D>> coords, std::vector<std::uint32_t> objects = {});

  std::size_t size() const { return coords_.size(); }
  bool empty() const { return coords_.empty(); }
  const Vec<D>& operator[](PointId p) const { return coords_[index(p)]; }
  std::span<const Vec<D>> coords() const { return coords_; }
  bool has_objects() const { return !objects_.empty(); }
  /// Object id of p; 0 for every point when the input named no objects.
  std::uint32_t object(PointId p) const { return objects_.empty() ? 0 : objects_[index(p)]; }
  /// The smallest box holding every point.
  /// @pre !empty()
  Box<D> bounds() const;

 private:
  std::vector<Vec<D>> coords_;
  std::vector<std::uint32_t> objects_;
};

extern template class PointSet<2>;
extern template class PointSet<3>;

}  // namespace cdf
