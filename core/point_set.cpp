#include "core/point_set.h"

#include <cassert>
#include <string>

#include "core/errors.h"

namespace cdf {

template <int D>
PointSet<D>::PointSet(std::vector<Vec<D>> coords, std::vector<std::uint32_t> objects)
    : coords_(std::move(coords)), objects_(std::move(objects)) {
  if (!objects_.empty() && objects_.size() != coords_.size())
    throw InputError("point set: " + std::to_string(objects_.size()) + " object ids for " +
                     std::to_string(coords_.size()) + " points");
  if (coords_.size() > UINT32_MAX) throw InputError("point set: more than 2^32 - 1 points");
  for (std::size_t i = 0; i < coords_.size(); ++i)
    if (!coords_[i].allFinite())
      throw InputError("point set: point " + std::to_string(i) +
                       " has a NaN or infinite coordinate");
}

template <int D>
Box<D> PointSet<D>::bounds() const {
  assert(!empty());
  Box<D> b{coords_.front(), coords_.front()};
  for (const auto& p : coords_) {
    b.lo = b.lo.cwiseMin(p);
    b.hi = b.hi.cwiseMax(p);
  }
  return b;
}

template class PointSet<2>;
template class PointSet<3>;

}  // namespace cdf
