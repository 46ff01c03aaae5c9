#include "core/nearest_candidates.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <memory>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace cdf {

namespace {

constexpr double narrowing_slack = 1 + 1e-12;
constexpr double no_underflow = 1e-290;

/// Squared distances to the box's corners, in pairs: corners 2j and 2j + 1 differ along axis 0
/// only, so pair j holds both (corner k is hi along axis i where bit i of k is set).
template <int D>
using CornerValues = std::array<Eigen::Array2d, Dim<D>::children / 2>;

/// Sums of squared distances to the box's faces, added in axis order as dist2 adds them.
template <int D>
CornerValues<D> corner_dist2(const Vec<D>& x, const Box<D>& box) {
  const Eigen::Array2d first = (Eigen::Array2d(box.lo[0], box.hi[0]) - x[0]).square();
  std::array<std::array<double, 2>, D - 1> rest;  // axes 1 to D - 1
  for (int i = 1; i < D; ++i) {
    const double lo = box.lo[i] - x[i], hi = box.hi[i] - x[i];
    rest[i - 1] = {lo * lo, hi * hi};
  }
  CornerValues<D> d2;
  for (std::size_t j = 0; j < d2.size(); ++j) {
    d2[j] = first;
    for (int i = 1; i < D; ++i) d2[j] += rest[i - 1][(j >> (i - 1)) & 1];
  }
  return d2;
}

/// A point that may be nearer than others everywhere in the box: its squared distances to the
/// corners, enlarged by the slack. Farther than it at every corner is farther everywhere.
template <int D>
struct Rival {
  CornerValues<D> reach;
  static Rival of(const Vec<D>& q, const Box<D>& box) {
    Rival r{corner_dist2<D>(q, box)};
    for (Eigen::Array2d& d2 : r.reach) d2 = (d2 * narrowing_slack).max(no_underflow);
    return r;
  }
  /// Without a branch: a - b > 0 exactly when a > b, for finite doubles.
  bool beats(const CornerValues<D>& to_p) const {
    Eigen::Array2d margin = to_p[0] - reach[0];
    for (std::size_t j = 1; j < reach.size(); ++j) margin = margin.min(to_p[j] - reach[j]);
    return std::min(margin[0], margin[1]) > 0;
  }
};

/// Writes to `out`, in order, the points of `in` that `rival` does not beat, and their corner
/// distances to `kept_to`; returns how many. `out` may be `in.data()`. `seen(p, to_p)` is
/// called for every point read, with its corner distances.
template <int D, class Seen>
std::size_t keep_unbeaten(const PointSet<D>& points, const Box<D>& box, std::span<const PointId> in,
                          PointId* out, CornerValues<D>* kept_to, const Rival<D>& rival,
                          Seen&& seen) {
  std::size_t kept = 0;
  for (const PointId p : in) {
    const CornerValues<D> to_p = corner_dist2<D>(points[p], box);
    seen(p, to_p);
    // Branch-free: whether a point stays is unpredictable. out[kept] is at or before the
    // point read, so an in-place narrowing overwrites only points already read.
    out[kept] = p;
    kept_to[kept] = to_p;
    kept += !rival.beats(to_p);
  }
  return kept;
}

/// The same against several rivals, in place, for points whose corner distances `to` are known.
template <int D>
std::size_t keep_unbeaten(PointId* list, const CornerValues<D>* to, std::size_t count,
                          std::span<const Rival<D>> rivals) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < count; ++i) {
    bool beaten = false;
    for (const Rival<D>& r : rivals) beaten |= r.beats(to[i]);
    list[kept] = list[i];
    kept += !beaten;
  }
  return kept;
}

/// Per lane, `then` where a < b and `otherwise` elsewhere, by a mask: Eigen's select branches
/// per lane, and which point is nearer a corner is unpredictable.
inline Eigen::Array2d where_less(const Eigen::Array2d& a, const Eigen::Array2d& b,
                                 const Eigen::Array2d& then, const Eigen::Array2d& otherwise) {
#ifdef __SSE2__
  const __m128d less = _mm_cmplt_pd(_mm_loadu_pd(a.data()), _mm_loadu_pd(b.data()));
  Eigen::Array2d chosen;
  _mm_storeu_pd(chosen.data(), _mm_or_pd(_mm_and_pd(less, _mm_loadu_pd(then.data())),
                                         _mm_andnot_pd(less, _mm_loadu_pd(otherwise.data()))));
  return chosen;
#else
  return (a < b).select(then, otherwise);
#endif
}

/// The points seen nearest each corner, in corner order; ties go to the first seen.
template <int D>
class CornerNearest {
 public:
  explicit CornerNearest(PointId initial) {
    best_.fill(Eigen::Array2d::Constant(HUGE_VAL));
    which_.fill(Eigen::Array2d::Constant(double(index(initial))));
  }

