#include "dim2/nested_components.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>
#include <span>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/disjoint_sets.h"
#include "dim2/edge_grid.h"
#include "dim2/planar_subdivision.h"
#include "dim2/point_grid.h"
#include "dim2/segment_conflict.h"

namespace cdf {
namespace {

constexpr std::size_t max_bridge_tries = 64;

/// The live edges of each component, by the component of their first end.
class EdgesByComponent {
 public:
  EdgesByComponent(const HalfEdgeFaces& graph, DisjointSets& components)
      : begin_(graph.xy().size() + 1, 0) {
    const std::vector<MeshEdge>& edges = graph.edges();
    for (std::uint32_t e = 0; e < edges.size(); ++e)
      if (graph.alive(e)) ++begin_[components.find(edges[e].a) + 1];
    std::partial_sum(begin_.begin(), begin_.end(), begin_.begin());
    edges_.resize(begin_.back());
    std::vector<std::uint32_t> fill(begin_.begin(), begin_.end() - 1);
    for (std::uint32_t e = 0; e < edges.size(); ++e)
      if (graph.alive(e)) edges_[fill[components.find(edges[e].a)]++] = e;
  }
  std::span<const std::uint32_t> of(std::uint32_t root) const {
    return {edges_.data() + begin_[root], begin_[root + 1] - begin_[root]};
  }

 private:
  std::vector<std::uint32_t> begin_, edges_;
};

/// One joining pass: its faces' rings, grids and targets are built as the islands need them.
class Joining {
 public:
  static constexpr std::uint32_t none = HalfEdgeFaces::none;

  explicit Joining(HalfEdgeFaces& graph) : graph_(graph), xy_(graph.xy()) {}

  JoiningPass run(bool join);

 private:
  /// Face f's nodes, walked once.
  std::span<const std::uint32_t> ring(std::uint32_t f) {
    const auto [at, fresh] = rings_.try_emplace(f);
    if (fresh) graph_.append_face_nodes(f, at->second);
    return at->second;
  }

  /// Winding number of the ring about q, exactly; q is on no ring edge.
  bool inside(std::span<const std::uint32_t> ring, const Vec<2>& q) const {
    int turns = 0;
    for (std::size_t i = 0; i < ring.size(); ++i)
      turns += winding(xy_[ring[i]], xy_[ring[(i + 1) % ring.size()]], q);
    return turns != 0;
  }

  /// A bridge inside face f can only conflict with an edge of f's ring or of a component
  /// nested in f (reaching any other edge crosses one of those first): one grid per face.
  EdgeGrid& grid_in(std::uint32_t f) {
    const auto found = grids_.find(f);
    if (found != grids_.end()) return found->second;
    std::vector<std::uint32_t> cycles{f};
    cycles.insert(cycles.end(), nested_in_[f].begin(), nested_in_[f].end());
    std::size_t count = 0;
    for (const std::uint32_t c : cycles) count += graph_.face_size(c);
    EdgeGrid& grid = grids_.try_emplace(f, graph_.face_box(f), 0.0, count).first->second;
    for (const std::uint32_t c : cycles)
      graph_.for_each_half_edge(c, [&](std::uint32_t h) {
        grid.insert(h / 2, xy_[graph_.origin(h)], xy_[graph_.dest(h)]);
      });
    return grid;
  }

  /// Joins the component of outer face o to face `around` among the `tries` nearest pairs. A
  /// bridge's far end is a node of the ring, or of an island joined to it in this pass: a
  /// bridge that crosses nothing ends on the face it starts in, whichever of the two.
  bool join_on(std::uint32_t o, std::uint32_t around, std::size_t tries, double& reach2) {
    const std::vector<std::uint32_t> island = graph_.face_nodes(o);
    PointGrid& near = targets_.try_emplace(around, xy_, ring(around)).first->second;
    if (!bridge_twice(island, near, grid_in(around), tries, reach2)) return false;
    for (const std::uint32_t u : island) near.insert(u);
    return true;
  }

