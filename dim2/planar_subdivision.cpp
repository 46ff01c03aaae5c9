#include "dim2/planar_subdivision.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <numeric>
#include <span>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "core/disjoint_sets.h"
#include "core/radix_sort.h"
#include "core/robust_predicates.h"
#include "dim2/crossing_free.h"
#include "dim2/edge_grid.h"
#include "dim2/point_grid.h"
#include "dim2/segment_conflict.h"

namespace cdf {
namespace {

constexpr std::uint32_t none = UINT32_MAX;
constexpr int max_stalled_joining_passes = 16;
constexpr std::size_t max_bridge_tries = 64;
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

/// The repair loop over a graph whose edges are alive or dead, with half-edges 2e (a to b) and
/// 2e + 1 (b to a) and faces traced from exact angular orders.
class Subdivision {
 public:
  explicit Subdivision(const MeshGraph& graph)
      : xy_(graph.xy), level_(graph.level_of), edges_(graph.edges) {}

  PolygonMesh run() {
    merge_coincident();
    drop_crossings();
    // Every pass removes edges, except a join of nested components. A joining pass that finds
    // fewer nested components than any before has made progress (deep nestings are joined a
    // layer or two a pass); after a few passes without, nested components are removed instead
    // of joined, so the loop ends whatever the input, even if repairs undo joins.
    for (int stalled = 0;;) {
      if (edges_.size() != built_edges_) {
        rebuild();
      } else {
        apply_kills();
      }
      remove_hanging();
      trace_faces();
      if (remove_bridges() || remove_pinches()) continue;
      number_faces();
      const std::size_t fewest = fewest_nested_;
      if (!join_islands(stalled < max_stalled_joining_passes)) break;
      stalled = fewest_nested_ < fewest ? 0 : stalled + 1;
    }
    return result();
  }

 private:
  // Forced inline, as next() is: GCC kept the three out of line in the large functions that call
  // them most, a call per step of every face walk and angular sort (1% of a case's instructions).
  [[gnu::always_inline]] std::uint32_t origin(std::uint32_t h) const {
    return h & 1 ? edges_[h / 2].b : edges_[h / 2].a;
  }
  [[gnu::always_inline]] std::uint32_t dest(std::uint32_t h) const { return origin(h ^ 1); }
  double length2(const MeshEdge& e) const { return dist2<2>(xy_[e.a], xy_[e.b]); }
  bool lexicographically_less(std::uint32_t u, std::uint32_t v) const {
    return std::tie(xy_[u].x(), xy_[u].y()) < std::tie(xy_[v].x(), xy_[v].y());
  }

  /// Nodes at equal coordinates become one, the lowest level (merged last) representing them;
  /// duplicate edges keep their strongest kind.
  void merge_coincident() {
    // The representative of equal coordinates is the node of lowest level (merged nodes last),
    // then lowest number: found in one pass over an open-addressing table of coordinates.
    int after_levels = 1;
    for (const int level : level_) after_levels = std::max(after_levels, level + 1);
    const auto rank = [&](std::uint32_t n) {
      return std::pair(level_[n] == merged_level ? after_levels : level_[n], n);
    };
    const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v + 0.0); };  // -0 is +0
    const std::size_t mask = std::bit_ceil(2 * xy_.size() + 1) - 1;
    std::vector<std::uint32_t> slot(mask + 1, none), to(xy_.size());
    for (std::uint32_t n = 0; n < xy_.size(); ++n) {
      std::uint64_t h = bits(xy_[n].x()) * 0x9E3779B97F4A7C15ull ^ bits(xy_[n].y());
      h = (h ^ (h >> 29)) * 0xBF58476D1CE4E5B9ull;
      std::size_t i = (h ^ (h >> 32)) & mask;
      while (slot[i] != none && xy_[slot[i]] != xy_[n]) i = (i + 1) & mask;
      if (slot[i] == none || rank(n) < rank(slot[i])) slot[i] = n;
      to[n] = static_cast<std::uint32_t>(i);  // the slot, for now
    }
    for (std::uint32_t n = 0; n < xy_.size(); ++n) {
      to[n] = slot[to[n]];
      if (to[n] != n) ++repairs_.coincident;
    }
    representative_.resize(xy_.size());
    for (std::uint32_t n = 0; n < xy_.size(); ++n) representative_[n] = to[n] == n;
    for (MeshEdge& e : edges_) {
      e.a = to[e.a];
      e.b = to[e.b];
      if (e.a > e.b) std::swap(e.a, e.b);
    }
    std::erase_if(edges_, [](const MeshEdge& e) { return e.a == e.b; });
    sort_by_ends(edges_, xy_.size());
    edges_.erase(
        std::unique(edges_.begin(), edges_.end(),
                    [](const MeshEdge& e, const MeshEdge& f) { return e.a == f.a && e.b == f.b; }),
        edges_.end());
  }

