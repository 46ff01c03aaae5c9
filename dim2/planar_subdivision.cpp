#include "dim2/planar_subdivision.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>
#include <span>
#include <tuple>
#include <utility>

#include "core/radix_sort.h"
#include "core/robust_predicates.h"
#include "dim2/crossing_free.h"
#include "dim2/half_edge_faces.h"
#include "dim2/nested_components.h"
#include "dim2/segment_conflict.h"

namespace cdf {
namespace {

constexpr std::uint32_t none = HalfEdgeFaces::none;
constexpr int max_stalled_joining_passes = 16;
/// Below this sine of a corner's angle, the corner is a sliver: far below any angle the meshing
/// makes (its smallest are around 1e-3), far above what rounding leaves of collinear nodes.
constexpr double sliver_sine = 1e-9;

/// Orders edges by (a, b, kind): bucketed by a in one counting pass, each node's few edges then
/// sorted by (b, kind); a general sort of all edges was the subdivision's largest cost.
void sort_by_ends(std::vector<MeshEdge>& edges, std::size_t nodes) {
  std::vector<std::uint32_t> begin(nodes + 1, 0);
  for (const MeshEdge& e : edges) ++begin[e.a + 1];
  std::partial_sum(begin.begin(), begin.end(), begin.begin());
  std::vector<MeshEdge> sorted(edges.size());
  std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1);
  for (const MeshEdge& e : edges) sorted[fill[e.a]++] = e;
  const auto by_far_end = [](const MeshEdge& e, const MeshEdge& f) {
    return std::tie(e.b, e.kind) < std::tie(f.b, f.kind);
  };
  for (std::size_t v = 0; v < nodes; ++v)
    std::sort(sorted.begin() + begin[v], sorted.begin() + begin[v + 1], by_far_end);
  edges = std::move(sorted);
}

/// Nodes at equal coordinates become one, the lowest level (merged last) representing them;
/// duplicate edges keep their strongest kind. Returns which nodes represent their coordinates.
std::vector<char> merge_coincident(const std::vector<Vec<2>>& xy, const std::vector<int>& level,
                                   std::vector<MeshEdge>& edges, Repairs& repairs) {
  // The representative of equal coordinates is the node of lowest level (merged nodes last),
  // then lowest number: found in one pass over an open-addressing table of coordinates.
  int after_levels = 1;
  for (const int l : level) after_levels = std::max(after_levels, l + 1);
  const auto rank = [&](std::uint32_t n) {
    return std::pair(level[n] == merged_level ? after_levels : level[n], n);
  };
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v + 0.0); };  // -0 is +0
  const std::size_t mask = std::bit_ceil(2 * xy.size() + 1) - 1;
  std::vector<std::uint32_t> slot(mask + 1, none), to(xy.size());
  for (std::uint32_t n = 0; n < xy.size(); ++n) {
    std::uint64_t h = bits(xy[n].x()) * 0x9E3779B97F4A7C15ull ^ bits(xy[n].y());
    h = (h ^ (h >> 29)) * 0xBF58476D1CE4E5B9ull;
    std::size_t i = (h ^ (h >> 32)) & mask;
    while (slot[i] != none && xy[slot[i]] != xy[n]) i = (i + 1) & mask;
    if (slot[i] == none || rank(n) < rank(slot[i])) slot[i] = n;
    to[n] = static_cast<std::uint32_t>(i);  // the slot, for now
  }
  std::vector<char> representative(xy.size());
  for (std::uint32_t n = 0; n < xy.size(); ++n) {
    to[n] = slot[to[n]];
    representative[n] = to[n] == n;
    if (to[n] != n) ++repairs.coincident;
  }
  for (MeshEdge& e : edges) {
    e.a = to[e.a];
    e.b = to[e.b];
    if (e.a > e.b) std::swap(e.a, e.b);
  }
  std::erase_if(edges, [](const MeshEdge& e) { return e.a == e.b; });
  sort_by_ends(edges, xy.size());
  edges.erase(
      std::unique(edges.begin(), edges.end(),
                  [](const MeshEdge& e, const MeshEdge& f) { return e.a == f.a && e.b == f.b; }),
      edges.end());
  return representative;
}

