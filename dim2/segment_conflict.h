/// @file
/// When two segments of a planar graph conflict: they meet anywhere but at an end they share,
/// or overlap from it. Exact, from orientation predicates on the ends.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "core/robust_predicates.h"
#include "core/types.h"

namespace cdf {

inline bool within_box(const Vec<2>& p, const Vec<2>& a, const Vec<2>& b) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

/// Disjoint boxes decide most pairs without a predicate. One branch, not four: which of the
/// comparisons fails is unpredictable.
inline bool boxes_meet(const Vec<2>& a, const Vec<2>& b, const Vec<2>& c, const Vec<2>& d) {
  return (std::max(a.x(), b.x()) >= std::min(c.x(), d.x())) &
         (std::max(c.x(), d.x()) >= std::min(a.x(), b.x())) &
         (std::max(a.y(), b.y()) >= std::min(c.y(), d.y())) &
         (std::max(c.y(), d.y()) >= std::min(a.y(), b.y()));
}

/// The signs of the direction from p to q along both axes, as four bits: above zero along x and
/// y, then below zero along x and y. Segments that overlap from a shared end head the same way.
inline int heading(const Vec<2>& p, const Vec<2>& q) {
  return int(q.x() > p.x()) | int(q.y() > p.y()) << 1 | int(q.x() < p.x()) << 2 |
         int(q.y() < p.y()) << 3;
}

/// The heading of the opposite direction.
inline int reversed(int heading) {
  return (heading & 3) << 2 | heading >> 2;
}

/// Segments v-p and v-q, distinct but sharing the end v, overlap when collinear and pointing
/// the same way. The sign test comes first: on pixel-grid input many such triples are collinear,
/// and the exact turn of a collinear triple takes the slow exact stage.
inline bool overlap_from_shared_end(const Vec<2>& v, const Vec<2>& p, const Vec<2>& q) {
  return heading(v, p) == heading(v, q) && orient(v, p, q) == 0;
}

/// Segments a-b and c-d with four distinct ends meet anywhere.
inline bool conflict_without_shared_end(const Vec<2>& a, const Vec<2>& b, const Vec<2>& c,
                                        const Vec<2>& d) {
  // Both ends of one segment strictly on one side of the other: apart, after two predicates.
  const int o1 = orient(a, b, c), o2 = orient(a, b, d);
  if (o1 == o2 && o1 != 0) return false;
  const int o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o3 == o4 && o3 != 0) return false;
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && within_box(c, a, b)) || (o2 == 0 && within_box(d, a, b)) ||
         (o3 == 0 && within_box(a, c, d)) || (o4 == 0 && within_box(b, c, d));
}

/// Whether segments u-v heading h and s-t heading k (k_back reversed), if they share an end,
/// head the same way from it: when both start or both end there, the headings agree; when one
/// starts and one ends there, one is the other's reversed. True if they share no end.
inline bool alike_at_shared_end(std::uint32_t u, std::uint32_t v, int h, std::uint32_t s,
                                std::uint32_t t, int k, int k_back) {
  const bool same_way = (u == s) | (v == t), opposite = (u == t) | (v == s);
  const bool alike = (same_way & (h == k)) | (opposite & (h == k_back));
  return (!(same_way | opposite)) | alike;
}

/// An edge with its ends' coordinates and nodes. Ends are the same point exactly when they are
/// the same node (the planar repair merges nodes at equal coordinates first).
struct Segment {
  Vec<2> a, b;
  std::uint32_t u, v;

  /// Whether the two meet anywhere but at an end they share, or overlap from it. Most pairs a
  /// search tests are apart, or share an end (neighbours in a mesh) and head different ways from
  /// it; which of those a pair is, is unpredictable, so both are decided with one branch, rarely
  /// taken, before any predicate.
  bool conflicts(const Segment& t) const {
    const int theirs = heading(t.a, t.b);
    bool maybe = boxes_meet(a, b, t.a, t.b) &
                 alike_at_shared_end(u, v, heading(a, b), t.u, t.v, theirs, reversed(theirs));
#ifdef __GNUC__
    asm("" : "+r"(maybe));  // one value: else GCC branches on each part, unpredictably
#endif
    return maybe && meets(t);
  }

  /// The predicates' part of conflicts, for a pair whose boxes meet and which, if they share an
  /// end, head the same way from it: then they overlap exactly when collinear.
  bool meets(const Segment& t) const {
    const bool at_u = (u == t.u) | (u == t.v), shared = at_u | (v == t.u) | (v == t.v);
    if (!shared) return conflict_without_shared_end(a, b, t.a, t.b);
    const bool at_their_a = at_u ? u == t.u : v == t.u;
    return orient(at_u ? a : b, at_u ? b : a, at_their_a ? t.b : t.a) == 0;
  }
};