  /// Keeps each edge, strongest kind and then shortest first, unless it conflicts with one kept.
  void drop_crossings() {
    // By kind, then length, then number: stable passes by length and then by kind.
    std::vector<std::uint32_t> order(edges_.size());
    std::iota(order.begin(), order.end(), 0u);
    std::vector<std::uint64_t> key(edges_.size());
    for (std::uint32_t e = 0; e < edges_.size(); ++e) key[e] = order_key(length2(edges_[e]));
    stable_sort_by(order, key);
    for (std::uint32_t e = 0; e < edges_.size(); ++e) key[e] = std::uint64_t(edges_[e].kind);
    stable_sort_by(order, key);
    std::vector<Segment> by_priority;
    by_priority.reserve(order.size());
    for (const std::uint32_t e : order)
      by_priority.push_back({xy_[edges_[e].a], xy_[edges_[e].b], edges_[e].a, edges_[e].b});
    const std::vector<char> kept = keep_crossing_free(by_priority);
    alive_.assign(edges_.size(), 0);
    for (std::uint32_t rank = 0; rank < order.size(); ++rank) {
      if (kept[rank]) {
        alive_[order[rank]] = 1;
      } else {
        ++repairs_.crossing;
      }
    }
  }

  /// The live edges' incidences, degrees and angular orders, and a full trace next; after the
  /// first pass only a join of nested components (which adds edges) needs it again.
  void rebuild() {
    const std::size_t halves = 2 * edges_.size();
    degree_.assign(xy_.size(), 0);
    for (std::uint32_t e = 0; e < edges_.size(); ++e) {
      if (!alive_[e]) continue;
      ++degree_[edges_[e].a];
      ++degree_[edges_[e].b];
    }
    incident_begin_.assign(xy_.size() + 1, 0);
    std::partial_sum(degree_.begin(), degree_.end(), incident_begin_.begin() + 1);
    std::vector<std::uint32_t> fill(incident_begin_.begin(), incident_begin_.end() - 1);
    incident_.resize(incident_begin_.back());
    for (std::uint32_t e = 0; e < edges_.size(); ++e) {
      if (!alive_[e]) continue;
      incident_[fill[edges_[e].a]++] = e;
      incident_[fill[edges_[e].b]++] = e;
    }
    order_half_edges(halves);
    ends_.clear();
    for (std::uint32_t v = 0; v < xy_.size(); ++v)
      if (degree_[v] == 1) ends_.push_back(v);
    killed_.clear();
    seeds_.clear();
    traced_ = false;
    built_edges_ = edges_.size();
  }

