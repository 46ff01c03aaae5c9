#include "dim2/delaunay.h"

#include <algorithm>
#include <cassert>

#include "core/robust_predicates.h"

namespace cdf {
namespace {

/// Triangles over local vertex numbers 0..n-1 and `infinite`, counter-clockwise; neighbour i is
/// across the edge opposite vertex i. An infinite triangle (u, v, infinite) has the hull edge
/// u -> v with the triangulation on its right.
class Triangulator {
 public:
  explicit Triangulator(std::vector<Vec<2>> points)
      : points_(std::move(points)), infinite_(static_cast<std::uint32_t>(points_.size())) {}

  /// Triangulates; false when every point lies on one line.
  bool run() {
    const std::uint32_t n = infinite_;
    std::uint32_t third = 2;
    while (third < n && orient(points_[0], points_[1], points_[third]) == 0) ++third;
    if (third == n) return false;
    std::array<std::uint32_t, 3> first = {0, 1, third};
    if (orient(points_[0], points_[1], points_[third]) < 0) std::swap(first[0], first[1]);
    start(first);
    for (std::uint32_t v = 2; v < n; ++v)
      if (v != third) insert(v);
    return true;
  }

  /// Finite triangles, counter-clockwise.
  template <class Visit>
  void for_each_triangle(Visit visit) const {
    for (std::size_t t = 0; t < triangles_.size(); ++t)
      if (alive_[t] && !is_infinite(t)) visit(triangles_[t].v);
  }

 private:
  struct Triangle {
    std::array<std::uint32_t, 3> v;
    std::array<std::uint32_t, 3> nb;
  };

  bool is_infinite(std::size_t t) const {
    const auto& v = triangles_[t].v;
    return v[0] == infinite_ || v[1] == infinite_ || v[2] == infinite_;
  }

  void start(const std::array<std::uint32_t, 3>& f) {
    // Triangle 0 is finite; triangle 1 + i lies across its edge opposite vertex i.
    triangles_.push_back({f, {1, 2, 3}});
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = f[(i + 1) % 3], b = f[(i + 2) % 3];
      triangles_.push_back({{b, a, infinite_}, {0, 0, 0}});
    }
    for (std::uint32_t t = 1; t <= 3; ++t) {
      Triangle& tr = triangles_[t];
      tr.nb[2] = 0;
      for (std::uint32_t s = 1; s <= 3; ++s) {
        if (s == t) continue;
        // Neighbour across (a, inf), opposite b = v[0]: the infinite triangle starting at a.
        if (triangles_[s].v[0] == tr.v[1]) tr.nb[0] = s;
        // Neighbour across (inf, b), opposite a = v[1]: the infinite triangle ending at b.
        if (triangles_[s].v[1] == tr.v[0]) tr.nb[1] = s;
      }
    }
    alive_.assign(4, true);
    last_ = 0;
  }

  bool strictly_between(const Vec<2>& u, const Vec<2>& v, const Vec<2>& x) const {
    const int axis = u.x() != v.x() ? 0 : 1;
    return std::min(u[axis], v[axis]) < x[axis] && x[axis] < std::max(u[axis], v[axis]);
  }

  bool conflicts(std::uint32_t t, const Vec<2>& x) const {
    const auto& v = triangles_[t].v;
    for (int i = 0; i < 3; ++i) {
      if (v[i] != infinite_) continue;
      const Vec<2>& a = points_[v[(i + 1) % 3]];
      const Vec<2>& b = points_[v[(i + 2) % 3]];
      const int o = orient(a, b, x);
      return o > 0 || (o == 0 && strictly_between(a, b, x));
    }
    return lifted_sign<2>({points_[v[0]], points_[v[1]], points_[v[2]]}, x) > 0;
  }

  /// A triangle in conflict with x: by walking from the last one made, else by a scan (the walk
  /// is bounded; it cannot loop on a Delaunay triangulation, the bound is a safeguard).
  std::uint32_t locate(const Vec<2>& x) {
    std::uint32_t t = last_;
    if (is_infinite(t)) {
      const auto& v = triangles_[t].v;
      for (int i = 0; i < 3; ++i)
        if (v[i] == infinite_) t = triangles_[t].nb[i];
    }
    for (std::size_t steps = 0; steps < 4 * triangles_.size() + 16; ++steps) {
      if (is_infinite(t)) return t;
      const Triangle& tr = triangles_[t];
      bool moved = false;
      for (int j = 0; j < 3 && !moved; ++j) {
        const int i = (j + static_cast<int>(steps)) % 3;
        if (orient(points_[tr.v[(i + 1) % 3]], points_[tr.v[(i + 2) % 3]], x) < 0) {
          t = tr.nb[i];
          moved = true;
        }
      }
      if (!moved) return t;
    }
    for (std::uint32_t s = 0; s < triangles_.size(); ++s)
      if (alive_[s] && conflicts(s, x)) return s;
    assert(false && "no triangle in conflict with a new point");
    return 0;
  }