/// Segment::conflicts for segments numbered in a copy laid out for a search that tests many
/// pairs: per segment one record of its size holding its box (the heading names the corners
/// that are its ends), end nodes and headings from either end. Most pairs are decided from it
/// without a predicate: three in four share an end (neighbours in a mesh), the rest are mostly
/// apart. Segment::conflicts recomputed the headings from the shared end, 110 instructions a
/// pair; a screen apart from the segments cost a second cache miss a pair where most pairs pass
/// it (long near-parallel fans).
class ConflictScreen {
 public:
  explicit ConflictScreen(std::span<const Segment> segments) {
    probes_.reserve(segments.size());  // not sized: that would zero megabytes first
    for (const Segment& g : segments) {
      const int h = heading(g.a, g.b);
      probes_.push_back({g.a.cwiseMin(g.b), g.a.cwiseMax(g.b), g.u, g.v, std::uint8_t(h),
                         std::uint8_t(reversed(h))});
    }
  }

  /// What the screen reads of one segment.
  struct Probe {
    Vec<2> lo, hi;  ///< the box; the heading tells which corners are the ends
    std::uint32_t u, v;
    std::uint8_t heading, reversed;

    /// The segment again, exactly: a is at the low end along every axis it heads up.
    Segment segment() const {
      const bool right = (heading & 1) != 0, up = (heading & 2) != 0;
      return {{right ? lo.x() : hi.x(), up ? lo.y() : hi.y()},
              {right ? hi.x() : lo.x(), up ? hi.y() : lo.y()},
              u,
              v};
    }
  };

  /// A copy of segment s's record, for many tests: a copy is known to stay as it is while a
  /// search writes elsewhere, so its fields stay in registers.
  Probe probe(std::uint32_t s) const { return probes_[s]; }

  /// Whether the segment of `p` and segment t conflict, as Segment::conflicts decides: the
  /// screen, then the predicates only.
  bool conflicts(const Probe& p, std::uint32_t t) const {
    return may_conflict(p, t) && confirm(p, t);
  }

  /// False only if the segment of `p` and segment t cannot conflict: their boxes are apart, or
  /// they share an end and head different ways from it.
  bool may_conflict(const Probe& p, std::uint32_t t) const {
    const Probe& q = probes_[t];
    bool maybe = boxes_meet(p, q) &
                 alike_at_shared_end(p.u, p.v, p.heading, q.u, q.v, q.heading, q.reversed);
#ifdef __GNUC__
    asm("" : "+r"(maybe));  // one value: which part fails is unpredictable, so no branch on each
#endif
    return maybe;
  }

 private:
  /// The predicates, for the few pairs the screen passes: out of line, so that the search's
  /// loop keeps its values in registers.
  [[gnu::noinline]] bool confirm(const Probe& p, std::uint32_t t) const {
    return p.segment().meets(probes_[t].segment());
  }
  /// Both axes at once: a branch per comparison would be taken at random.
  static bool boxes_meet(const Probe& p, const Probe& q) {
#ifdef __SSE2__
    const __m128d p_lo = _mm_loadu_pd(p.lo.data()), p_hi = _mm_loadu_pd(p.hi.data());
    const __m128d q_lo = _mm_loadu_pd(q.lo.data()), q_hi = _mm_loadu_pd(q.hi.data());
    return _mm_movemask_pd(_mm_and_pd(_mm_cmpge_pd(p_hi, q_lo), _mm_cmpge_pd(q_hi, p_lo))) == 3;
#else
    return (p.hi.x() >= q.lo.x()) & (q.hi.x() >= p.lo.x()) & (p.hi.y() >= q.lo.y()) &
           (q.hi.y() >= p.lo.y());
#endif
  }

  std::vector<Probe> probes_;
};

/// Whether two segments meet other than at a shared end: a proper crossing, an end on the other's
/// interior, or a collinear overlap. Exact.
inline bool segments_conflict(const Vec<2>& a, const Vec<2>& b, const Vec<2>& c, const Vec<2>& d) {
  if (!boxes_meet(a, b, c, d)) return false;
  const bool ac = a == c, ad = a == d, bc = b == c, bd = b == d;
  if ((ac && bd) || (ad && bc)) return true;
  if (ac || ad) return overlap_from_shared_end(a, b, ac ? d : c);
  if (bc || bd) return overlap_from_shared_end(b, a, bc ? d : c);
  return conflict_without_shared_end(a, b, c, d);
}

}  // namespace cdf
