#include "dim2/normal_correspondences.h"

#include <algorithm>
#include <cassert>
#include <limits>
#include <numeric>

#include "core/sorted_search.h"
#include "dim2/point_grid.h"

namespace cdf {
namespace {

/// A binary min-heap of leaves by squared distance, with a +inf sentinel past the last entry so
/// that sifting down picks a child without a branch: the order of two distances is as good as
/// random, and std::pop_heap's branches on it were most of the flood fill's mispredictions.
class LeafQueue {
 public:
  struct Entry {
    double d2;
    std::uint32_t leaf;
  };

  LeafQueue() { clear(); }
  void clear() { heap_.assign(1, sentinel); }
  bool empty() const { return heap_.size() == 1; }
  const Entry& top() const { return heap_.front(); }

  void push(const Entry& e) {
    std::size_t i = heap_.size() - 1;
    heap_.push_back(sentinel);
    for (; i > 0 && e.d2 < heap_[(i - 1) / 2].d2; i = (i - 1) / 2) heap_[i] = heap_[(i - 1) / 2];
    heap_[i] = e;
  }

  /// Removes the nearest entry. @pre !empty()
  void pop() {
    const std::size_t n = heap_.size() - 2;  // entries left after this pop
    const Entry last = heap_[n];
    heap_[n] = sentinel;
    heap_.pop_back();
    if (n == 0) return;
    std::size_t i = 0;
    for (std::size_t c = 1; c < n; c = 2 * i + 1) {
      c += static_cast<std::size_t>(heap_[c + 1].d2 < heap_[c].d2);  // heap_[n] is the sentinel
      if (!(heap_[c].d2 < last.d2)) break;
      heap_[i] = heap_[c];
      i = c;
    }
    heap_[i] = last;
  }

 private:
  static constexpr Entry sentinel{std::numeric_limits<double>::infinity(), 0};
  std::vector<Entry> heap_;  ///< the entries, then the sentinel
};

/// The flood fill of thesis Fig. 3.9, its answer found first by a walk toward the nearest node
/// of the level, with a visit stamp per leaf so no search clears anything. What a search reads
/// of each leaf (box, bounds, nodes) sits in flat arrays in Morton order.
class FloodFill {
 public:
  FloodFill(const ContourSetting& s, const MeshGraph& graph)
      : s_(s),
        graph_(graph),
        mine_(s.field.points().size(), 0),
        node_begin_(s.adjacency.size() + 1, 0) {
    std::vector<double> level2(s.levels.size());
    for (std::size_t k = 0; k < level2.size(); ++k) level2[k] = s.levels[k] * s.levels[k];
    boxes_.reserve(s.adjacency.size());
    bounds_.reserve(s.adjacency.size());
    leaves_.reserve(s.adjacency.size());
    for (const NodeId id : s.adjacency.leaves()) {
      const double dmin2 = s.field.dmin2(id), dmax2 = s.field.dmax2(id);
      boxes_.push_back(s.field.tree().box(id));
      bounds_.push_back({dmin2, dmax2});
      // dmin2 <= level2[k] exactly for k >= first, level2[k] <= dmax2 for k <= last.
      const std::size_t first = count_below(level2, dmin2), after = count_at_most(level2, dmax2);
      leaves_.push_back(
          {0, static_cast<std::int32_t>(first), static_cast<std::int32_t>(after) - 1});
    }
    for (std::uint32_t n = 0; n < graph.size(); ++n) ++node_begin_[graph.leaf_of[n] + 1];
    std::partial_sum(node_begin_.begin(), node_begin_.end(), node_begin_.begin());
    nodes_.resize(graph.size());
    std::vector<std::uint32_t> fill(node_begin_.begin(), node_begin_.end() - 1);
    for (std::uint32_t n = 0; n < graph.size(); ++n)
      nodes_[fill[graph.leaf_of[n]]++] = {graph.level_of[n], n};
    std::vector<std::vector<std::uint32_t>> found(s.levels.size() + 1);
    for (std::uint32_t leaf = 0; leaf < leaves_.size(); ++leaf)
      for (std::uint32_t i = node_begin_[leaf]; i < node_begin_[leaf + 1]; ++i)
        if (const auto [level, n] = nodes_[i]; node_at(leaf, level) == n)
          found[grid_of(level)].push_back(n);
    grids_.reserve(found.size());
    for (const auto& ids : found) grids_.emplace_back(graph.xy, ids);
  }