/// Which edges are kept: each, strongest kind and then shortest first, unless it conflicts
/// with one kept.
std::vector<char> drop_crossings(const std::vector<Vec<2>>& xy, const std::vector<MeshEdge>& edges,
                                 Repairs& repairs) {
  // By kind, then length, then number: stable passes by length and then by kind.
  std::vector<std::uint32_t> order(edges.size());
  std::iota(order.begin(), order.end(), 0u);
  std::vector<std::uint64_t> key(edges.size());
  for (std::uint32_t e = 0; e < edges.size(); ++e)
    key[e] = order_key(dist2<2>(xy[edges[e].a], xy[edges[e].b]));
  stable_sort_by(order, key);
  for (std::uint32_t e = 0; e < edges.size(); ++e) key[e] = std::uint64_t(edges[e].kind);
  stable_sort_by(order, key);
  std::vector<Segment> by_priority;
  by_priority.reserve(order.size());
  for (const std::uint32_t e : order)
    by_priority.push_back({xy[edges[e].a], xy[edges[e].b], edges[e].a, edges[e].b});
  const std::vector<char> kept = keep_crossing_free(by_priority);
  std::vector<char> alive(edges.size(), 0);
  for (std::uint32_t rank = 0; rank < order.size(); ++rank) {
    if (kept[rank]) {
      alive[order[rank]] = 1;
    } else {
      ++repairs.crossing;
    }
  }
  return alive;
}

/// The repair loop: after the merges and the crossings, hanging edges, bridges, pinches and
/// slivers are removed and nested components joined until the faces are simple polygons.
class Subdivision {
 public:
  Subdivision(const std::vector<Vec<2>>& xy, std::vector<MeshEdge> edges, std::vector<char> alive,
              const Repairs& repairs)
      : graph_(xy, std::move(edges), std::move(alive)), repairs_(repairs) {}

  /// The repaired graph, its faces traced and numbered.
  const HalfEdgeFaces& run() {
    // Every pass removes edges, except a join of nested components. A joining pass that finds
    // fewer nested components than any before has made progress (deep nestings are joined a
    // layer or two a pass); after a few passes without, nested components are removed instead
    // of joined, so the loop ends whatever the input, even if repairs undo joins.
    std::size_t fewest_nested = SIZE_MAX;
    for (int stalled = 0;;) {
      graph_.update();
      repairs_.hanging += graph_.remove_hanging();
      graph_.trace_faces();
      if (remove_bridges() || remove_pinches()) continue;
      graph_.number_faces();
      const JoiningPass pass = join_nested_components(graph_, stalled < max_stalled_joining_passes);
      repairs_.hole += pass.added;
      repairs_.island += pass.removed;
      if (!pass.changed()) break;
      stalled = pass.nested < fewest_nested ? 0 : stalled + 1;
      fewest_nested = std::min(fewest_nested, pass.nested);
    }
    return graph_;
  }

  const Repairs& repairs() const { return repairs_; }

 private:
  std::uint32_t origin(std::uint32_t h) const { return graph_.origin(h); }
  std::uint32_t dest(std::uint32_t h) const { return graph_.dest(h); }
  const Vec<2>& xy(std::uint32_t v) const { return graph_.xy()[v]; }
  double length2(std::uint32_t e) const {
    return dist2<2>(xy(graph_.edges()[e].a), xy(graph_.edges()[e].b));
  }

  /// The edges with the same face on both sides, found by the last trace's walks: only faces
  /// walked again can have one, as every face that lost an edge was walked again.
  bool remove_bridges() {
    for (const std::uint32_t e : graph_.bridges()) graph_.kill(e);
    repairs_.bridge += graph_.bridges().size();
    return !graph_.bridges().empty();
  }

