#include "dim3/tetrahedralization.h"

#include <algorithm>
#include <cassert>

#include "core/robust_predicates.h"
#include "dim3/perturbed_in_sphere.h"

namespace cdf {
namespace {

constexpr std::uint32_t infinite = UINT32_MAX;  ///< the vertex at infinity
constexpr std::uint32_t none = UINT32_MAX;      ///< no tetrahedron

/// Neighbour i lies across the face opposite vertex i. Every tetrahedron is positively
/// oriented, the vertex at infinity counting as a point beyond the hull face it stands on.
struct Tet {
  std::array<std::uint32_t, 4> v;
  std::array<std::uint32_t, 4> n;
};

bool collinear(const Vec<3>& a, const Vec<3>& b, const Vec<3>& c) {
  for (int axis = 0; axis < 3; ++axis) {
    const auto plane = [&](const Vec<3>& x) {
      return Vec<2>(x[(axis + 1) % 3], x[(axis + 2) % 3]);
    };
    if (orientation<2>({plane(a), plane(b), plane(c)}) != 0) return false;
  }
  return true;
}

class Builder {
 public:
  explicit Builder(std::span<const Vec<3>> sites) : sites_(sites) {}

  void start(std::array<std::uint32_t, 4> f) {
    if (orientation_of(f) < 0) std::swap(f[0], f[1]);
    tets_.push_back({f, {none, none, none, none}});
    for (int i = 0; i < 4; ++i) {
      // The face opposite f[i] seen from beyond: f[i] becomes the vertex at infinity, and a
      // swap of two others restores the positive orientation.
      Tet t{f, {none, none, none, none}};
      t.v[i] = infinite;
      std::swap(t.v[(i + 1) % 4], t.v[(i + 2) % 4]);
      tets_.push_back(t);
    }
    for (std::uint32_t a = 0; a < 5; ++a)
      for (std::uint32_t b = 0; b < 5; ++b)
        if (a != b) link_if_sharing_face(a, b);
    mark_.assign(tets_.size(), 0);
    dead_.assign(tets_.size(), 0);
    last_ = 0;
  }

  void insert(std::uint32_t site) {
    const Vec<3>& p = sites_[site];
    stamp_ += 2;
    const std::uint32_t first = locate(p);
    // The cavity: the tetrahedra whose perturbed sphere holds p, connected to the first.
    cavity_.assign(1, first);
    mark_[first] = stamp_;
    boundary_.clear();
    for (std::size_t k = 0; k < cavity_.size(); ++k) {
      const std::uint32_t t = cavity_[k];
      for (int i = 0; i < 4; ++i) {
        const std::uint32_t m = tets_[t].n[i];
        if (mark_[m] != stamp_ && mark_[m] != stamp_ + 1) {
          const bool inside = conflicts(m, p);
          mark_[m] = inside ? stamp_ : stamp_ + 1;
          if (inside) cavity_.push_back(m);
        }
        if (mark_[m] == stamp_ + 1) boundary_.push_back({t, i, 0});
      }
    }
    fill(site);
  }

  Tetrahedralization result() const {
    Tetrahedralization out;
    for (std::size_t t = 0; t < tets_.size(); ++t) {
      const auto& v = tets_[t].v;
      if (!dead_[t] && std::find(v.begin(), v.end(), infinite) == v.end())
        out.tetrahedra.push_back(v);
    }
    out.edges = tetrahedra_edges(out.tetrahedra, sites_.size());
    return out;
  }

 private:
  int orientation_of(const std::array<std::uint32_t, 4>& v) const {
    return cdf::orient(sites_[v[0]], sites_[v[1]], sites_[v[2]], sites_[v[3]]);
  }

  /// The orientation of t with vertex i moved to p: negative when p lies beyond face i.
  int orient_replaced(const Tet& t, int i, const Vec<3>& p) const {
    const auto at = [&](int k) -> const Vec<3>& { return k == i ? p : sites_[t.v[k]]; };
    return cdf::orient(at(0), at(1), at(2), at(3));
  }