  /// Each node's live outgoing half-edges, counter-clockwise from the direction +x. Edges only
  /// die between rebuilds, but for joins: the last order, filtered, still holds, and only the
  /// nodes of new edges are sorted again.
  void order_half_edges(std::size_t halves) {
    std::vector<std::uint32_t> begin(xy_.size() + 1, 0);
    for (std::uint32_t h = 0; h < halves; ++h)
      if (alive_[h / 2]) ++begin[origin(h) + 1];
    std::partial_sum(begin.begin(), begin.end(), begin.begin());
    std::vector<std::uint32_t> out(begin.back()), fill(begin.begin(), begin.end() - 1);
    for (std::uint32_t v = 0; v + 1 < out_begin_.size(); ++v)
      for (std::uint32_t i = out_begin_[v]; i < out_begin_[v] + out_count_[v]; ++i)
        if (alive_[out_[i] / 2]) out[fill[v]++] = out_[i];
    std::vector<char> unsorted(xy_.size(), 0);
    for (auto h = static_cast<std::uint32_t>(ordered_halves_); h < halves; ++h) {
      if (!alive_[h / 2]) continue;
      out[fill[origin(h)]++] = h;
      unsorted[origin(h)] = 1;
    }
    ordered_halves_ = halves;
    for (std::uint32_t v = 0; v < xy_.size(); ++v) {
      if (!unsorted[v]) continue;
      const Vec<2>& c = xy_[v];
      // Upper half-plane first, then exact turns.
      const auto lower = [&](const Vec<2>& p) {
        return p.y() < c.y() || (p.y() == c.y() && p.x() < c.x());
      };
      std::sort(out.begin() + begin[v], out.begin() + begin[v + 1],
                [&](std::uint32_t g, std::uint32_t h) {
                  const Vec<2>& p = xy_[dest(g)];
                  const Vec<2>& q = xy_[dest(h)];
                  if (lower(p) != lower(q)) return !lower(p);
                  return orient(c, p, q) > 0;
                });
    }
    out_count_.resize(xy_.size());
    for (std::uint32_t v = 0; v < xy_.size(); ++v) out_count_[v] = begin[v + 1] - begin[v];
    out_begin_ = std::move(begin);
    out_ = std::move(out);
    pos_.assign(halves, none);
    for (std::uint32_t v = 0; v < xy_.size(); ++v)
      for (std::uint32_t i = out_begin_[v]; i < out_begin_[v + 1]; ++i)
        pos_[out_[i]] = i - out_begin_[v];
  }

  /// Marks e dead; its ends and faces are updated by the next apply_kills, so that the faces
  /// a pass walks stay as traced until the pass ends.
  void kill(std::uint32_t e) {
    alive_[e] = 0;
    killed_.push_back(e);
  }

  void apply_kills() {
    for (const std::uint32_t e : killed_) detach(e);
    killed_.clear();
  }

  /// Takes dead edge e out of its ends' degrees and angular orders, and its faces out of the
  /// traced ones. The half-edge before each removed one around its node is on a face that
  /// changed, so the retrace starts there.
  void detach(std::uint32_t e) {
    for (const std::uint32_t h : {2 * e, 2 * e + 1}) {
      const std::uint32_t v = origin(h);
      if (--degree_[v] == 1) ends_.push_back(v);
      std::uint32_t* const around = out_.data() + out_begin_[v];
      const std::uint32_t at = pos_[h], n = --out_count_[v];
      for (std::uint32_t i = at; i < n; ++i) {
        around[i] = around[i + 1];
        pos_[around[i]] = i;
      }
      pos_[h] = none;
      if (n > 0) seeds_.push_back(around[(at == 0 ? n : at) - 1]);
      if (traced_) face_alive_[face_[h]] = 0;
    }
  }

  /// Removes edges with an end of degree one until none is left: only nodes whose degree fell
  /// since the last call can have become such ends.
  void remove_hanging() {
    while (!ends_.empty()) {
      const std::uint32_t v = ends_.back();
      ends_.pop_back();
      if (degree_[v] != 1) continue;
      for (std::uint32_t i = incident_begin_[v]; i < incident_begin_[v + 1]; ++i) {
        const std::uint32_t e = incident_[i];
        if (!alive_[e]) continue;
        alive_[e] = 0;
        ++repairs_.hanging;
        detach(e);
        break;
      }
    }
  }

  /// The faces, each with the lowest half-edge of its cycle, which starts every walk of it.
  /// After the first trace only the faces that lost an edge are walked again, from the seeds
  /// detach() left: re-walking every face each pass made long chains of repairs quadratic.
  void trace_faces() {
    bridges_.clear();
    if (!traced_) {
      trace_all_faces();
      traced_ = true;
    } else {
      retrace_changed_faces();
    }
    seeds_.clear();
    assert(every_live_half_edge_on_a_live_face());
  }