  /// The weaker an edge, the sooner a pinch removes it; joins made for nested components go
  /// last, so a pinch never undoes one.
  int pinch_rank(std::uint32_t e) const {
    const EdgeKind kind = graph_.edges()[e].kind;
    return kind == EdgeKind::joining ? -1 : static_cast<int>(kind);
  }

  /// The longer edge at a node where a face's boundary turns back on itself within a rounding
  /// (an angle below sliver_sine), from half-edge h into the node and `out`, h's next, out of
  /// it; `none` if the angle is larger or the longer edge joins a nested component.
  std::uint32_t sliver_edge(std::uint32_t h, std::uint32_t out) const {
    const Vec<2>& v = xy(dest(h));
    const Vec<2> back = xy(origin(h)) - v, ahead = xy(dest(out)) - v;
    const double cross = ahead.x() * back.y() - ahead.y() * back.x();
    const double back2 = back.squaredNorm(), ahead2 = ahead.squaredNorm();
    // Squared, so no root: most corners fail the first test, and only slivers reach orient.
    if (cross * cross > sliver_sine * sliver_sine * ahead2 * back2 || ahead.dot(back) <= 0 ||
        orient(v, xy(dest(out)), xy(origin(h))) <= 0)
      return none;
    const std::uint32_t longer = ahead2 > back2 ? out / 2 : h / 2;
    return graph_.edges()[longer].kind == EdgeKind::joining ? none : longer;
  }

  /// Removes, in every bounded face that meets itself at a node, the weakest edge there, and in
  /// every other bounded face with a sliver corner (two edges at an angle too small to be
  /// anything but rounding: a node within a rounding of the other edge), the longer of them,
  /// which joins the sliver to the face beyond. Each face's choice depends on the traced faces
  /// only, so the faces' order does not matter; the faces to check are those walked since the
  /// last call that are still traced.
  bool remove_pinches() {
    bool any = false;
    seen_.resize(graph_.xy().size(), 0);
    for (const std::uint32_t f : graph_.walked_faces()) {
      if (!graph_.face_alive(f) || !graph_.bounded(f)) continue;
      const std::uint32_t walk = ++walks_;
      const std::uint32_t h0 = graph_.face_first(f);
      std::uint32_t h = h0, pinch = none, sliver = none;
      do {
        if (seen_[origin(h)] == walk) {
          pinch = origin(h);
          break;
        }
        seen_[origin(h)] = walk;
        const std::uint32_t out = graph_.next(h);
        if (sliver == none) sliver = sliver_edge(h, out);
        h = out;
      } while (h != h0);
      if (pinch == none && sliver == none) continue;
      if (pinch == none) {
        if (graph_.alive(sliver)) {
          graph_.kill(sliver);
          ++repairs_.sliver;
          any = true;
        }
        continue;
      }
      std::uint32_t worst = none;
      graph_.for_each_half_edge(f, [&](std::uint32_t g) {
        if (origin(g) != pinch && dest(g) != pinch) return;
        const std::uint32_t e = g / 2;
        if (worst == none || std::make_tuple(pinch_rank(e), length2(e)) >
                                 std::make_tuple(pinch_rank(worst), length2(worst)))
          worst = e;
      });
      if (graph_.alive(worst)) {
        graph_.kill(worst);
        ++repairs_.pinch;
        any = true;
      }
    }
    graph_.forget_walked_faces();
    return any;
  }

  HalfEdgeFaces graph_;
  Repairs repairs_;
  std::vector<std::uint32_t> seen_;  ///< per node, the last pinch walk that met it
  std::uint32_t walks_ = 0;
};