  // Point indices below 2^32 are exact as doubles, so the selection stays in vector registers.
  void operator()(PointId p, const CornerValues<D>& to_p) {
    const Eigen::Array2d id = Eigen::Array2d::Constant(double(index(p)));
    for (std::size_t j = 0; j < pairs; ++j) {
      which_[j] = where_less(to_p[j], best_[j], id, which_[j]);
      best_[j] = best_[j].min(to_p[j]);
    }
  }

  std::array<PointId, Dim<D>::children> nearest() const {
    std::array<PointId, Dim<D>::children> nearest;
    for (std::size_t j = 0; j < pairs; ++j)
      for (int t = 0; t < 2; ++t) nearest[2 * j + t] = PointId(std::uint32_t(which_[j][t]));
    return nearest;
  }

 private:
  static constexpr std::size_t pairs = Dim<D>::children / 2;
  std::array<Eigen::Array2d, pairs> best_, which_;
};

}  // namespace

template <int D>
std::size_t narrow_to_nearest(const PointSet<D>& points, const Box<D>& box,
                              std::span<const PointId> in, PointId* out,
                              std::optional<PointId> against) {
  assert(!in.empty());
  PointId q = against.value_or(in.front());
  if (!against) {
    const Vec<D> centre = 0.5 * (box.lo + box.hi);
    double best = dist2<D>(centre, points[q]);
    for (const PointId p : in) {
      const double d2 = dist2<D>(centre, points[p]);
      if (d2 < best) {
        best = d2;
        q = p;
      }
    }
  }
  // The first pass, against q alone, also finds the points nearest each corner: those are
  // nearest somewhere, so they are kept, and each may be nearer everywhere than points q is not
  // (on a sphere's (e') field this drops another third).
  // The corner distances of the points it keeps serve the second pass. Their buffer is reused
  // across calls, but for the few long lists near the root: those get one of their own, so
  // that no thread holds a buffer the size of the point set.
  constexpr std::size_t reused_length = 4096;
  thread_local std::vector<CornerValues<D>> reused(reused_length);
  std::unique_ptr<CornerValues<D>[]> own;
  CornerValues<D>* kept_to = reused.data();
  if (in.size() > reused_length) {
    own = std::make_unique_for_overwrite<CornerValues<D>[]>(in.size());
    kept_to = own.get();
  }
  const Rival<D> first = Rival<D>::of(points[q], box);
  CornerNearest<D> corners(q);
  const std::size_t count = keep_unbeaten<D>(points, box, in, out, kept_to, first, corners);
  if (count <= 2) return count;
  constexpr int corner_count = Dim<D>::children;
  const std::array<PointId, corner_count> nearest = corners.nearest();
  std::array<Rival<D>, corner_count> rivals;
  std::size_t distinct = 0;
  // Each point once, in any order: a point is dropped if any rival beats it.
  for (int k = 0; k < corner_count; ++k)
    if (nearest[k] != q &&
        std::find(nearest.begin(), nearest.begin() + k, nearest[k]) == nearest.begin() + k)
      rivals[distinct++] = Rival<D>::of(points[nearest[k]], box);
  if (distinct == 0) return count;
  return keep_unbeaten<D>(out, kept_to, count, {rivals.data(), distinct});
}

template <int D>
void narrow_candidates(const Field<D>& field, NodeId leaf, std::vector<PointId>& out) {
  const auto candidates = field.candidates(leaf);
  if (candidates.empty()) return;
  if (field.narrowed()) {
    out.insert(out.end(), candidates.begin(), candidates.end());
    return;
  }
  const std::size_t start = out.size();
  out.resize(start + candidates.size());
  out.resize(start + narrow_to_nearest(field.points(), field.tree().box(leaf), candidates,
                                       out.data() + start));
}

template <int D>
NearestCandidates<D>::NearestCandidates(const Field<D>& field, const LeafAdjacency<D>& adjacency,
                                        const std::function<bool(NodeId)>& wanted) {
  if (field.narrowed() && !wanted) {
    field_ = &field;
    adjacency_ = &adjacency;
    return;
  }
  begin_.reserve(adjacency.size() + 1);
  begin_.push_back(0);
  for (const NodeId leaf : adjacency.leaves()) {
    if (!wanted || wanted(leaf)) narrow_candidates(field, leaf, pool_);
    begin_.push_back(static_cast<std::uint32_t>(pool_.size()));
  }
}

template class NearestCandidates<2>;
template class NearestCandidates<3>;
template std::size_t narrow_to_nearest(const PointSet<2>&, const Box<2>&, std::span<const PointId>,
                                       PointId*, std::optional<PointId>);
template std::size_t narrow_to_nearest(const PointSet<3>&, const Box<3>&, std::span<const PointId>,
                                       PointId*, std::optional<PointId>);
template void narrow_candidates(const Field<2>&, NodeId, std::vector<PointId>&);
template void narrow_candidates(const Field<3>&, NodeId, std::vector<PointId>&);

}  // namespace cdf