  /// Walks the face from h0, numbering its half-edges f and widening `box` to its nodes;
  /// whether it is bounded.
  bool walk_face(std::uint32_t h0, std::uint32_t f, Box<2>& box) {
    std::uint32_t low = h0, before_low = none, previous = none;
    std::uint32_t h = h0;
    do {
      face_[h] = f;
      // Its twin met earlier in this walk: the same face on both sides. Face numbers only
      // grow between numberings, so a twin's older number is never f.
      if (face_[h ^ 1] == f) bridges_.push_back(h / 2);
      box.lo = box.lo.cwiseMin(xy_[origin(h)]);
      box.hi = box.hi.cwiseMax(xy_[origin(h)]);
      if (h != h0 && lexicographically_less(origin(h), origin(low))) {
        low = h;
        before_low = previous;
      }
      previous = h;
      h = next(h);
    } while (h != h0);
    if (before_low == none) before_low = previous;
    // At its lowest-leftmost node a bounded face turns left; the outer face turns right.
    return orient(xy_[origin(before_low)], xy_[origin(low)], xy_[dest(low)]) > 0;
  }

  /// A new face from its lowest half-edge h0.
  void add_face(std::uint32_t h0) {
    const auto f = static_cast<std::uint32_t>(face_first_.size());
    face_first_.push_back(h0);
    face_alive_.push_back(1);
    pinch_free_.push_back(0);
    Box<2> box{Vec<2>::Constant(HUGE_VAL), Vec<2>::Constant(-HUGE_VAL)};
    bounded_.push_back(walk_face(h0, f, box));
    face_box_.push_back(box);
    unchecked_faces_.push_back(f);
  }

  void trace_all_faces() {
    face_.assign(2 * edges_.size(), none);
    face_first_.clear();
    face_alive_.clear();
    bounded_.clear();
    pinch_free_.clear();
    face_box_.clear();
    unchecked_faces_.clear();
    // A planar graph has at most one face more than it has edges: grown, not copied.
    const std::size_t faces = edges_.size() + 1;
    face_first_.reserve(faces);
    face_alive_.reserve(faces);
    bounded_.reserve(faces);
    pinch_free_.reserve(faces);
    face_box_.reserve(faces);
    unchecked_faces_.reserve(faces);
    for (std::uint32_t h0 = 0; h0 < face_.size(); ++h0)
      if (alive_[h0 / 2] && face_[h0] == none) add_face(h0);
  }

  void retrace_changed_faces() {
    for (const std::uint32_t s : seeds_) {
      if (!alive_[s / 2] || face_alive_[face_[s]]) continue;  // dead, or walked already
      std::uint32_t low = s;
      for (std::uint32_t h = next(s); h != s; h = next(h)) low = std::min(low, h);
      add_face(low);
    }
  }

  bool every_live_half_edge_on_a_live_face() const {
    for (std::uint32_t h = 0; h < face_.size(); ++h)
      if (alive_[h / 2] && !face_alive_[face_[h]]) return false;
    return true;
  }

  /// The live faces numbered in the order of their lowest half-edges, as one trace of every
  /// face numbers them: the order joins and the output take them in.
  void number_faces() {
    std::vector<std::uint32_t> order;
    for (std::uint32_t f = 0; f < face_first_.size(); ++f)
      if (face_alive_[f]) order.push_back(f);
    const auto by_first = [&](std::uint32_t f, std::uint32_t g) {
      return face_first_[f] < face_first_[g];
    };
    // After one trace of every face and no removal they are numbered so already.
    if (order.size() == face_first_.size() && std::is_sorted(order.begin(), order.end(), by_first))
      return;
    std::sort(order.begin(), order.end(), by_first);
    std::vector<std::uint32_t> number(face_first_.size(), none), first(order.size());
    std::vector<char> bounded(order.size()), pinch_free(order.size());
    std::vector<Box<2>> box(order.size());
    for (std::uint32_t i = 0; i < order.size(); ++i) {
      number[order[i]] = i;
      first[i] = face_first_[order[i]];
      bounded[i] = bounded_[order[i]];
      pinch_free[i] = pinch_free_[order[i]];
      box[i] = face_box_[order[i]];
    }
    for (std::uint32_t h = 0; h < face_.size(); ++h)
      face_[h] = alive_[h / 2] ? number[face_[h]] : none;
    face_first_ = std::move(first);
    bounded_ = std::move(bounded);
    pinch_free_ = std::move(pinch_free);
    face_box_ = std::move(box);
    face_alive_.assign(face_first_.size(), 1);
  }