  int infinite_index(const Tet& t) const {
    for (int k = 0; k < 4; ++k)
      if (t.v[k] == infinite) return k;
    return -1;
  }

  bool conflicts(std::uint32_t t, const Vec<3>& p) const {
    const Tet& tet = tets_[t];
    const int k = infinite_index(tet);
    if (k < 0) {
      return perturbed_in_sphere(sites_[tet.v[0]], sites_[tet.v[1]], sites_[tet.v[2]],
                                 sites_[tet.v[3]], p) > 0;
    }
    // Beyond the hull face; on its plane, inside its circumcircle, which is where the finite
    // tetrahedron behind the face has p inside its sphere.
    const int o = orient_replaced(tet, k, p);
    return o > 0 || (o == 0 && conflicts(tet.n[k], p));
  }

  /// A tetrahedron in conflict with p: the finite one holding it, or an infinite one whose hull
  /// face p lies beyond, found by a visibility walk from the last tetrahedron made.
  std::uint32_t locate(const Vec<3>& p) {
    std::uint32_t t = last_;
    const int k = infinite_index(tets_[t]);
    if (k >= 0) {
      if (conflicts(t, p)) return t;
      t = tets_[t].n[k];
    }
    for (std::size_t steps = 0;; ++steps) {
      assert(steps <= 4 * tets_.size());
      const Tet& tet = tets_[t];
      if (infinite_index(tet) >= 0) return t;
      // Faces tried from a rotating start, so that no walk can circle.
      const int offset = int(steps % 4);
      int across = -1;
      for (int j = 0; j < 4 && across < 0; ++j) {
        const int i = (j + offset) % 4;
        if (orient_replaced(tet, i, p) < 0) across = i;
      }
      if (across < 0) return t;
      t = tet.n[across];
    }
  }

  /// Replaces the cavity by the tetrahedra joining p to its boundary faces.
  void fill(std::uint32_t site) {
    // The new tetrahedra are read off the cavity before its slots are reused.
    made_.clear();
    for (auto& [t, i, back] : boundary_) {
      // Which face of the outside neighbour it is, while the cavity's numbers are unique.
      const Tet& across = tets_[tets_[t].n[i]];
      back = int(std::find(across.n.begin(), across.n.end(), t) - across.n.begin());
      Tet nt = tets_[t];
      nt.v[i] = site;
      const std::uint32_t outside = nt.n[i];
      nt.n = {none, none, none, none};
      nt.n[i] = outside;
      made_.push_back(nt);
    }
    for (const std::uint32_t t : cavity_) {
      dead_[t] = 1;
      free_.push_back(t);
    }
    open_.clear();
    std::uint32_t made = none;
    for (std::size_t b = 0; b < boundary_.size(); ++b) {
      const auto [t, i, back] = boundary_[b];
      const std::uint32_t id = allocate(made_[b]);
      tets_[made_[b].n[i]].n[back] = id;
      // The faces through p pair up across the two vertices they share besides p.
      for (int j = 0; j < 4; ++j) {
        if (j == i) continue;
        std::array<std::uint32_t, 2> shared{};
        for (int k = 0, m = 0; k < 4; ++k)
          if (k != i && k != j) shared[m++] = tets_[id].v[k];
        const std::uint64_t key =
            (std::uint64_t{std::min(shared[0], shared[1])} << 32) | std::max(shared[0], shared[1]);
        const auto match = std::find_if(open_.begin(), open_.end(),
                                        [&](const OpenFace& f) { return f.key == key; });
        if (match == open_.end()) {
          open_.push_back({key, id, j});
        } else {
          tets_[id].n[j] = match->tet;
          tets_[match->tet].n[match->face] = id;
          *match = open_.back();
          open_.pop_back();
        }
      }
      made = id;
    }
    assert(open_.empty());
    last_ = made;
  }

  std::uint32_t allocate(const Tet& t) {
    if (!free_.empty()) {
      const std::uint32_t id = free_.back();
      free_.pop_back();
      tets_[id] = t;
      dead_[id] = 0;
      return id;
    }
    tets_.push_back(t);
    dead_.push_back(0);
    mark_.push_back(0);
    return static_cast<std::uint32_t>(tets_.size() - 1);
  }

