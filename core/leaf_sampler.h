/// @file
/// A leaf split into parts^D equal sub-boxes and evaluated from its candidates (thesis 3.3.1):
/// the exact minimum over each sub-box and the exact field at every sub-box corner. A sub-box
/// whose minimum is at most d^2 and one of whose corners is at least d^2 surely holds the level d
/// (the field is continuous); the thesis's loose maximum could not promise that.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/field.h"

namespace cdf {

template <int D>
class LeafSampler {
 public:
  /// @pre 1 <= parts <= CellEvaluator<D>::max_subsamples
  LeafSampler(const Field<D>& field, int parts);

  /// Evaluates the sub-boxes of `leaf` from `candidates`: its own, or any subset holding every
  /// point nearest somewhere in it (see NearestCandidates).
  /// @pre field.tree().is_leaf(leaf) and candidates is not empty
  void sample(NodeId leaf, std::span<const PointId> candidates);

  int sub_count() const { return static_cast<int>(sub_min2_.size()); }
  /// The position of sub-box s along each axis, in [0, parts).
  const std::array<int, D>& sub_index(int s) const { return sub_at_[s]; }
  double sub_min2(int s) const { return sub_min2_[s]; }
  /// The largest corner value of sub-box s: attained, so a lower bound of its true maximum.
  double sub_corner_max2(int s) const { return sub_max2_[s]; }
  bool crosses(int s, double d2) const { return (sub_min2(s) <= d2) & (d2 <= sub_corner_max2(s)); }
  Vec<D> sub_midpoint(int s) const;
  /// The mean of the midpoints of the sub-boxes at positions i, given as the sum over them of
  /// 2 i + 1 per axis, and their number. Exact and then correctly rounded (Tree::sub_coord):
  /// points that coincide as rationals, such as a mean that is itself a midpoint or midpoints
  /// of different leaves' sub-boxes, coincide bit for bit.
  Vec<D> mean_midpoint(const std::array<std::uint64_t, D>& odd_sum, std::uint64_t count) const;
  /// Whether the corners of sub-box s have nearest points of different objects.
  bool objects_differ(int s) const;

 private:
  int corner(const std::array<int, D>& c) const;
  /// sample() for N parts per axis (0: parts_, not known statically).
  template <int N>
  void evaluate(std::span<const PointId> candidates);
  /// One candidate's squared distances to the sub-box edges along each axis and to the sub-box
  /// ranges, for N parts per axis (0: parts_).
  template <int N, class CornerAxes, class SubAxes>
  void axis_terms(const Vec<D>& x, CornerAxes& corner_axis, SubAxes& sub_axis) const;

  const Field<D>& field_;
  int parts_;
  Node<D> node_{};                            ///< the leaf sampled last
  std::array<std::vector<double>, D> edges_;  ///< sub-box edges along each axis, parts + 1
  /// One candidate's squared axis distances, for a number of parts not known statically.
  std::array<std::vector<double>, D> corner_axis_, sub_axis_;
  std::vector<double> corner2_;               ///< field at the (parts + 1)^D corners
  std::vector<std::uint32_t> corner_object_;  ///< object of a nearest point at each corner
  std::vector<char> corner_found_;            ///< corners whose object is known, while sampling
  std::vector<double> sub_min2_, sub_max2_;   ///< per sub-box: exact minimum, largest corner
  std::vector<std::array<int, D>> sub_at_;    ///< position of every sub-box along each axis
  std::vector<int> sub_corner_;               ///< every sub-box's lowest corner
  std::array<int, Dim<D>::children> corner_offset_;  ///< a sub-box's corners from its lowest
};

extern template class LeafSampler<2>;
extern template class LeafSampler<3>;

}  // namespace cdf