  /// The node of `target` nearest x (lowest number among ties) in the leaves reachable from
  /// `start` through leaves meeting the band between levels `lo` and `hi`, or MeshGraph::none.
  std::uint32_t nearest_between(std::uint32_t start, const Vec<2>& x, int target, int lo, int hi) {
    return search(start, x, target, [lo, hi](std::uint32_t, const LeafState& leaf) {
      return (leaf.first <= hi) & (lo <= leaf.last);
    });
  }

  /// The same through leaves meeting the band of squared distances [lo2, hi2].
  std::uint32_t nearest_within(std::uint32_t start, const Vec<2>& x, int target, double lo2,
                               double hi2) {
    return search(start, x, target, [&](std::uint32_t b, const LeafState&) {
      return (bounds_[b].dmin2 <= hi2) & (lo2 <= bounds_[b].dmax2);
    });
  }

 private:
  struct Bounds {
    double dmin2, dmax2;
  };
  /// What the neighbour loop reads of a leaf, in one place: its stamp, and the levels its bounds
  /// hold, so that a band between two levels is two integer comparisons.
  struct LeafState {
    std::uint32_t stamp;  ///< the last search that saw the leaf
    std::int32_t first;   ///< the lowest level k with dmin2 <= d_k^2
    std::int32_t last;    ///< the highest level k with d_k^2 <= dmax2
  };

  /// The flood's answer. The node of `target` nearest x anywhere is that answer whenever the
  /// flood would reach its leaf through leaves no farther from x than it (the flood pops all of
  /// those before it stops); a walk toward it proves that in a few leaves where the flood pops a
  /// disc of them. Only when the walk fails does the flood run.
  template <class InBand>
  std::uint32_t search(std::uint32_t start, const Vec<2>& x, int target, InBand in_band) {
    const std::uint32_t guess = nearest_of_level(x, target);
    if (guess == MeshGraph::none) return guess;
    if (!reaches(start, x, guess, in_band)) return flood(start, x, target, in_band);
#ifndef NDEBUG
    const std::uint32_t flooded = flood(start, x, target, in_band);
    assert(flooded == guess);  // what the walk proved
#endif
    return guess;
  }

  /// The node of `level` nearest x, lowest number among ties, among those node_at finds.
  std::uint32_t nearest_of_level(const Vec<2>& x, int level) const {
    const std::uint32_t n = grids_[grid_of(level)].nearest(x).second;
    return n == PointGrid::none ? MeshGraph::none : n;
  }
  static std::size_t grid_of(int level) {
    return static_cast<std::size_t>(level == merged_level ? 0 : level + 1);
  }

