/// @file
/// The field over one cell (thesis 3.1.3): the exact minimum squared distance to the points, an
/// upper bound of the maximum, and the candidates, the points that can be closest in the cell.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cassert>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "core/point_set.h"
#include "core/tree.h"

namespace cdf {

/// dmax2 grown by the rounding of a computed squared distance and of the bound itself (each is
/// within a few units of rounding of its exact value).
inline double rounded_bound(double dmax2) {
  return dmax2 * (1 + 8 * std::numeric_limits<double>::epsilon());
}

/// Whether a point at computed squared distance `mind2` from a cell is one of its candidates:
/// within the computed bound, the rounding of both included, so that no point that can be
/// nearest in the cell is lost to a last-bit difference (points equidistant from a corner, as
/// co-circular sites are).
inline bool within_bound(double mind2, double dmax2) {
  return mind2 <= rounded_bound(dmax2);
}

struct CellBounds {
  double dmin2;  ///< exact min over x in the cell and p of |x - p|^2
  double dmax2;  ///< upper bound of max over x in the cell of the nearest squared distance
};

template <int D>
class CellEvaluator;

/// The candidates of a node's 2^D children, written into one buffer reused from split to split
/// (grown, never cleared: filling it costs nothing before it is written).
template <int D>
class ChildLists {
 public:
  std::span<const PointId> operator[](int child) const {
    return {ids_.get() + std::size_t(child) * stride_, size_[child]};
  }
  /// A child's candidates to compact in place; truncate() then keeps the first `size`.
  std::span<PointId> edit(int child) {
    return {ids_.get() + std::size_t(child) * stride_, size_[child]};
  }
  void truncate(int child, std::size_t size) {
    assert(size <= size_[child]);
    size_[child] = size;
  }

 private:
  friend class CellEvaluator<D>;
  /// Room for `per_child` candidates in each child; returns child 0's first slot.
  PointId* prepare(std::size_t per_child) {
    const std::size_t need = per_child * Dim<D>::children;
    if (need > capacity_) {
      capacity_ = std::max(need, 2 * capacity_);
      ids_ = std::make_unique_for_overwrite<PointId[]>(capacity_);
    }
    stride_ = per_child;
    return ids_.get();
  }

  std::unique_ptr<PointId[]> ids_;
  std::size_t capacity_ = 0, stride_ = 0;
  std::array<std::size_t, Dim<D>::children> size_{};
};

/// Evaluates cells with reusable scratch space, so evaluating allocates nothing once warm.
///
/// With N subsamples the cell is split into N^D sub-boxes; dmax2 is the maximum over sub-boxes of
/// each one's loose bound (the minimum over points of the farthest-corner distance); N = 1 is the
/// loose bound itself. Candidates are exactly the points p with within_bound(mind2(p, cell),
/// dmax2).
///
/// A cell's result depends only on its box and the point set, provided `in` holds every
/// candidate of the cell and every minimiser of a sub-box bound; a parent's candidates always do,
/// because sub-box edges come from Tree::lattice_coord and so nest exactly.
template <int D>
class CellEvaluator {
 public:
  static constexpr int max_subsamples = 64;

  /// @pre 1 <= subsamples <= max_subsamples
  CellEvaluator(const PointSet<D>& points, const Tree<D>& tree, int subsamples);

  /// @param cell the cell to evaluate
  /// @param in   points to consider, in any order; must include the cell's candidates
  /// @param out  the cell's candidates are appended here, in the order of `in` (ascending
  ///             where it is, as the field stores them)
  /// @pre !in.empty()
  CellBounds evaluate(const Node<D>& cell, std::span<const PointId> in, std::vector<PointId>& out);

  /// Evaluates the 2^D children of `parent` at once, as evaluate() would one by one, bit for bit:
  /// their sub-boxes tile the parent split into 2N parts per axis, so two passes over the
  /// parent's list (the children's bounds, then every candidate against every child) do it.
  /// @param in   the parent's candidates, ascending
  /// @param out  out[k] receives child k's candidates (replacing what it held)
  /// @pre !in.empty()
  void evaluate_children(const Node<D>& parent, std::span<const PointId> in, ChildLists<D>& out,
                         std::array<CellBounds, Dim<D>::children>& bounds);

  int subsamples() const { return parts_; }

  /// With three or more subsamples, each child's loose-bound minimiser in the last
  /// evaluate_children, the point whose farthest corner of the child is nearest (the best single
  /// point to narrow the child's list against); empty with fewer subsamples.
  std::span<const PointId> seeds() const {
    return parts_ >= 3 ? std::span<const PointId>(seeds_) : std::span<const PointId>();
  }

 private:
  /// dmin2, dmax2 and mind2_ over `in`, for N = 1 or 2 parts per axis: every sub-box.
  template <int N>
  CellBounds bound(std::span<const PointId> in);
  /// The same for three or more parts, skipping the sub-boxes that cannot hold the maximum
  /// (upper bounds from the loose bound's minimiser).
  CellBounds pruned_cell_bounds(std::span<const PointId> in);
  /// evaluate_children for N parts per axis (0: parts_).
  template <int N>
  void children(const Node<D>& parent, std::span<const PointId> in, ChildLists<D>& out,
                std::array<CellBounds, Dim<D>::children>& bounds);
  /// The children's dmax2 for n parts per axis, skipping the sub-boxes that cannot raise a
  /// child's maximum (upper bounds from each child's loose-bound minimiser, seeds_).
  std::array<double, Dim<D>::children> pruned_bounds(std::span<const PointId> in, int n);
  /// The columns of the candidates' coordinates, sized for the per-axis terms of m parts.
  void grid_coordinates(std::span<const PointId> in, int m);

  const PointSet<D>& points_;
  const Tree<D>& tree_;
  int parts_;
  std::vector<double> mind2_;  ///< per input point
  /// A pruned search's sub-boxes yet to compute: (upper bound, ranks along the axes)
  std::vector<std::pair<double, std::uint32_t>> frontier_;
  std::vector<double> edges_;                      ///< D rows of parts_ + 1 sub-box edges
  std::vector<double> grid_edges_;                 ///< edges_ of the parent's 2N-part grid
  std::array<PointId, Dim<D>::children> seeds_{};  ///< per child: its loose bound's minimiser
  std::vector<double> halves_;  ///< per candidate and axis: mind2 to the lower and upper half
  Eigen::ArrayXXd columns_;     ///< per candidate: coordinates and per-axis terms of the grid
};

extern template class CellEvaluator<2>;
extern template class CellEvaluator<3>;

}  // namespace cdf