  bool visible(EdgeGrid& grid, std::uint32_t u, std::uint32_t w) const {
    return !grid.any_near(xy_[u], xy_[w], [&](std::uint32_t f) {
      const MeshEdge& e = graph_.edges()[f];
      return graph_.alive(f) && segments_conflict(xy_[u], xy_[w], xy_[e.a], xy_[e.b]);
    });
  }

  bool bridge_twice(std::span<const std::uint32_t> island, const PointGrid& around, EdgeGrid& grid,
                    std::size_t tries, double& reach2);

  HalfEdgeFaces& graph_;
  const std::vector<Vec<2>>& xy_;
  JoiningPass pass_;
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> rings_;      // by face
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> nested_in_;  // by face around
  std::unordered_map<std::uint32_t, EdgeGrid> grids_;                        // by face around
  std::unordered_map<std::uint32_t, PointGrid> targets_;                     // by face around
};

JoiningPass Joining::run(bool join) {
  const std::uint32_t faces = graph_.face_count();
  std::size_t unbounded = 0;
  for (std::uint32_t f = 0; f < faces; ++f) unbounded += !graph_.bounded(f);
  if (unbounded < 2) return pass_;  // one component
  const std::vector<MeshEdge>& edges = graph_.edges();
  DisjointSets components(xy_.size());
  for (std::uint32_t e = 0; e < edges.size(); ++e)
    if (graph_.alive(e)) components.join_under(edges[e].b, edges[e].a);
  std::vector<std::uint32_t> outer;  // the outer face of each component, by its root
  std::vector<std::uint32_t> component_of_face(faces);
  for (std::uint32_t f = 0; f < faces; ++f) {
    component_of_face[f] = components.find(graph_.origin(graph_.face_first(f)));
    if (!graph_.bounded(f)) outer.push_back(f);
  }
  // Each component's outer face has the innermost bounded face of another around its first
  // node, if any (lowest number among equal areas). The faces look for the few first nodes in
  // their boxes: boxes registered in a grid's cells cost their area, which for the long fans
  // to a far level is most of the grid each. Rings are walked only for the faces whose box
  // holds an island.
  std::vector<std::uint32_t> firsts, outer_at(xy_.size(), none);
  for (std::uint32_t k = 0; k < outer.size(); ++k) {
    firsts.push_back(graph_.origin(graph_.face_first(outer[k])));
    assert(outer_at[firsts.back()] == none);  // components share no node
    outer_at[firsts.back()] = k;
  }
  const PointGrid islands(xy_, firsts);
  const Box<2> reach = Box<2>::around(xy_, firsts);
  std::vector<std::uint32_t> around(outer.size(), none);
  std::vector<double> around_area(outer.size(), HUGE_VAL);
  for (std::uint32_t f = 0; f < faces; ++f) {
    const Box<2>& box = graph_.face_box(f);
    if (!graph_.bounded(f) || !boxes_meet(box.lo, box.hi, reach.lo, reach.hi)) continue;
    islands.for_each_near(box, [&](std::uint32_t node) {
      const std::uint32_t k = outer_at[node];
      const Vec<2>& q = xy_[node];
      if (component_of_face[f] == component_of_face[outer[k]]) return;
      if (!within_box(q, box.lo, box.hi) || !inside(ring(f), q)) return;
      const double a = ring_area(xy_, ring(f));
      if (a < around_area[k]) {
        around_area[k] = a;
        around[k] = f;
      }
    });
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> nested;  // (outer face, face around)
  for (std::uint32_t k = 0; k < outer.size(); ++k) {
    if (around[k] == none) continue;
    nested.emplace_back(outer[k], around[k]);
    nested_in_[around[k]].push_back(outer[k]);
  }
  pass_.nested = nested.size();
  struct Waiting {
    std::uint32_t o, around;
    double reach2;  ///< the squared length of the farthest pair tried
  };
  std::vector<Waiting> stranded;                               // not joined this pass
  std::vector<std::pair<std::uint32_t, std::uint32_t>> fresh;  // joined, not yet followed up
  std::unordered_map<std::uint32_t, std::vector<std::size_t>> waiting_in;  // by face around
  for (const auto& [o, around] : nested) {
    double reach2 = HUGE_VAL;
    if (join && join_on(o, around, max_bridge_tries, reach2)) {
      fresh.emplace_back(o, around);
      continue;
    }
    waiting_in[around].push_back(stranded.size());
    stranded.push_back({o, around, reach2});
  }
  // New targets change an island's nearest pairs only within its farthest pair tried (new
  // bridges only block more): those islands are tried again at once, so that a nest of
  // walled-in components is joined layer by layer in one pass.
  bool joined = !fresh.empty();
  while (!fresh.empty()) {
    const auto [j, around] = fresh.back();
    fresh.pop_back();
    for (const std::size_t i : waiting_in[around]) {
      Waiting& w = stranded[i];
      if (w.o == none || box_dist2<2>(graph_.face_box(w.o), graph_.face_box(j)) > w.reach2)
        continue;
      if (join_on(w.o, around, max_bridge_tries, w.reach2)) {
        fresh.emplace_back(w.o, around);
        w.o = none;
      }
    }
  }
  std::erase_if(stranded, [](const Waiting& w) { return w.o == none; });
  // A component walled in by others may reach one joined in this pass once the faces are
  // traced again. When no nearest pair joined anything, ever more pairs are tried, all of
  // them at last, so that a component is removed only when no two bridges reach it.
  const auto join_on_any_pair = [&](std::uint32_t o, std::uint32_t around) {
    const std::size_t all = graph_.face_size(o) * ring(around).size();
    for (std::size_t tries = 4 * max_bridge_tries;; tries *= 4) {
      double reach2 = HUGE_VAL;
      if (join_on(o, around, tries, reach2)) return true;
      if (tries >= all) return false;
    }
  };
  if (!joined && join)
    for (const Waiting& w : stranded) joined |= join_on_any_pair(w.o, w.around);
  if (joined) return pass_;
  const EdgesByComponent edges_of(graph_, components);
  for (const Waiting& w : stranded) {
    for (const std::uint32_t e : edges_of.of(component_of_face[w.o])) {
      if (!graph_.alive(e)) continue;
      graph_.kill(e);
      ++pass_.removed;
    }
  }
  return pass_;
}

/// Joins the island to the ring around it by the two shortest edges that cross nothing
/// and share no end, among the `tries` nearest pairs of island nodes and `around`'s; `reach2` is
/// set to the squared length of the farthest pair tried (infinite if that was every pair).
bool Joining::bridge_twice(std::span<const std::uint32_t> island, const PointGrid& around,
                           EdgeGrid& grid, std::size_t tries, double& reach2) {
  // A pass tries only the nearest pairs first: a component none of them joins may wait for
  // the next pass, when the components walling it in may have joined (testing every pair of
  // island and ring made a 128 x 128 checkerboard take minutes). The nearest pairs overall
  // are among each island node's nearest ring nodes.
  // Once that many pairs are known, a node's search stops at the farthest of them.
  std::vector<std::tuple<double, std::uint32_t, std::uint32_t>> pairs;
  std::vector<PointGrid::Hit> hits;
  double within2 = HUGE_VAL;
  for (const std::uint32_t u : island) {
    around.nearest(
        xy_[u], tries, hits, [](std::uint32_t) { return true; }, within2);
    for (const auto& [d2, w] : hits) pairs.emplace_back(d2, u, w);
    if (pairs.size() < tries) continue;
    std::nth_element(pairs.begin(), pairs.begin() + tries - 1, pairs.end());
    pairs.resize(tries);
    within2 = std::get<0>(pairs.back());
  }
  std::sort(pairs.begin(), pairs.end());
  reach2 = within2;
  std::uint32_t first = none;
  for (const auto& [d2, u, w] : pairs) {
    if (first != none && (graph_.edges()[first].a == u || graph_.edges()[first].b == w)) continue;
    if (!visible(grid, u, w)) continue;
    const std::uint32_t e = graph_.add_edge({u, w, EdgeKind::joining});
    grid.insert(e, xy_[u], xy_[w]);
    if (first != none) {
      pass_.added += 2;
      return true;
    }
    first = e;
  }
  if (first != none) graph_.take_back(first);
  return false;
}

}  // namespace

JoiningPass join_nested_components(HalfEdgeFaces& graph, bool join) {
  return Joining(graph).run(join);
}

}  // namespace cdf
