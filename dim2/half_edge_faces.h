/// @file
/// The planar repair's graph: edges alive or dead, half-edges 2e (a to b) and 2e + 1 (b to a),
/// each node's live half-edges in exact angular order, and the faces they bound traced. Edges die
/// between traces, and only the faces that lost one are walked again; added edges need a
/// rebuild.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/box.h"
#include "dim2/mesh_graph.h"

namespace cdf {

class HalfEdgeFaces {
 public:
  static constexpr std::uint32_t none = UINT32_MAX;

  /// Over nodes `xy` (which must outlive it), edges without duplicates, and which are alive.
  HalfEdgeFaces(const std::vector<Vec<2>>& xy, std::vector<MeshEdge> edges,
                std::vector<char> alive);

  const std::vector<Vec<2>>& xy() const { return xy_; }
  const std::vector<MeshEdge>& edges() const { return edges_; }
  bool alive(std::uint32_t e) const { return alive_[e] != 0; }

  // Forced inline, as next() is: GCC kept the three out of line in the large functions that call
  // them most, a call per step of every face walk and angular sort (1% of a case's instructions).
  [[gnu::always_inline]] std::uint32_t origin(std::uint32_t h) const {
    return h & 1 ? edges_[h / 2].b : edges_[h / 2].a;
  }
  [[gnu::always_inline]] std::uint32_t dest(std::uint32_t h) const { return origin(h ^ 1); }
  /// The half-edge after h along its face (the face on h's left).
  [[gnu::always_inline]] std::uint32_t next(std::uint32_t h) const {
    const std::uint32_t v = dest(h);
    // The half-edge before h's twin around v, cyclically: by a mask, where a ternary compiled
    // to a branch on where the twin stands, which is unpredictable.
    const std::uint32_t at = pos_[h ^ 1];
    const std::uint32_t wrap = -static_cast<std::uint32_t>(at == 0) & out_count_[v];
    return out_[out_begin_[v] + at + wrap - 1];
  }

  /// Marks e dead; its ends and faces are updated by the next update(), so that the faces a
  /// pass walks stay as traced until the pass ends.
  void kill(std::uint32_t e) {
    alive_[e] = 0;
    killed_.push_back(e);
  }
  /// A new live edge, which the next update() builds in; returns its number.
  std::uint32_t add_edge(const MeshEdge& edge);
  /// Takes back an edge added since the last update().
  void take_back(std::uint32_t e) { alive_[e] = 0; }

  /// The incidences and angular orders after a rebuild if edges were added, else the dead edges
  /// taken out of them.
  void update();
  /// Removes edges with an end of degree one until none is left; returns how many.
  std::size_t remove_hanging();
  /// The faces, each with the lowest half-edge of its cycle, which starts every walk of it.
  /// After the first trace only the faces that lost an edge are walked again.
  void trace_faces();
  /// The live faces numbered in the order of their lowest half-edges, as one trace of every
  /// face numbers them: the order joins and the output take them in.
  void number_faces();

  /// Faces by number, those of earlier traces included: whether one is still traced, bounded,
  /// its lowest half-edge and the box of its nodes.
  std::uint32_t face_count() const { return static_cast<std::uint32_t>(face_first_.size()); }
  bool face_alive(std::uint32_t f) const { return face_alive_[f] != 0; }
  bool bounded(std::uint32_t f) const { return bounded_[f] != 0; }
  std::uint32_t face_first(std::uint32_t f) const { return face_first_[f]; }
  const Box<2>& face_box(std::uint32_t f) const { return face_box_[f]; }
  /// The edges the last trace walked on both sides (the same face either way).
  std::span<const std::uint32_t> bridges() const { return bridges_; }
  /// The faces walked since the last forget_walked_faces().
  std::span<const std::uint32_t> walked_faces() const { return walked_faces_; }
  void forget_walked_faces() { walked_faces_.clear(); }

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
  /// Appends face f's nodes, in order, to `nodes`.
  void append_face_nodes(std::uint32_t f, std::vector<std::uint32_t>& nodes) const {
    for_each_half_edge(f, [&](std::uint32_t h) { nodes.push_back(origin(h)); });
  }
  std::vector<std::uint32_t> face_nodes(std::uint32_t f) const {
    std::vector<std::uint32_t> nodes;
    append_face_nodes(f, nodes);
    return nodes;
  }
  std::size_t face_size(std::uint32_t f) const {
    std::size_t size = 0;
    for_each_half_edge(f, [&](std::uint32_t) { ++size; });
    return size;
  }

 private:
  void rebuild();
  void order_half_edges(std::size_t halves);
  void detach(std::uint32_t e);
  bool walk_face(std::uint32_t h0, std::uint32_t f, Box<2>& box);
  void add_face(std::uint32_t h0);
  void trace_all_faces();
  void retrace_changed_faces();
  bool every_live_half_edge_on_a_live_face() const;
  bool lexicographically_less(std::uint32_t u, std::uint32_t v) const;

  const std::vector<Vec<2>>& xy_;
  std::vector<MeshEdge> edges_;
  std::vector<char> alive_;
  std::vector<std::uint32_t> degree_;                     ///< live edges per node
  std::vector<std::uint32_t> incident_begin_, incident_;  ///< edges per node at the last rebuild
  std::vector<std::uint32_t> ends_;                       ///< nodes whose degree fell to one
  std::size_t built_edges_ = SIZE_MAX;                    ///< edges_.size() at the last rebuild
  /// Node v's live half-edges in angular order: out_[out_begin_[v], + out_count_[v]); pos_ is
  /// each half-edge's place there.
  std::vector<std::uint32_t> out_begin_, out_count_, out_, pos_;
  std::size_t ordered_halves_ = 0;     ///< half-edges below this number are in out_'s order
  std::vector<std::uint32_t> killed_;  ///< edges killed since the last update
  std::vector<std::uint32_t> seeds_;   ///< half-edges on faces changed since the last trace
  bool traced_ = false;                ///< whether face_ holds the faces of the last rebuild
  std::vector<std::uint32_t> face_;    ///< per half-edge, its face
  /// Per face: its lowest half-edge, whether it is still traced, and whether it is bounded.
  std::vector<std::uint32_t> face_first_;
  std::vector<char> face_alive_, bounded_;
  std::vector<Box<2>> face_box_;             ///< per face, the box of its nodes
  std::vector<std::uint32_t> bridges_;       ///< edges the last trace walked on both sides
  std::vector<std::uint32_t> walked_faces_;  ///< faces walked since forget_walked_faces
};

}  // namespace cdf