/// The mesh of the repaired graph: nodes numbered as live edges first reach them, the bounded
/// faces as polygons.
PolygonMesh mesh_of(const HalfEdgeFaces& graph, const std::vector<int>& level,
                    const std::vector<char>& representative, const Repairs& repairs) {
  const std::vector<Vec<2>>& xy = graph.xy();
  const std::vector<MeshEdge>& edges = graph.edges();
  PolygonMesh mesh;
  // By selects: whether an end is new is unpredictable. `reached` is written at `count` for
  // every end, so it has one spare slot.
  std::vector<std::uint32_t> number(xy.size(), none), reached(xy.size() + 1);
  std::uint32_t count = 0;
  std::size_t live = 0;
  for (std::uint32_t e = 0; e < edges.size(); ++e) {
    if (!graph.alive(e)) continue;
    ++live;
    for (const std::uint32_t v : {edges[e].a, edges[e].b}) {
      const bool fresh = number[v] == none;
      number[v] = fresh ? count : number[v];
      reached[count] = v;
      count += fresh;
    }
  }
  mesh.nodes.reserve(count);
  mesh.levels.reserve(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    mesh.nodes.push_back(xy[reached[i]]);
    mesh.levels.push_back(level[reached[i]]);
  }
  mesh.repairs = repairs;
  for (std::uint32_t v = 0; v < xy.size(); ++v)
    if (representative[v] && number[v] == none) ++mesh.repairs.isolated;
  // Every live edge borders bounded faces on at most two sides: room for all, grown never.
  mesh.edges.reserve(live);
  mesh.polygon_nodes.reserve(2 * live);
  mesh.polygon_begin.reserve(graph.face_count() + 1);
  for (std::uint32_t e = 0; e < edges.size(); ++e) {
    if (!graph.alive(e)) continue;
    std::uint32_t a = number[edges[e].a], b = number[edges[e].b];
    if (a > b) std::swap(a, b);
    mesh.edges.push_back({a, b, edges[e].kind});
  }
  sort_by_ends(mesh.edges, mesh.nodes.size());
  mesh.polygon_begin.push_back(0);
  for (std::uint32_t f = 0; f < graph.face_count(); ++f) {
    if (!graph.bounded(f)) continue;
    const std::size_t first = mesh.polygon_nodes.size();
    graph.append_face_nodes(f, mesh.polygon_nodes);
    for (std::size_t i = first; i < mesh.polygon_nodes.size(); ++i)
      mesh.polygon_nodes[i] = number[mesh.polygon_nodes[i]];
    mesh.polygon_begin.push_back(static_cast<std::uint32_t>(mesh.polygon_nodes.size()));
  }
  return mesh;
}

}  // namespace

int winding(const Vec<2>& a, const Vec<2>& b, const Vec<2>& q) {
  if (a.y() <= q.y() && q.y() < b.y() && orient(a, b, q) > 0) return 1;
  if (b.y() <= q.y() && q.y() < a.y() && orient(a, b, q) < 0) return -1;
  return 0;
}

double ring_area(const std::vector<Vec<2>>& xy, std::span<const std::uint32_t> ring) {
  double twice = 0;
  const Vec<2>& o = xy[ring[0]];
  for (std::size_t i = 1; i + 1 < ring.size(); ++i) {
    const Vec<2> p = xy[ring[i]] - o, q = xy[ring[i + 1]] - o;
    twice += p.x() * q.y() - p.y() * q.x();
  }
  return 0.5 * twice;
}

PolygonMesh planar_subdivision(const MeshGraph& graph) {
  Repairs repairs;
  std::vector<MeshEdge> edges = graph.edges;
  const std::vector<char> representative =
      merge_coincident(graph.xy, graph.level_of, edges, repairs);
  std::vector<char> alive = drop_crossings(graph.xy, edges, repairs);
  Subdivision subdivision(graph.xy, std::move(edges), std::move(alive), repairs);
  const HalfEdgeFaces& repaired = subdivision.run();
  return mesh_of(repaired, graph.level_of, representative, subdivision.repairs());
}

}  // namespace cdf
