/// @file
/// Every leaf's candidates narrowed to those that can be nearest somewhere in it by a test the
/// stored lists skip: a point farther than q at every corner of the box is farther than q
/// everywhere in it (the difference of squared distances is affine in x), so it is never
/// nearest there. With q the point nearest the centre, then the points nearest the corners,
/// this leaves a few points per leaf where the lists hold dozens far from the surface; every
/// point nearest somewhere is kept.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "core/field.h"
#include "core/leaf_adjacency.h"

namespace cdf {

template <int D>
class NearestCandidates {
 public:
  /// For every leaf of the adjacency, in its dense numbering; with `wanted`, only for the leaves
  /// it accepts (the others get an empty list). A narrowed field's lists are already narrowed:
  /// without `wanted`, they are read where the field keeps them, not copied, so the field and
  /// the adjacency must then outlive this.
  NearestCandidates(const Field<D>& field, const LeafAdjacency<D>& adjacency,
                    const std::function<bool(NodeId)>& wanted = nullptr);

  /// Ascending point indices of dense leaf `leaf`.
  std::span<const PointId> of(std::uint32_t leaf) const {
    if (field_ != nullptr) return field_->candidates(adjacency_->leaf(leaf));
    return {pool_.data() + begin_[leaf], begin_[leaf + 1] - begin_[leaf]};
  }

 private:
  const Field<D>* field_ = nullptr;  ///< the narrowed field read in place, if it is
  const LeafAdjacency<D>* adjacency_ = nullptr;
  std::vector<std::uint32_t> begin_;
  std::vector<PointId> pool_;
};

/// Writes to `out`, in order, the points of `in` that no other point of `in` is known to beat
/// everywhere in `box`, and returns how many; `out` may be `in.data()`. A point is dropped if
/// it is farther than a rival at the corner where the affine difference of their squared
/// distances is least, hence at every corner and everywhere in the box. The rivals are q, then
/// the kept points nearest each corner; q is `against` if given (any point will do), else a
/// point of `in` nearest the centre. Every point nearest somewhere in the box is kept: a
/// relative slack of 1e-12 keeps those rounding could misjudge, and no point is dropped against
/// a squared distance below 1e-290, where products underflow and relative bounds fail.
/// @pre !in.empty()
template <int D>
std::size_t narrow_to_nearest(const PointSet<D>& points, const Box<D>& box,
                              std::span<const PointId> in, PointId* out,
                              std::optional<PointId> against = std::nullopt);

/// Appends to `out` the candidates of `leaf` that narrow_to_nearest keeps; a narrowed field's
/// lists as they are.
template <int D>
void narrow_candidates(const Field<D>& field, NodeId leaf, std::vector<PointId>& out);

extern template class NearestCandidates<2>;
extern template class NearestCandidates<3>;
extern template std::size_t narrow_to_nearest(const PointSet<2>&, const Box<2>&,
                                              std::span<const PointId>, PointId*,
                                              std::optional<PointId>);
extern template std::size_t narrow_to_nearest(const PointSet<3>&, const Box<3>&,
                                              std::span<const PointId>, PointId*,
                                              std::optional<PointId>);
extern template void narrow_candidates(const Field<2>&, NodeId, std::vector<PointId>&);
extern template void narrow_candidates(const Field<3>&, NodeId, std::vector<PointId>&);

}  // namespace cdf