  /// Whether the leaf of node m is joined to `start` by leaves the flood from x admits while
  /// its best is m: in the band, sharing a correspondence with `start`, and no farther from x
  /// than m. Any chain of such leaves proves it: first a descent that steps to the neighbour
  /// nearest m each time (no queue, no marks, and the admission test only for that step), then,
  /// where it stalls, a walk to the admitted leaf nearest m first.
  template <class InBand>
  bool reaches(std::uint32_t start, const Vec<2>& x, std::uint32_t m, InBand in_band) {
    const std::uint32_t goal = graph_.leaf_of[m];
    if (goal == start) return true;
    const Vec<2>& y = graph_.xy[m];
    const double reach2 = dist2<2>(x, y);
    begin(start);
    const auto admitted = [&](std::uint32_t b) {
      return in_band(b, leaves_[b]) && shares(b) && min_dist2<2>(x, boxes_[b]) <= reach2;
    };
    if (!admitted(goal)) return false;
    // Each step goes to the neighbour nearest m, found by selects (which one it is is
    // unpredictable), if it is admitted and nearer m: distances to m fall strictly, so the
    // descent ends, at the goal (distance 0) or where that neighbour will not do.
    for (std::uint32_t a = start;;) {
      double least = HUGE_VAL;
      std::uint32_t next = a;
      for (const auto& nb : s_.adjacency.neighbours_of(a)) {
        const double d2 = min_dist2<2>(y, boxes_[nb.leaf]);
        const bool nearer = d2 < least;
        least = nearer ? d2 : least;
        next = nearer ? nb.leaf : next;
      }
      if (!(least < min_dist2<2>(y, boxes_[a])) || !admitted(next)) break;
      if (next == goal) return true;
      a = next;
    }
    while (!queue_.empty()) {
      const std::uint32_t a = queue_.top().leaf;
      queue_.pop();
      for (const auto& nb : s_.adjacency.neighbours_of(a)) {
        const std::uint32_t b = nb.leaf;
        if (leaves_[b].stamp == visit_) continue;
        leaves_[b].stamp = visit_;
        if (!admitted(b)) continue;
        if (b == goal) return true;
        queue_.push({min_dist2<2>(y, boxes_[b]), b});
      }
    }
    return false;
  }

  /// A new search from `start`: its correspondences marked, the queue holding `start` alone.
  void begin(std::uint32_t start) {
    ++visit_;
    for (const PointId p : s_.nearest.of(start)) mine_[index(p)] = visit_;
    queue_.clear();
    queue_.push({0.0, start});
    leaves_[start].stamp = visit_;
  }
  /// Whether leaf b shares a correspondence with the start of the current search.
  bool shares(std::uint32_t b) const {
    const auto theirs = s_.nearest.of(b);
    return std::any_of(theirs.begin(), theirs.end(),
                       [&](PointId p) { return mine_[index(p)] == visit_; });
  }

  /// Leaves are visited nearest box first, and the search stops once no box left to visit is
  /// nearer than the best node: none of them can hold a nearer one.
  template <class InBand>
  std::uint32_t flood(std::uint32_t start, const Vec<2>& x, int target, InBand in_band) {
    begin(start);
    std::uint32_t best = MeshGraph::none;
    double best2 = std::numeric_limits<double>::infinity();
    while (!queue_.empty() && queue_.top().d2 <= best2) {
      const std::uint32_t a = queue_.top().leaf;
      queue_.pop();
      const std::uint32_t n = node_at(a, target);
      if (n != MeshGraph::none) {
        const double d2 = dist2<2>(x, graph_.xy[n]);
        if (d2 < best2 || (d2 == best2 && n < best)) {
          best2 = d2;
          best = n;
        }
      }
      // The new neighbours in the band, gathered branch-free: which ones are is unpredictable.
      const auto around = s_.adjacency.neighbours_of(a);
      if (gathered_.size() < around.size()) gathered_.resize(around.size());
      // Locals, not members: the stores below would make the compiler reload members.
      LeafState* const state = leaves_.data();
      std::uint32_t* const gathered = gathered_.data();
      const std::uint32_t visit = visit_;
      std::size_t count = 0;
      for (const auto& nb : around) {
        LeafState& leaf = state[nb.leaf];
        gathered[count] = nb.leaf;
        count += (leaf.stamp != visit) & in_band(nb.leaf, leaf);
        leaf.stamp = visit;
      }
      // A leaf farther than the best node so far would never be popped: best2 only decreases.
      for (std::size_t i = 0; i < count; ++i) {
        const std::uint32_t b = gathered_[i];
        if (!shares(b)) continue;
        const double d2 = min_dist2<2>(x, boxes_[b]);
        if (d2 > best2) continue;
        queue_.push({d2, b});
      }
    }
    return best;
  }