  void link_if_sharing_face(std::uint32_t a, std::uint32_t b) {
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t missing = tets_[a].v[i];
      bool shares = std::find(tets_[b].v.begin(), tets_[b].v.end(), missing) == tets_[b].v.end();
      for (int k = 0; k < 4 && shares; ++k)
        shares = k == i ||
                 std::find(tets_[b].v.begin(), tets_[b].v.end(), tets_[a].v[k]) != tets_[b].v.end();
      if (shares) tets_[a].n[i] = b;
    }
  }

  struct OpenFace {
    std::uint64_t key;  ///< the two vertices besides p, lower first
    std::uint32_t tet;
    int face;
  };
  struct Boundary {
    std::uint32_t tet;
    int face;
    int back;  ///< the face of the outside neighbour it shares
  };

  std::span<const Vec<3>> sites_;
  std::vector<Tet> tets_, made_;
  std::vector<char> dead_;
  std::vector<std::uint32_t> free_, mark_, cavity_;
  std::vector<Boundary> boundary_;
  std::vector<OpenFace> open_;
  std::uint32_t stamp_ = 0, last_ = 0;
};

/// Positions in `order` of four sites spanning space, the first three not on one line; none
/// (an empty result) when every site lies on one plane.
std::vector<std::size_t> first_spanning_sites(std::span<const Vec<3>> sites,
                                              std::span<const std::uint32_t> order) {
  if (order.size() < 4) return {};
  std::size_t c = 2;
  while (c < order.size() && collinear(sites[order[0]], sites[order[1]], sites[order[c]])) ++c;
  if (c >= order.size()) return {};
  std::size_t d = c + 1;
  while (d < order.size() &&
         orientation<3>({sites[order[0]], sites[order[1]], sites[order[c]], sites[order[d]]}) == 0)
    ++d;
  if (d >= order.size()) return {};
  return {0, 1, c, d};
}

}  // namespace

std::vector<std::array<std::uint32_t, 2>> tetrahedra_edges(
    std::span<const std::array<std::uint32_t, 4>> tetrahedra, std::size_t site_count) {
  // Each edge is in several tetrahedra: bucketed by its lower site, then each short bucket
  // sorted and made unique.
  std::vector<std::uint32_t> begin(site_count + 1, 0);
  const auto for_each_edge = [&](auto&& visit) {
    for (const auto& v : tetrahedra)
      for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b) visit(std::min(v[a], v[b]), std::max(v[a], v[b]));
  };
  for_each_edge([&](std::uint32_t lo, std::uint32_t) { ++begin[lo + 1]; });
  for (std::size_t i = 0; i < site_count; ++i) begin[i + 1] += begin[i];
  std::vector<std::uint32_t> upper(begin.back()), fill(begin.begin(), begin.end() - 1);
  for_each_edge([&](std::uint32_t lo, std::uint32_t hi) { upper[fill[lo]++] = hi; });
  std::vector<std::array<std::uint32_t, 2>> edges;
  for (std::uint32_t lo = 0; lo < site_count; ++lo) {
    const auto first = upper.begin() + begin[lo], last = upper.begin() + begin[lo + 1];
    std::sort(first, last);
    for (auto it = first; it != last; ++it)
      if (it == first || *it != *(it - 1)) edges.push_back({lo, *it});
  }
  return edges;
}

std::optional<Tetrahedralization> delaunay_tetrahedralization(
    std::span<const Vec<3>> sites, std::span<const std::uint32_t> order) {
  const std::vector<std::size_t> first = first_spanning_sites(sites, order);
  if (first.empty()) return std::nullopt;
  Builder builder(sites);
  builder.start({order[first[0]], order[first[1]], order[first[2]], order[first[3]]});
  for (std::size_t k = 0; k < order.size(); ++k)
    if (std::find(first.begin(), first.end(), k) == first.end()) builder.insert(order[k]);
  return builder.result();
}

}  // namespace cdf
