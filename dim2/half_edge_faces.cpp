#include "dim2/half_edge_faces.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>
#include <tuple>
#include <utility>

#include "core/robust_predicates.h"
#include "dim2/angular_order.h"

namespace cdf {

HalfEdgeFaces::HalfEdgeFaces(const std::vector<Vec<2>>& xy, std::vector<MeshEdge> edges,
                             std::vector<char> alive)
    : xy_(xy), edges_(std::move(edges)), alive_(std::move(alive)) {
  assert(alive_.size() == edges_.size());
}

std::uint32_t HalfEdgeFaces::add_edge(const MeshEdge& edge) {
  edges_.push_back(edge);
  alive_.push_back(1);
  return static_cast<std::uint32_t>(edges_.size() - 1);
}

void HalfEdgeFaces::update() {
  if (edges_.size() != built_edges_) {
    rebuild();
    return;
  }
  for (const std::uint32_t e : killed_) detach(e);
  killed_.clear();
}

/// The live edges' incidences, degrees and angular orders, and a full trace next.
void HalfEdgeFaces::rebuild() {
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
void HalfEdgeFaces::order_half_edges(std::size_t halves) {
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
    std::sort(out.begin() + begin[v], out.begin() + begin[v + 1],
              [&](std::uint32_t g, std::uint32_t h) {
                return counter_clockwise_before(xy_[v], xy_[dest(g)], xy_[dest(h)]);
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

/// Takes dead edge e out of its ends' degrees and angular orders, and its faces out of the
/// traced ones. The half-edge before each removed one around its node is on a face that
/// changed, so the retrace starts there.
void HalfEdgeFaces::detach(std::uint32_t e) {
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

// Only nodes whose degree fell since the last call can have become such ends.
std::size_t HalfEdgeFaces::remove_hanging() {
  std::size_t removed = 0;
  while (!ends_.empty()) {
    const std::uint32_t v = ends_.back();
    ends_.pop_back();
    if (degree_[v] != 1) continue;
    for (std::uint32_t i = incident_begin_[v]; i < incident_begin_[v + 1]; ++i) {
      const std::uint32_t e = incident_[i];
      if (!alive_[e]) continue;
      alive_[e] = 0;
      ++removed;
      detach(e);
      break;
    }
  }
  return removed;
}

// Later traces walk only from the seeds detach() left: re-walking every face each pass made
// long chains of repairs quadratic.
void HalfEdgeFaces::trace_faces() {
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

bool HalfEdgeFaces::lexicographically_less(std::uint32_t u, std::uint32_t v) const {
  return std::tie(xy_[u].x(), xy_[u].y()) < std::tie(xy_[v].x(), xy_[v].y());
}

/// Walks the face from h0, numbering its half-edges f and widening `box` to its nodes;
/// whether it is bounded.
bool HalfEdgeFaces::walk_face(std::uint32_t h0, std::uint32_t f, Box<2>& box) {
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
void HalfEdgeFaces::add_face(std::uint32_t h0) {
  const auto f = static_cast<std::uint32_t>(face_first_.size());
  face_first_.push_back(h0);
  face_alive_.push_back(1);
  Box<2> box{Vec<2>::Constant(HUGE_VAL), Vec<2>::Constant(-HUGE_VAL)};
  bounded_.push_back(walk_face(h0, f, box));
  face_box_.push_back(box);
  walked_faces_.push_back(f);
}

void HalfEdgeFaces::trace_all_faces() {
  face_.assign(2 * edges_.size(), none);
  face_first_.clear();
  face_alive_.clear();
  bounded_.clear();
  face_box_.clear();
  walked_faces_.clear();
  // A planar graph has at most one face more than it has edges: grown, not copied.
  const std::size_t faces = edges_.size() + 1;
  face_first_.reserve(faces);
  face_alive_.reserve(faces);
  bounded_.reserve(faces);
  face_box_.reserve(faces);
  walked_faces_.reserve(faces);
  for (std::uint32_t h0 = 0; h0 < face_.size(); ++h0)
    if (alive_[h0 / 2] && face_[h0] == none) add_face(h0);
}

void HalfEdgeFaces::retrace_changed_faces() {
  for (const std::uint32_t s : seeds_) {
    if (!alive_[s / 2] || face_alive_[face_[s]]) continue;  // dead, or walked already
    std::uint32_t low = s;
    for (std::uint32_t h = next(s); h != s; h = next(h)) low = std::min(low, h);
    add_face(low);
  }
}

bool HalfEdgeFaces::every_live_half_edge_on_a_live_face() const {
  for (std::uint32_t h = 0; h < face_.size(); ++h)
    if (alive_[h / 2] && !face_alive_[face_[h]]) return false;
  return true;
}

void HalfEdgeFaces::number_faces() {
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
  std::vector<char> bounded(order.size());
  std::vector<Box<2>> box(order.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) {
    number[order[i]] = i;
    first[i] = face_first_[order[i]];
    bounded[i] = bounded_[order[i]];
    box[i] = face_box_[order[i]];
  }
  for (std::uint32_t h = 0; h < face_.size(); ++h)
    face_[h] = alive_[h / 2] ? number[face_[h]] : none;
  face_first_ = std::move(first);
  bounded_ = std::move(bounded);
  face_box_ = std::move(box);
  face_alive_.assign(face_first_.size(), 1);
}

}  // namespace cdf
