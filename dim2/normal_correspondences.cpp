#include "dim2/normal_correspondences.h"

#include <algorithm>
#include <limits>
#include <numeric>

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

/// The flood fill of thesis Fig. 3.9, with a visit stamp per leaf so no search clears anything.
/// What a search reads of each leaf (box, bounds, nodes) sits in flat arrays in Morton order.
class FloodFill {
 public:
  FloodFill(const ContourSetting& s, const MeshGraph& graph)
      : s_(s),
        graph_(graph),
        stamp_(s.adjacency.size(), 0),
        mine_(s.field.points().size(), 0),
        node_begin_(s.adjacency.size() + 1, 0) {
    boxes_.reserve(s.adjacency.size());
    bounds_.reserve(s.adjacency.size());
    for (const NodeId id : s.adjacency.leaves()) {
      boxes_.push_back(s.field.tree().box(id));
      bounds_.push_back({s.field.dmin2(id), s.field.dmax2(id)});
    }
    for (std::uint32_t n = 0; n < graph.size(); ++n) ++node_begin_[graph.leaf_of[n] + 1];
    std::partial_sum(node_begin_.begin(), node_begin_.end(), node_begin_.begin());
    nodes_.resize(graph.size());
    std::vector<std::uint32_t> fill(node_begin_.begin(), node_begin_.end() - 1);
    for (std::uint32_t n = 0; n < graph.size(); ++n)
      nodes_[fill[graph.leaf_of[n]]++] = {graph.level_of[n], n};
  }

  /// The node of `target` nearest x (lowest number among ties) in the leaves reachable from
  /// `start`, or MeshGraph::none. Leaves are visited nearest box first, and the search stops once
  /// no box left to visit is nearer than the best node: none of them can hold a nearer one.
  std::uint32_t nearest(std::uint32_t start, const Vec<2>& x, int target, double lo2, double hi2) {
    ++visit_;
    for (const PointId p : s_.nearest.of(start)) mine_[index(p)] = visit_;
    const auto shares = [&](std::span<const PointId> theirs) {
      return std::any_of(theirs.begin(), theirs.end(),
                         [&](PointId p) { return mine_[index(p)] == visit_; });
    };
    queue_.clear();
    queue_.push({0.0, start});
    stamp_[start] = visit_;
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
      std::size_t count = 0;
      for (const auto& nb : around) {
        const Bounds& leaf = bounds_[nb.leaf];
        gathered_[count] = nb.leaf;
        count += (stamp_[nb.leaf] != visit_) & (leaf.dmin2 <= hi2) & (lo2 <= leaf.dmax2);
        stamp_[nb.leaf] = visit_;
      }
      // A leaf farther than the best node so far would never be popped: best2 only decreases.
      for (std::size_t i = 0; i < count; ++i) {
        const std::uint32_t b = gathered_[i];
        if (!shares(s_.nearest.of(b))) continue;
        const double d2 = min_dist2<2>(x, boxes_[b]);
        if (d2 > best2) continue;
        queue_.push({d2, b});
      }
    }
    return best;
  }

 private:
  struct Bounds {
    double dmin2, dmax2;
  };

  std::uint32_t node_at(std::uint32_t leaf, int level) const {
    for (std::uint32_t i = node_begin_[leaf]; i < node_begin_[leaf + 1]; ++i)
      if (nodes_[i].first == level) return nodes_[i].second;
    return MeshGraph::none;
  }

  const ContourSetting& s_;
  const MeshGraph& graph_;
  std::vector<std::uint32_t> stamp_;  ///< leaves seen in the current search
  std::vector<std::uint32_t> mine_;   ///< the start leaf's candidates in the current search
  std::uint32_t visit_ = 0;
  LeafQueue queue_;                      ///< leaves to visit by box distance^2 to x
  std::vector<std::uint32_t> gathered_;  ///< neighbours of the leaf popped last
  std::vector<Box<2>> boxes_;
  std::vector<Bounds> bounds_;  ///< apart from the boxes: the neighbour loop reads only these
  std::vector<std::uint32_t> node_begin_;  ///< leaf i's nodes: nodes_[begin[i], begin[i+1])
  std::vector<std::pair<int, std::uint32_t>> nodes_;  ///< (level, node)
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
  std::vector<char> has_child(n_nodes, 0);
  for (std::uint32_t n = 0; n < n_nodes; ++n) {
    const int k = graph.level_of[n];
    const Vec<2>& x = graph.xy[n];
    const std::uint32_t leaf = graph.leaf_of[n];
    int below = k - 1;
    double hi2 = below >= 0 ? level2(k) : 0;
    if (k == merged_level) {
      hi2 = std::numeric_limits<double>::infinity();
      for (const PointId p : s.nearest.of(leaf)) hi2 = std::min(hi2, dist2<2>(x, points[p]));
      below = 0;
      while (below < last && level2(below + 1) < hi2) ++below;
    }
    if (below < 0) continue;
    const std::uint32_t m = flood.nearest(leaf, x, below, level2(below), hi2);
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
    std::uint32_t m = flood.nearest(leaf, graph.xy[n], k + 1, level2(k), level2(k + 1));
    // A front that vanishes before the next level ends at the merged region it collapses into.
    if (m == MeshGraph::none)
      m = flood.nearest(leaf, graph.xy[n], merged_level, level2(k), level2(k + 1));
    if (m == MeshGraph::none) {
      ++result.vanishing;
    } else {
      found.push_back({n, m, EdgeKind::correspondence});
    }
  }
  for (const MeshEdge& e : found) graph.add_edge(e.a, e.b, e.kind);
  return result;
}

}  // namespace cdf
