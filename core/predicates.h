/// @file
/// The feature predicates of thesis 3.2 ("detect" in the detect / resolve / represent scheme of
/// 4.3): whether a cell holds the feature and so should be refined.
#pragma once

#include <algorithm>
#include <span>
#include <vector>

#include "core/cell_field.h"
#include "core/point_set.h"
#include "core/sorted_search.h"
#include "core/tree.h"

namespace cdf {

/// What a predicate sees of a freshly evaluated cell; `tree` gives its exact box.
template <int D>
struct CellView {
  const Node<D>& node;
  CellBounds bounds;
  std::span<const PointId> candidates;
  const Tree<D>& tree;
};

/// Whether the candidates differ in `key` (a location, an object id): the test behind the
/// several-candidates predicates.
template <class Key>
bool candidates_differ(std::span<const PointId> candidates, Key&& key) {
  if (candidates.empty()) return false;
  const auto first = key(candidates.front());
  return std::any_of(candidates.begin() + 1, candidates.end(),
                     [&](PointId p) { return key(p) != first; });
}

/// A distance level d with d^2 inside [dmin2, dmax2] (thesis 3.2.1).
class CrossesLevel {
 public:
  /// @param levels distances (not squared), ascending
  explicit CrossesLevel(std::span<const double> levels) {
    for (double d : levels) levels2_.push_back(d * d);
  }
  template <int D>
  bool operator()(const CellView<D>& c) const {
    const std::size_t k = count_below(levels2_, c.bounds.dmin2);
    return k < levels2_.size() && levels2_[k] <= c.bounds.dmax2;
  }

 private:
  std::vector<double> levels2_;
};

/// Candidates at two or more distinct locations (thesis 3.2.2). Coincident points count once,
/// so a repeated scan point does not drive refinement to the minimum leaf size.
template <int D>
class SeveralLocations {
 public:
  explicit SeveralLocations(const PointSet<D>& points) : points_(points) {}
  bool operator()(const CellView<D>& c) const {
    return candidates_differ(c.candidates, [&](PointId p) -> const Vec<D>& { return points_[p]; });
  }

 private:
  const PointSet<D>& points_;
};

/// More than `limit` candidates at two or more locations: refining until no leaf has, a field
/// answers every query exactly from a short list, with no resolution of its own.
template <int D>
class ManyCandidates {
 public:
  ManyCandidates(const PointSet<D>& points, std::size_t limit) : several_(points), limit_(limit) {}
  bool operator()(const CellView<D>& c) const {
    return c.candidates.size() > limit_ && several_(c);
  }

 private:
  SeveralLocations<D> several_;
  std::size_t limit_;
};

/// Candidates from two or more objects (thesis 3.2.2, "different objects instead").
template <int D>
class SeveralObjects {
 public:
  explicit SeveralObjects(const PointSet<D>& points) : points_(points) {}
  bool operator()(const CellView<D>& c) const {
    return candidates_differ(c.candidates, [&](PointId p) { return points_.object(p); });
  }

 private:
  const PointSet<D>& points_;
};

}  // namespace cdf