  /// The half-edge after h along its face (the face on h's left).
  [[gnu::always_inline]] std::uint32_t next(std::uint32_t h) const {
    const std::uint32_t v = dest(h);
    // The half-edge before h's twin around v, cyclically: by a mask, where a ternary compiled
    // to a branch on where the twin stands, which is unpredictable.
    const std::uint32_t at = pos_[h ^ 1];
    const std::uint32_t wrap = -static_cast<std::uint32_t>(at == 0) & out_count_[v];
    return out_[out_begin_[v] + at + wrap - 1];
  }

  /// Calls fn(h) for every half-edge of face f, in order from its lowest.
  template <class Fn>
  void for_each_half_edge(std::uint32_t f, Fn&& fn) const {
    const std::uint32_t h0 = face_first_[f];
    std::uint32_t h = h0;
    do {
      fn(h);
      h = next(h);
    } while (h != h0);
  }

  /// The edges with the same face on both sides, found by the last trace's walks: only faces
  /// walked again can have one, as every face that lost an edge was walked again.
  bool remove_bridges() {
    for (const std::uint32_t e : bridges_) kill(e);
    repairs_.bridge += bridges_.size();
    return !bridges_.empty();
  }

  /// The weaker an edge, the sooner a pinch removes it; joins made for nested components go
  /// last, so a pinch never undoes one.
  int pinch_rank(std::uint32_t e) const {
    return edges_[e].kind == EdgeKind::joining ? -1 : static_cast<int>(edges_[e].kind);
  }

  /// The longer edge at a node where a face's boundary turns back on itself within a rounding
  /// (an angle below sliver_sine), from half-edge h into the node and `out`, h's next, out of
  /// it; `none` if the angle is larger or the longer edge joins a nested component.
  std::uint32_t sliver_edge(std::uint32_t h, std::uint32_t out) const {
    const Vec<2>& v = xy_[dest(h)];
    const Vec<2> back = xy_[origin(h)] - v, ahead = xy_[dest(out)] - v;
    const double cross = ahead.x() * back.y() - ahead.y() * back.x();
    const double back2 = back.squaredNorm(), ahead2 = ahead.squaredNorm();
    // Squared, so no root: most corners fail the first test, and only slivers reach orient.
    if (cross * cross > sliver_sine * sliver_sine * ahead2 * back2 || ahead.dot(back) <= 0 ||
        orient(v, xy_[dest(out)], xy_[origin(h)]) <= 0)
      return none;
    const std::uint32_t longer = ahead2 > back2 ? out / 2 : h / 2;
    return edges_[longer].kind == EdgeKind::joining ? none : longer;
  }

  /// Removes, in every bounded face that meets itself at a node, the weakest edge there, and in
  /// every other bounded face with a sliver corner (two edges at an angle too small to be
  /// anything but rounding: a node within a rounding of the other edge), the longer of them,
  /// which joins the sliver to the face beyond. Each face's choice depends on the traced faces
  /// only, so the faces' order does not matter; the faces to check are those walked since the
  /// last call that are still traced.
  bool remove_pinches() {
    bool any = false;
    seen_.resize(xy_.size(), 0);
    for (const std::uint32_t f : unchecked_faces_) {
      if (!face_alive_[f] || !bounded_[f] || pinch_free_[f]) continue;
      const std::uint32_t walk = ++walks_;
      const std::uint32_t h0 = face_first_[f];
      std::uint32_t h = h0, pinch = none, sliver = none;
      do {
        if (seen_[origin(h)] == walk) {
          pinch = origin(h);
          break;
        }
        seen_[origin(h)] = walk;
        const std::uint32_t out = next(h);
        if (sliver == none) sliver = sliver_edge(h, out);
        h = out;
      } while (h != h0);
      if (pinch == none && sliver == none) {
        pinch_free_[f] = 1;  // until it loses an edge
        continue;
      }
      if (pinch == none) {
        if (alive_[sliver]) {
          kill(sliver);
          ++repairs_.sliver;
          any = true;
        }
        continue;
      }
      std::uint32_t worst = none;
      for_each_half_edge(f, [&](std::uint32_t g) {
        if (origin(g) != pinch && dest(g) != pinch) return;
        const std::uint32_t e = g / 2;
        if (worst == none || std::make_tuple(pinch_rank(e), length2(edges_[e])) >
                                 std::make_tuple(pinch_rank(worst), length2(edges_[worst])))
          worst = e;
      });
      if (alive_[worst]) {
        kill(worst);
        ++repairs_.pinch;
        any = true;
      }
    }
    unchecked_faces_.clear();
    return any;
  }

