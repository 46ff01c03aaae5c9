#include "dim2/crossing_free.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>
#include <memory_resource>
#include <numeric>
#include <set>
#include <tuple>
#include <utility>

#include "core/box.h"
#include "dim2/edge_grid.h"
#include "dim2/grid_cells.h"

namespace cdf {
namespace {

constexpr std::uint32_t untested = UINT32_MAX;
/// Above this many pairs sharing a cell per segment, the grid's tests outweigh the sweep's. The
/// thesis's cases have 5 to 45; a far level over a small surface thousands (2,800: the sweep
/// 12 times faster); 95 levels growing from .01 by 1.05 around one, crowded and crossing, 290 (the
/// grid 20% faster, as most segments conflict and the sweep leaves the grid most of its work).
constexpr double max_grid_pairs_per_segment = 512;
/// The marking of conflicts with dropped segments sweeps while the dropped outnumber this
/// fraction of the unmarked kept ones: a sweep reads all of both, a grid only along the dropped.
constexpr std::size_t sweep_while_dropped_above = 16;

Box<2> bounds_of(std::span<const Segment> segments) {
  Box<2> b{Vec<2>::Constant(HUGE_VAL), Vec<2>::Constant(-HUGE_VAL)};
  for (const Segment& s : segments) {
    b.lo = b.lo.cwiseMin(s.a).cwiseMin(s.b);
    b.hi = b.hi.cwiseMax(s.a).cwiseMax(s.b);
  }
  if (b.lo.x() > b.hi.x()) b = {Vec<2>::Zero(), Vec<2>::Ones()};
  return b;
}

/// The mean length of the segments numbered `ids`, or of all of them for no ids.
double mean_length(std::span<const Segment> segments, std::span<const std::uint32_t> ids = {}) {
  const std::size_t count = ids.empty() ? segments.size() : ids.size();
  double sum = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const Segment& s = segments[ids.empty() ? k : ids[k]];
    sum += (s.b - s.a).norm();
  }
  return count == 0 ? 0 : sum / double(count);
}

/// The cell side for the crossing test over `edges` segments of mean length `mean` in `bounds`.
/// A segment of length l passes about 1.27 l / h + 1 cells of side h and meets in them about
/// (1.27 l + h) E h / area others, if spread evenly: visits fall and tests grow with h. With a
/// visit costing about eight tests (measured), their sum is least at h = x mean where
/// x^2 (1.27 + x) = 5 / c, for the coverage c = E mean^2 / area: about the mean edge where
/// contours lie a leaf apart, a fifth of it where long correspondences crowd the cells.
double crossing_cell_side(const Box<2>& bounds, std::size_t edges, double mean) {
  const Vec<2> extent = (bounds.hi - bounds.lo).cwiseMax(0.0);
  const double coverage = double(edges) * mean * mean / extent.prod();
  if (!(coverage > 0) || !std::isfinite(coverage)) return mean;
  const double r = 5 / coverage;
  // Newton's steps from above the root of the increasing, convex x^3 + 1.27 x^2 - r.
  double x = std::max(1.0, std::cbrt(r));
  for (int step = 0; step < 8; ++step) x -= (x * x * (x + 1.27) - r) / (x * (3 * x + 2.54));
  return std::clamp(x, 1.0 / 16, 1.0) * mean;
}

/// The cells of a grid over the segments that each passes through, and how many pass each.
struct CellLists {
  explicit CellLists(std::span<const Segment> segments)
      : CellLists(segments, bounds_of(segments)) {}
  CellLists(std::span<const Segment> segments, const Box<2>& bounds)
      : grid(bounds, EdgeGrid::cell_side(
                         bounds, crossing_cell_side(bounds, segments.size(), mean_length(segments)),
                         segments.size())),
        segment_begin(segments.size() + 1, 0),
        cell_begin(grid.size() + 1, 0) {
    cells.reserve(3 * segments.size());  // cells about their mean edge: two or three apiece
    for (std::size_t s = 0; s < segments.size(); ++s) {
      grid.visit_segment(segments[s].a, segments[s].b, [&](std::size_t cell) {
        cells.push_back(static_cast<std::uint32_t>(cell));
        pairs_sharing_cells += cell_begin[cell + 1]++;
        return false;
      });
      segment_begin[s + 1] = static_cast<std::uint32_t>(cells.size());
    }
    std::partial_sum(cell_begin.begin(), cell_begin.end(), cell_begin.begin());
  }