  void insert(std::uint32_t x_index) {
    const Vec<2>& x = points_[x_index];
    const std::uint32_t seed = locate(x);
    assert(conflicts(seed, x));
    // The cavity: every triangle in conflict, connected through neighbours.
    cavity_.assign(1, seed);
    in_cavity_.resize(triangles_.size(), 0);
    ++stamp_;
    in_cavity_[seed] = stamp_;
    boundary_.clear();
    for (std::size_t k = 0; k < cavity_.size(); ++k) {
      const std::uint32_t t = cavity_[k];
      for (int i = 0; i < 3; ++i) {
        const std::uint32_t nb = triangles_[t].nb[i];
        if (in_cavity_[nb] == stamp_) continue;
        if (conflicts(nb, x)) {
          in_cavity_[nb] = stamp_;
          cavity_.push_back(nb);
        } else {
          boundary_.push_back({triangles_[t].v[(i + 1) % 3], triangles_[t].v[(i + 2) % 3], nb});
        }
      }
    }
    for (std::uint32_t t : cavity_) alive_[t] = false;
    starting_at_.resize(points_.size() + 1);
    made_.clear();
    std::size_t reuse = 0;
    for (const auto& e : boundary_) {
      std::uint32_t t;
      if (reuse < cavity_.size()) {
        t = cavity_[reuse++];
      } else {
        t = static_cast<std::uint32_t>(triangles_.size());
        triangles_.emplace_back();
        alive_.push_back(false);
        in_cavity_.push_back(0);
      }
      triangles_[t] = {{e.from, e.to, x_index}, {0, 0, e.outside}};
      alive_[t] = true;
      // The outside triangle's neighbour across (from, to) is opposite its third vertex.
      Triangle& outside = triangles_[e.outside];
      for (int j = 0; j < 3; ++j)
        if (outside.v[j] != e.from && outside.v[j] != e.to) outside.nb[j] = t;
      starting_at_[e.from] = t;
      made_.push_back(t);
    }
    for (std::uint32_t t : made_) {
      const std::uint32_t next = starting_at_[triangles_[t].v[1]];
      triangles_[t].nb[0] = next;
      triangles_[next].nb[1] = t;
    }
    last_ = made_.back();
  }

  struct BoundaryEdge {
    std::uint32_t from, to, outside;
  };

  std::vector<Vec<2>> points_;
  std::uint32_t infinite_;
  std::vector<Triangle> triangles_;
  std::vector<bool> alive_;
  std::vector<std::uint32_t> in_cavity_;
  std::uint32_t stamp_ = 0;
  std::vector<std::uint32_t> cavity_;
  std::vector<BoundaryEdge> boundary_;
  std::vector<std::uint32_t> starting_at_;
  std::vector<std::uint32_t> made_;
  std::uint32_t last_ = 0;
};

}  // namespace

std::vector<DelaunayEdge> delaunay_edges(std::span<const Vec<2>> sites,
                                         std::span<const PointId> subset) {
  constexpr PointId none{UINT32_MAX};
  std::vector<DelaunayEdge> edges;
  if (subset.size() < 2) return edges;
  std::vector<Vec<2>> points(subset.size());
  for (std::size_t i = 0; i < subset.size(); ++i) points[i] = sites[index(subset[i])];
  Triangulator triangulator(points);
  auto add = [&](PointId a, PointId b, PointId apex) {
    if (index(b) < index(a)) std::swap(a, b);
    edges.push_back({a, b, {apex, none}, apex == none ? 0 : 1});
  };
  if (!triangulator.run()) {
    std::vector<std::uint32_t> order(subset.size());
    for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::uint32_t i, std::uint32_t j) {
      return points[i].x() != points[j].x() ? points[i].x() < points[j].x()
                                            : points[i].y() < points[j].y();
    });
    for (std::size_t k = 1; k < order.size(); ++k)
      add(subset[order[k - 1]], subset[order[k]], none);
  } else {
    triangulator.for_each_triangle([&](const std::array<std::uint32_t, 3>& v) {
      for (int i = 0; i < 3; ++i) add(subset[v[(i + 1) % 3]], subset[v[(i + 2) % 3]], subset[v[i]]);
    });
  }
  std::sort(edges.begin(), edges.end(), [](const DelaunayEdge& e, const DelaunayEdge& f) {
    return index(e.a) != index(f.a) ? index(e.a) < index(f.a) : index(e.b) < index(f.b);
  });
  // An edge seen from both its triangles: one entry with both apexes.
  std::size_t out = 0;
  for (std::size_t k = 0; k < edges.size(); ++k) {
    if (out > 0 && edges[out - 1].a == edges[k].a && edges[out - 1].b == edges[k].b) {
      edges[out - 1].apex[1] = edges[k].apex[0];
      edges[out - 1].apexes = 2;
    } else {
      edges[out++] = edges[k];
    }
  }
  edges.resize(out);
  return edges;
}

}  // namespace cdf