  /// Appends face f's nodes, in order, to `nodes`.
  void append_face_nodes(std::uint32_t f, std::vector<std::uint32_t>& nodes) const {
    for_each_half_edge(f, [&](std::uint32_t h) { nodes.push_back(origin(h)); });
  }
  std::size_t face_size(std::uint32_t f) const {
    std::size_t size = 0;
    for_each_half_edge(f, [&](std::uint32_t) { ++size; });
    return size;
  }
  std::vector<std::uint32_t> face_nodes(std::uint32_t f) const {
    std::vector<std::uint32_t> nodes;
    append_face_nodes(f, nodes);
    return nodes;
  }

  /// Winding number of the face's boundary about q, exactly; q is on no boundary edge.
  bool inside(std::span<const std::uint32_t> ring, const Vec<2>& q) const {
    int turns = 0;
    for (std::size_t i = 0; i < ring.size(); ++i)
      turns += winding(xy_[ring[i]], xy_[ring[(i + 1) % ring.size()]], q);
    return turns != 0;
  }

  /// Joins every component nested in a bounded face of another by two non-crossing edges, which
  /// split the face with a hole into two. Components no two such edges reach are removed, and
  /// only when a pass joins none (or joining has stalled for many passes).
  bool join_islands(bool join) {
    if (std::count(bounded_.begin(), bounded_.end(), 0) < 2) return false;  // one component
    DisjointSets components(xy_.size());
    for (std::uint32_t e = 0; e < edges_.size(); ++e)
      if (alive_[e]) components.join_under(edges_[e].b, edges_[e].a);
    std::vector<std::uint32_t> outer;  // the outer face of each component, by its root
    std::vector<std::uint32_t> component_of_face(face_first_.size());
    for (std::uint32_t f = 0; f < face_first_.size(); ++f) {
      const std::uint32_t c = components.find(origin(face_first_[f]));
      component_of_face[f] = c;
      if (!bounded_[f]) outer.push_back(f);
    }
    // Rings are walked only for the faces whose box holds an island.
    std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> rings;
    const auto ring = [&](std::uint32_t f) -> std::span<const std::uint32_t> {
      const auto [at, fresh] = rings.try_emplace(f);
      if (fresh) append_face_nodes(f, at->second);
      return at->second;
    };
    // Each component's outer face has the innermost bounded face of another around its first
    // node, if any (lowest number among equal areas). The faces look for the few first nodes in
    // their boxes: boxes registered in a grid's cells cost their area, which for the long fans
    // to a far level is most of the grid each.
    std::vector<std::uint32_t> firsts, outer_at(xy_.size(), none);
    for (std::uint32_t k = 0; k < outer.size(); ++k) {
      firsts.push_back(origin(face_first_[outer[k]]));
      assert(outer_at[firsts.back()] == none);  // components share no node
      outer_at[firsts.back()] = k;
    }
    const PointGrid islands(xy_, firsts);
    const Box<2> reach = Box<2>::around(xy_, firsts);
    std::vector<std::uint32_t> around(outer.size(), none);
    std::vector<double> around_area(outer.size(), HUGE_VAL);
    for (std::uint32_t f = 0; f < face_first_.size(); ++f) {
      const Box<2>& box = face_box_[f];
      if (!bounded_[f] || !boxes_meet(box.lo, box.hi, reach.lo, reach.hi)) continue;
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
    std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> nested_in;  // by face around
    for (std::uint32_t k = 0; k < outer.size(); ++k) {
      if (around[k] == none) continue;
      nested.emplace_back(outer[k], around[k]);
      nested_in[around[k]].push_back(outer[k]);
    }
    fewest_nested_ = std::min(fewest_nested_, nested.size());
    // A bridge inside face f can only conflict with an edge of f's ring or of a component
    // nested in f (reaching any other edge crosses one of those first): one grid per face.
    std::unordered_map<std::uint32_t, EdgeGrid> grids;
    const auto grid_in = [&](std::uint32_t f) -> EdgeGrid& {
      const auto found = grids.find(f);
      if (found != grids.end()) return found->second;
      std::vector<std::uint32_t> cycles{f};
      cycles.insert(cycles.end(), nested_in[f].begin(), nested_in[f].end());
      std::size_t count = 0;
      for (const std::uint32_t c : cycles) count += face_size(c);
      EdgeGrid& grid = grids.try_emplace(f, face_box_[f], 0.0, count).first->second;
      for (const std::uint32_t c : cycles)
        for_each_half_edge(
            c, [&](std::uint32_t h) { grid.insert(h / 2, xy_[origin(h)], xy_[dest(h)]); });
      return grid;
    };
    // A bridge's far end is a node of the ring, or of an island joined to it in this pass: a
    // bridge that crosses nothing ends on the face it starts in, whichever of the two.
    std::unordered_map<std::uint32_t, PointGrid> targets;  // by face, as islands need them
    const auto join_on = [&](std::uint32_t o, std::uint32_t around, std::size_t tries,
                             double& reach2) {
      const std::vector<std::uint32_t> island = face_nodes(o);
      PointGrid& near = targets.try_emplace(around, xy_, ring(around)).first->second;
      if (!bridge_twice(island, near, grid_in(around), tries, reach2)) return false;
      for (const std::uint32_t u : island) near.insert(u);
      return true;
    };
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
        if (w.o == none || box_dist2<2>(face_box_[w.o], face_box_[j]) > w.reach2) continue;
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
      const std::size_t all = face_size(o) * ring(around).size();
      for (std::size_t tries = 4 * max_bridge_tries;; tries *= 4) {
        double reach2 = HUGE_VAL;
        if (join_on(o, around, tries, reach2)) return true;
        if (tries >= all) return false;
      }
    };
    if (!joined && join)
      for (const Waiting& w : stranded) joined |= join_on_any_pair(w.o, w.around);
    if (joined) return true;
    const EdgesByComponent edges_of(*this, components);
    for (const Waiting& w : stranded) {
      for (const std::uint32_t e : edges_of.of(component_of_face[w.o])) {
        if (!alive_[e]) continue;
        kill(e);
        ++repairs_.island;
      }
    }
    return !stranded.empty();
  }