  std::uint32_t node_at(std::uint32_t leaf, int level) const {
    for (std::uint32_t i = node_begin_[leaf]; i < node_begin_[leaf + 1]; ++i)
      if (nodes_[i].first == level) return nodes_[i].second;
    return MeshGraph::none;
  }

  const ContourSetting& s_;
  const MeshGraph& graph_;
  std::vector<std::uint32_t> mine_;  ///< the start leaf's candidates in the current search
  std::uint32_t visit_ = 0;
  LeafQueue queue_;                      ///< leaves to visit by box distance^2 to x (or to m)
  std::vector<std::uint32_t> gathered_;  ///< neighbours of the leaf popped last
  std::vector<Box<2>> boxes_;
  std::vector<Bounds> bounds_;
  std::vector<LeafState> leaves_;
  std::vector<std::uint32_t> node_begin_;  ///< leaf i's nodes: nodes_[begin[i], begin[i+1])
  std::vector<std::pair<int, std::uint32_t>> nodes_;  ///< (level, node)
  std::vector<PointGrid> grids_;  ///< per level, merged first: the nodes node_at finds
};

}  // namespace

CorrespondenceSearch correspond(const ContourSetting& s, MeshGraph& graph) {
  CorrespondenceSearch result;
  FloodFill flood(s, graph);
  const int last = static_cast<int>(s.levels.size()) - 1;
  const auto level2 = [&](int k) { return s.levels[k] * s.levels[k]; };
  const PointSet<2>& points = s.field.points();
  const auto n_nodes = static_cast<std::uint32_t>(graph.size());
  std::vector<MeshEdge> found;
  found.reserve(n_nodes);  // about one per node; the nodes no node above chose add a few
  std::vector<char> has_child(n_nodes, 0);
  for (std::uint32_t n = 0; n < n_nodes; ++n) {
    const int k = graph.level_of[n];
    const Vec<2>& x = graph.xy[n];
    const std::uint32_t leaf = graph.leaf_of[n];
    int below = k - 1;
    double hi2 = 0;
    if (k == merged_level) {
      hi2 = std::numeric_limits<double>::infinity();
      for (const PointId p : s.nearest.of(leaf)) hi2 = std::min(hi2, dist2<2>(x, points[p]));
      below = 0;
      while (below < last && level2(below + 1) < hi2) ++below;
    }
    if (below < 0) continue;
    const std::uint32_t m = k == merged_level
                                ? flood.nearest_within(leaf, x, below, level2(below), hi2)
                                : flood.nearest_between(leaf, x, below, below, k);
    if (m == MeshGraph::none) {
      ++result.unmatched;
      continue;
    }
    found.push_back({m, n, EdgeKind::correspondence});
    if (k != merged_level) has_child[m] = 1;
  }
  // A node no node above chose is where the front thins: its own nearest node above makes a
  // shock, and finding none is a vanishing front.
  for (std::uint32_t n = 0; n < n_nodes; ++n) {
    const int k = graph.level_of[n];
    if (k == merged_level || k >= last || has_child[n]) continue;
    const std::uint32_t leaf = graph.leaf_of[n];
    std::uint32_t m = flood.nearest_between(leaf, graph.xy[n], k + 1, k, k + 1);
    // A front that vanishes before the next level ends at the merged region it collapses into.
    if (m == MeshGraph::none) m = flood.nearest_between(leaf, graph.xy[n], merged_level, k, k + 1);
    if (m == MeshGraph::none) {
      ++result.vanishing;
    } else {
      found.push_back({n, m, EdgeKind::correspondence});
    }
  }
  graph.edges.reserve(graph.edges.size() + found.size());
  for (const MeshEdge& e : found) graph.add_edge(e.a, e.b, e.kind);
  return result;
}

}  // namespace cdf
