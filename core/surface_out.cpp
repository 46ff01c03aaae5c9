#include "core/surface_out.h"

#include <algorithm>
#include <deque>

#include "core/errors.h"
#include "core/neighbours.h"

namespace cdf {
namespace {

/// The leaves, their all-neighbour lists and the points each holds, indexed by leaf rank.
template <int D>
struct LeafGraph {
  std::vector<NodeId> leaves;
  std::vector<std::uint32_t> rank;  ///< per node: its leaf rank
  std::vector<std::uint32_t> adjacency_begin;
  std::vector<std::uint32_t> adjacency;  ///< leaf ranks
  std::vector<std::uint32_t> points_begin;
  std::vector<PointId> points;       ///< by leaf: the points whose clamped position it contains
  std::vector<std::uint32_t> below;  ///< per node: how many points its subtree holds

  LeafGraph(const Tree<D>& tree, const PointSet<D>& pts) : leaves(tree.leaves()) {
    rank.assign(tree.size(), 0);
    for (std::size_t r = 0; r < leaves.size(); ++r) rank[index(leaves[r])] = std::uint32_t(r);
    std::vector<NodeId> around;
    adjacency_begin.push_back(0);
    for (NodeId leaf : leaves) {
      around.clear();
      neighbours(tree, leaf, Neighbourhood::all, around);
      for (NodeId m : around) adjacency.push_back(rank[index(m)]);
      adjacency_begin.push_back(std::uint32_t(adjacency.size()));
    }
    // Counting sort of points by leaf keeps each leaf's points ascending.
    std::vector<std::uint32_t> home(pts.size());
    points_begin.assign(leaves.size() + 1, 0);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      home[i] = rank[index(tree.locate(pts[PointId(i)]))];
      ++points_begin[home[i] + 1];
    }
    for (std::size_t r = 0; r < leaves.size(); ++r) points_begin[r + 1] += points_begin[r];
    points.resize(pts.size());
    std::vector<std::uint32_t> fill(points_begin.begin(), points_begin.end() - 1);
    for (std::size_t i = 0; i < pts.size(); ++i) points[fill[home[i]]++] = PointId(i);
    below.assign(tree.size(), 0);
    for (std::size_t k = tree.size(); k-- > 0;) {
      const Node<D>& n = tree.node(NodeId(k));
      if (n.is_leaf()) {
        below[k] = static_cast<std::uint32_t>(held(rank[k]).size());
        continue;
      }
      for (int c = 0; c < Dim<D>::children; ++c) below[k] += below[n.first_child + c];
    }
  }

  std::span<const std::uint32_t> around(std::uint32_t r) const {
    return {adjacency.data() + adjacency_begin[r], adjacency_begin[r + 1] - adjacency_begin[r]};
  }
  std::span<const PointId> held(std::uint32_t r) const {
    return {points.data() + points_begin[r], points_begin[r + 1] - points_begin[r]};
  }
};

}  // namespace

template <int D>
Field<D> compute_surface_out(const PointSet<D>& points, Tree<D> tree, int subsamples) {
  if (points.empty()) throw InputError("the point set is empty");
  Field<D> field(points, std::move(tree), subsamples);
  const Tree<D>& t = field.tree();
  const LeafGraph<D> graph(t, points);
  CellEvaluator<D> evaluator(points, t, subsamples);
  const std::size_t n = graph.leaves.size();

  // Phase 1: propagation. Each leaf keeps one point and its farthest-corner distance, an upper
  // bound of dmax2; a neighbour takes the point when it lowers its own bound and passes it on.
  // Bounds only fall, over finitely many points, so the queue empties.
  std::vector<Box<D>> boxes(n);
  for (std::uint32_t r = 0; r < n; ++r) boxes[r] = t.box(graph.leaves[r]);
  std::vector<PointId> witness(n, PointId(0));
  std::vector<double> bound(n, std::numeric_limits<double>::infinity());
  std::vector<char> queued(n, 0);
  std::deque<std::uint32_t> queue;
  for (std::uint32_t r = 0; r < n; ++r) {
    for (const PointId p : graph.held(r)) {
      const double d = max_dist2<D>(points[p], boxes[r]);
      if (d < bound[r]) {
        bound[r] = d;
        witness[r] = p;
      }
    }
    if (!graph.held(r).empty()) {
      queue.push_back(r);
      queued[r] = 1;
    }
  }
  while (!queue.empty()) {
    const std::uint32_t r = queue.front();
    queue.pop_front();
    queued[r] = 0;
    for (std::uint32_t m : graph.around(r)) {
      const double d = max_dist2<D>(points[witness[r]], boxes[m]);
      if (!(d < bound[m])) continue;
      bound[m] = d;
      witness[m] = witness[r];
      if (!queued[m]) {
        queue.push_back(m);
        queued[m] = 1;
      }
    }
  }

  // Phase 2: completion from every point within the phase-1 bound, by a walk down the tree that
  // skips subtrees without points or out of reach. A point outside the root is held by the leaf
  // of its clamped position, which is no farther from any cell. The slack covers rounding.
  std::vector<NodeId> stack;
  std::vector<PointId> gathered, result;
  for (std::uint32_t r = 0; r < n; ++r) {
    const Box<D>& home = boxes[r];
    const double reach = bound[r] * (1 + 1e-9);
    gathered.clear();
    stack.assign(1, Tree<D>::root());
    while (!stack.empty()) {
      const NodeId q = stack.back();
      stack.pop_back();
      if (graph.below[index(q)] == 0 || box_dist2(t.box(q), home) > reach) continue;
      if (t.is_leaf(q)) {
        const auto held = graph.held(graph.rank[index(q)]);
        gathered.insert(gathered.end(), held.begin(), held.end());
        continue;
      }
      for (int k = 0; k < Dim<D>::children; ++k) stack.push_back(t.child(q, k));
    }
    // The bounds are minima, so the gathering order does not change them; the (shorter) result
    // is sorted instead of what was gathered.
    result.clear();
    const CellBounds b = evaluator.evaluate(t.node(graph.leaves[r]), gathered, result);
    std::sort(result.begin(), result.end());
    field.assign(graph.leaves[r], b, result);
  }
  field.finish();
  return field;
}

template Field<2> compute_surface_out(const PointSet<2>&, Tree<2>, int);
template Field<3> compute_surface_out(const PointSet<3>&, Tree<3>, int);

}  // namespace cdf