  GridCells grid;
  std::vector<std::uint32_t> segment_begin;  ///< segment s passes cells[begin[s], begin[s + 1])
  std::vector<std::uint32_t> cells;
  std::vector<std::uint32_t> cell_begin;  ///< per cell, its first slot
  /// The pairs of segments that share a cell, counted once per cell: the most tests a greedy
  /// search can take.
  std::uint64_t pairs_sharing_cells = 0;
};

/// The greedy search over a grid. Every cell gets a slot for each segment through it, and only
/// kept ones fill them, in priority order: a segment is checked against the kept ones before
/// it, whose ranks it reads from contiguous slots (a rank, not a copy of the segment: slots
/// outnumber segments several times where segments are long).
std::vector<char> greedy_by_grid(std::span<const Segment> segments, const CellLists& lists) {
  std::vector<std::uint32_t> slot_end(lists.cell_begin.begin(), lists.cell_begin.end() - 1);
  // Filled before read: default-initialised, not zeroed (megabytes for large meshes).
  const auto slot_rank = std::make_unique_for_overwrite<std::uint32_t[]>(lists.cells.size());
  // A segment through several cells meets a kept one in each it shares: tested once.
  std::vector<std::uint32_t> tested(segments.size(), untested);
  std::vector<char> kept(segments.size(), 0);
  const ConflictScreen screen(segments);
  for (std::uint32_t rank = 0; rank < segments.size(); ++rank) {
    const ConflictScreen::Probe mine = screen.probe(rank);
    const std::span<const std::uint32_t> through(
        lists.cells.data() + lists.segment_begin[rank],
        lists.segment_begin[rank + 1] - lists.segment_begin[rank]);
    bool clash = false;
    for (std::size_t k = 0; k < through.size() && !clash; ++k) {
      const std::uint32_t cell = through[k];
      for (std::uint32_t i = lists.cell_begin[cell]; i < slot_end[cell] && !clash; ++i) {
        const std::uint32_t other = slot_rank[i];
        if (through.size() > 1 && std::exchange(tested[other], rank) == rank) continue;
        clash = screen.conflicts(mine, other);
      }
    }
    if (clash) continue;
    kept[rank] = 1;
    for (const std::uint32_t cell : through) slot_rank[slot_end[cell]++] = rank;
  }
  return kept;
}

/// The order of the sweep: a vertical line moving right, and up along itself.
bool sweeps_before(const Vec<2>& p, const Vec<2>& q) {
  return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
}

/// Segments bottom to top along the sweep line, for segments that do not conflict behind it:
/// compared where the later one starts, then by direction, then by number.
struct Below {
  const Vec<2>* first;  ///< per segment, the end the sweep meets first
  const Vec<2>* last;

  /// Whether s lies above t (+1), below (-1) or along it (0), from where s starts, on or after
  /// where t starts.
  int side(std::uint32_t t, std::uint32_t s) const {
    // Fans share their start: a turn through an end is zero, which the filter cannot certify.
    const int at_start = first[s] == first[t] ? 0 : orient(first[t], last[t], first[s]);
    return at_start != 0 ? at_start : orient(first[t], last[t], last[s]);
  }
  bool operator()(std::uint32_t s, std::uint32_t t) const {
    if (s == t) return false;
    const int lower = sweeps_before(first[s], first[t]) ? side(s, t) : -side(t, s);
    return lower != 0 ? lower > 0 : s < t;
  }
};

/// The sweep over segments `ids` (ascending) that drops one segment of every conflicting pair
/// it meets as neighbours: the one not yet marked conflicting if only one is (the other may meet
/// more), else the later. Both are marked; the dropped ones are returned, ascending. Shamos and
/// Hoey's argument holds for the rest, whichever of each pair goes: the first conflict ahead of
/// the line is between neighbours, which were tested when they became neighbours, so none is
/// left.
std::vector<std::uint32_t> sweep_dropping_conflicts(std::span<const Segment> segments,
                                                    std::span<const std::uint32_t> ids,
                                                    std::vector<char>& conflicting) {
  std::vector<Vec<2>> first(segments.size()), last(segments.size());
  // At a point, segments that end there leave before those that start there arrive.
  struct Event {
    double x, y;
    bool start;
    std::uint32_t id;

    bool operator<(const Event& e) const {
      return std::tie(x, y, start, id) < std::tie(e.x, e.y, e.start, e.id);
    }
  };
  std::vector<Event> events;
  events.reserve(2 * ids.size());
  for (const std::uint32_t id : ids) {
    const Segment& s = segments[id];
    const bool forward = sweeps_before(s.a, s.b);
    first[id] = forward ? s.a : s.b;
    last[id] = forward ? s.b : s.a;
    events.push_back({first[id].x(), first[id].y(), true, id});
    events.push_back({last[id].x(), last[id].y(), false, id});
  }
  std::sort(events.begin(), events.end());

  std::pmr::monotonic_buffer_resource pool;
  using Status = std::pmr::set<std::uint32_t, Below>;
  Status status(Below{first.data(), last.data()}, &pool);
  std::vector<Status::iterator> where(segments.size(), status.end());
  std::vector<std::uint32_t> dropped;
  const auto below = [&](Status::iterator it) {
    return it == status.begin() ? status.end() : std::prev(it);
  };
  // Tests neighbours lo < hi (end() for none); each drop makes a new pair of neighbours.
  const auto settle = [&](Status::iterator lo, Status::iterator hi) {
    while (lo != status.end() && hi != status.end() && segments[*lo].conflicts(segments[*hi])) {
      const bool first_goes =
          conflicting[*lo] == conflicting[*hi] ? *lo > *hi : conflicting[*lo] == 0;
      const Status::iterator loser = first_goes ? lo : hi;
      conflicting[*lo] = conflicting[*hi] = 1;
      const Status::iterator under = below(loser), over = std::next(loser);
      dropped.push_back(*loser);
      where[*loser] = status.end();
      status.erase(loser);
      lo = under;
      hi = over;
    }
  };
  for (const Event& e : events) {
    if (e.start) {
      const Status::iterator it = status.insert(e.id).first;
      where[e.id] = it;
      settle(below(it), it);
      if (where[e.id] != status.end()) settle(it, std::next(it));
    } else if (where[e.id] != status.end()) {
      const Status::iterator it = where[e.id];
      const Status::iterator under = below(it), over = std::next(it);
      where[e.id] = status.end();
      status.erase(it);
      settle(under, over);
    }
  }
  std::sort(dropped.begin(), dropped.end());
  return dropped;
}

/// Marks every segment of `kept` (mutually free of conflicts) that conflicts with one of `others`.
void mark_conflicts_with(std::span<const Segment> segments, std::span<const std::uint32_t> kept,
                         std::span<const std::uint32_t> others, std::vector<char>& conflicting) {
  const Box<2> bounds = bounds_of(segments);
  EdgeGrid grid(bounds, crossing_cell_side(bounds, kept.size(), mean_length(segments, kept)),
                kept.size());
  for (const std::uint32_t id : kept) grid.insert(id, segments[id].a, segments[id].b);
  for (const std::uint32_t id : others) {
    const Segment& s = segments[id];
    grid.any_near(s.a, s.b, [&](std::uint32_t near) {
      if (!conflicting[near] && s.conflicts(segments[near])) conflicting[near] = 1;
      return false;
    });
  }
}

}  // namespace