  /// The live edges of each component, by the component of their first end.
  class EdgesByComponent {
   public:
    EdgesByComponent(const Subdivision& s, DisjointSets& components) : begin_(s.xy_.size() + 1, 0) {
      for (std::uint32_t e = 0; e < s.edges_.size(); ++e)
        if (s.alive_[e]) ++begin_[components.find(s.edges_[e].a) + 1];
      std::partial_sum(begin_.begin(), begin_.end(), begin_.begin());
      edges_.resize(begin_.back());
      std::vector<std::uint32_t> fill(begin_.begin(), begin_.end() - 1);
      for (std::uint32_t e = 0; e < s.edges_.size(); ++e)
        if (s.alive_[e]) edges_[fill[components.find(s.edges_[e].a)]++] = e;
    }
    std::span<const std::uint32_t> of(std::uint32_t root) const {
      return {edges_.data() + begin_[root], begin_[root + 1] - begin_[root]};
    }

   private:
    std::vector<std::uint32_t> begin_, edges_;
  };

  bool visible(EdgeGrid& grid, std::uint32_t u, std::uint32_t w) {
    return !grid.any_near(xy_[u], xy_[w], [&](std::uint32_t f) {
      return alive_[f] && segments_conflict(xy_[u], xy_[w], xy_[edges_[f].a], xy_[edges_[f].b]);
    });
  }

