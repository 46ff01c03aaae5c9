#include "dim2/normal_correspondences.h"

#include <algorithm>
#include <functional>
#include <limits>

namespace cdf {
namespace {

/// The flood fill of thesis Fig. 3.9, with a visit stamp per leaf so no search clears anything.
class FloodFill {
 public:
  FloodFill(const ContourSetting& s, const MeshGraph& graph)
      : s_(s), graph_(graph), stamp_(s.adjacency.size(), 0), mine_(s.field.points().size(), 0) {}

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
    const Tree<2>& tree = s_.field.tree();
    heap_.clear();
    heap_.push_back({0.0, start});
    stamp_[start] = visit_;
    std::uint32_t best = MeshGraph::none;
    double best2 = std::numeric_limits<double>::infinity();
    while (!heap_.empty() && heap_.front().first <= best2) {
      std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
      const std::uint32_t a = heap_.back().second;
      heap_.pop_back();
      const std::uint32_t n = graph_.node_at(a, target);
      if (n != MeshGraph::none) {
        const double d2 = dist2<2>(x, graph_.xy[n]);
        if (d2 < best2 || (d2 == best2 && n < best)) {
          best2 = d2;
          best = n;
        }
      }
      for (const auto& nb : s_.adjacency.neighbours_of(a)) {
        if (stamp_[nb.leaf] == visit_) continue;
        stamp_[nb.leaf] = visit_;
        const NodeId id = s_.adjacency.leaf(nb.leaf);
        if (s_.field.dmin2(id) <= hi2 && lo2 <= s_.field.dmax2(id) &&
            shares(s_.nearest.of(nb.leaf))) {
          heap_.push_back({min_dist2<2>(x, tree.box(id)), nb.leaf});
          std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
        }
      }
    }
    return best;
  }

 private:
  const ContourSetting& s_;
  const MeshGraph& graph_;
  std::vector<std::uint32_t> stamp_;  ///< leaves seen in the current search
  std::vector<std::uint32_t> mine_;   ///< the start leaf's candidates in the current search
  std::uint32_t visit_ = 0;
  std::vector<std::pair<double, std::uint32_t>> heap_;  ///< (box distance^2 to x, leaf)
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