std::vector<char> conflicting_segments(std::span<const Segment> segments) {
  std::vector<char> conflicting(segments.size(), 0);
  std::vector<std::uint32_t> ids(segments.size());
  std::iota(ids.begin(), ids.end(), 0u);
  // The dropped are marked, and the kept are free of conflicts among themselves: what is left
  // to find is which of the unmarked kept ones conflict with dropped ones.
  std::vector<std::uint32_t> dropped = sweep_dropping_conflicts(segments, ids, conflicting);
  std::vector<std::uint32_t> unmarked;
  for (const std::uint32_t id : ids)
    if (!conflicting[id]) unmarked.push_back(id);
  // A grid tests each dropped segment against the kept ones along it, which adds up where long
  // segments crowd (fans of correspondences overlapping along bisectors). A sweep over both
  // instead drops the unmarked one of a pair (both conflict, and it has nothing left to find;
  // dropping the later one instead left 111,716 of 122,285 dropped to the grid, 17 s, on the
  // fuzzer's line of 300 objects), or the later of two dropped ones, which the next round takes
  // again: the survivors are free of conflicts, so the unmarked ones that survive conflict with
  // none of the dropped that survive. The grid takes what is left once the dropped are few, or
  // stop halving (chains of dropped segments crossing one another would take a round each).
  while (!dropped.empty() && !unmarked.empty() &&
         dropped.size() * sweep_while_dropped_above > unmarked.size()) {
    ids.clear();
    std::merge(unmarked.begin(), unmarked.end(), dropped.begin(), dropped.end(),
               std::back_inserter(ids));
    const std::vector<std::uint32_t> gone = sweep_dropping_conflicts(segments, ids, conflicting);
    std::vector<std::uint32_t> still;
    std::set_intersection(dropped.begin(), dropped.end(), gone.begin(), gone.end(),
                          std::back_inserter(still));
    std::erase_if(unmarked, [&](std::uint32_t id) { return conflicting[id] != 0; });
    const bool halved = 2 * still.size() <= dropped.size();
    dropped = std::move(still);
    if (!halved) break;
  }
  if (!dropped.empty() && !unmarked.empty())
    mark_conflicts_with(segments, unmarked, dropped, conflicting);
  return conflicting;
}

std::vector<char> keep_crossing_free(std::span<const Segment> by_priority, CrossingSearch search) {
  const CellLists lists(by_priority);
  if (search == CrossingSearch::by_grid ||
      (search == CrossingSearch::automatic &&
       double(lists.pairs_sharing_cells) <=
           max_grid_pairs_per_segment * double(by_priority.size())))
    return greedy_by_grid(by_priority, lists);
  // A segment in no conflict is kept and decides nothing else: the greedy search needs only
  // the others, in the same order.
  const std::vector<char> conflicting = conflicting_segments(by_priority);
  std::vector<std::uint32_t> contested;
  std::vector<Segment> subset;
  for (std::uint32_t rank = 0; rank < by_priority.size(); ++rank) {
    if (!conflicting[rank]) continue;
    contested.push_back(rank);
    subset.push_back(by_priority[rank]);
  }
  const std::vector<char> kept_of_subset = greedy_by_grid(subset, CellLists(subset));
  std::vector<char> kept(by_priority.size(), 1);
  for (std::size_t i = 0; i < contested.size(); ++i) kept[contested[i]] = kept_of_subset[i];
  return kept;
}

}  // namespace cdf