  /// Joins the island to the ring around it by the two shortest edges that cross nothing
  /// and share no end, among the `tries` nearest pairs of island nodes and `around`'s; `reach2` is
  /// set to the squared length of the farthest pair tried (infinite if that was every pair).
  bool bridge_twice(std::span<const std::uint32_t> island, const PointGrid& around, EdgeGrid& grid,
                    std::size_t tries, double& reach2) {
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
      if (first != none && (edges_[first].a == u || edges_[first].b == w)) continue;
      if (!visible(grid, u, w)) continue;
      edges_.push_back({u, w, EdgeKind::joining});
      alive_.push_back(1);
      const auto e = static_cast<std::uint32_t>(edges_.size() - 1);
      grid.insert(e, xy_[u], xy_[w]);
      ++repairs_.hole;
      if (first != none) return true;
      first = e;
    }
    if (first != none) {
      alive_[first] = 0;
      --repairs_.hole;
    }
    return false;
  }

  PolygonMesh result() {
    PolygonMesh mesh;
    // Nodes numbered as live edges first reach them, by selects: whether an end is new is
    // unpredictable. `reached` is written at `count` for every end, so it has one spare slot.
    std::vector<std::uint32_t> number(xy_.size(), none), reached(xy_.size() + 1);
    std::uint32_t count = 0;
    for (std::uint32_t e = 0; e < edges_.size(); ++e) {
      if (!alive_[e]) continue;
      for (const std::uint32_t v : {edges_[e].a, edges_[e].b}) {
        const bool fresh = number[v] == none;
        number[v] = fresh ? count : number[v];
        reached[count] = v;
        count += fresh;
      }
    }
    mesh.nodes.reserve(count);
    mesh.levels.reserve(count);
    for (std::uint32_t i = 0; i < count; ++i) {
      mesh.nodes.push_back(xy_[reached[i]]);
      mesh.levels.push_back(level_[reached[i]]);
    }
    for (std::uint32_t v = 0; v < xy_.size(); ++v)
      if (representative_[v] && number[v] == none) ++repairs_.isolated;
    for (std::uint32_t e = 0; e < edges_.size(); ++e) {
      if (!alive_[e]) continue;
      std::uint32_t a = number[edges_[e].a], b = number[edges_[e].b];
      if (a > b) std::swap(a, b);
      mesh.edges.push_back({a, b, edges_[e].kind});
    }
    sort_by_ends(mesh.edges, mesh.nodes.size());
    mesh.polygon_begin.push_back(0);
    for (std::uint32_t f = 0; f < face_first_.size(); ++f) {
      if (!bounded_[f]) continue;
      const std::size_t first = mesh.polygon_nodes.size();
      append_face_nodes(f, mesh.polygon_nodes);
      for (std::size_t i = first; i < mesh.polygon_nodes.size(); ++i)
        mesh.polygon_nodes[i] = number[mesh.polygon_nodes[i]];
      mesh.polygon_begin.push_back(static_cast<std::uint32_t>(mesh.polygon_nodes.size()));
    }
    mesh.repairs = repairs_;
    return mesh;
  }

  std::vector<Vec<2>> xy_;
  std::vector<int> level_;
  std::vector<MeshEdge> edges_;
  std::vector<char> alive_;
  std::vector<char> representative_;                      ///< nodes not merged into another
  std::vector<std::uint32_t> degree_;                     ///< live edges per node
  std::vector<std::uint32_t> incident_begin_, incident_;  ///< edges per node at the last rebuild
  std::vector<std::uint32_t> ends_;                       ///< nodes whose degree fell to one
  std::size_t built_edges_ = SIZE_MAX;                    ///< edges_.size() at the last rebuild
  /// Node v's live half-edges in angular order: out_[out_begin_[v], + out_count_[v]); pos_ is
  /// each half-edge's place there.
  std::vector<std::uint32_t> out_begin_, out_count_, out_, pos_;
  std::size_t ordered_halves_ = 0;     ///< half-edges below this number are in out_'s order
  std::vector<std::uint32_t> killed_;  ///< edges killed since the last apply_kills
  std::vector<std::uint32_t> seeds_;   ///< half-edges on faces changed since the last trace
  bool traced_ = false;                ///< whether face_ holds the faces of the last rebuild
  std::vector<std::uint32_t> face_;    ///< per half-edge, its face
  /// Per face: its lowest half-edge, whether it is still traced, bounded, and walked by
  /// remove_pinches without finding a pinch.
  std::vector<std::uint32_t> face_first_;
  std::vector<char> face_alive_, bounded_, pinch_free_;
  std::vector<Box<2>> face_box_;                ///< per face, the box of its nodes
  std::vector<std::uint32_t> bridges_;          ///< edges the last trace walked on both sides
  std::vector<std::uint32_t> unchecked_faces_;  ///< faces walked since the last remove_pinches
  std::vector<std::uint32_t> seen_;             ///< per node, the last pinch walk that met it
  std::uint32_t walks_ = 0;
  std::size_t fewest_nested_ = SIZE_MAX;  ///< the fewest nested components a join pass found
  Repairs repairs_;
};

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
  return Subdivision(graph).run();
}

}  // namespace cdf
