#include "algorithms/voronoi_mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>
#include <unordered_set>

#include "core/distinct_sites.h"
#include "core/errors.h"
#include "core/nearest_refinement.h"
#include "core/predicates.h"
#include "core/robust_predicates.h"
#include "core/root.h"
#include "dim2/delaunay.h"
#include "dim2/delaunay_faces.h"
#include "dim2/edge_grid.h"
#include "dim2/segment_conflict.h"
#include "dim2/voronoi_edge.h"

namespace cdf {
namespace {

/// Leaves with lists up to this long test every pair against all others; longer lists (only
/// where refinement cannot shorten them) are cut to each pair's triangle apexes first.
constexpr std::size_t pairwise_limit = 8;

bool lexicographic(const Vec<2>& a, const Vec<2>& b) {
  return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
}

std::uint64_t key(std::uint32_t a, std::uint32_t b) {
  return (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
}

/// The edges found so far, as keys in one open-addressed table (key 0, the pair 0-0, never
/// occurs): the search skips a pair it has already found in a neighbouring leaf. A pair's slots
/// follow its lower site, so that leaves visited along the Morton curve, whose sites are
/// numbered along it too, touch nearby slots.
class EdgeSet {
 public:
  explicit EdgeSet(std::size_t sites) {
    std::size_t capacity = 16;
    while (capacity < 8 * sites) capacity *= 2;
    slots_.assign(capacity, 0);
  }
  bool contains(std::uint64_t k) const {
    for (std::size_t i = slot(k);; i = (i + 1) & (slots_.size() - 1)) {
      if (slots_[i] == k) return true;
      if (slots_[i] == 0) return false;
    }
  }
  void insert(std::uint64_t k) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    std::size_t i = slot(k);
    while (slots_[i] != 0 && slots_[i] != k) i = (i + 1) & (slots_.size() - 1);
    size_ += slots_[i] == 0;
    slots_[i] = k;
  }
  /// The keys, ascending.
  std::vector<std::uint64_t> sorted() const {
    std::vector<std::uint64_t> out;
    out.reserve(size_);
    for (const std::uint64_t k : slots_)
      if (k != 0) out.push_back(k);
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  std::size_t slot(std::uint64_t k) const {
    // Eight slots per lower site (it has three edges to higher ones on average), picked by b.
    const std::uint64_t a = k >> 32, b = k & 0xffffffffu;
    return std::size_t((a << 3) | ((b * 0x9E3779B1u) >> 29 & 7)) & (slots_.size() - 1);
  }
  void grow() {
    std::vector<std::uint64_t> old(slots_.size() * 2, 0);
    old.swap(slots_);
    size_ = 0;
    for (const std::uint64_t k : old)
      if (k != 0) insert(k);
  }
  std::vector<std::uint64_t> slots_;
  std::size_t size_ = 0;
};

/// The pairs of sites that share a Voronoi edge of positive length: in each leaf over its
/// candidates, outside the root over the sites whose cells may reach it.
class EdgeSearch {
 public:
  EdgeSearch(const PointSet<2>& points, VoronoiCounts& counts)
      : points_(points),
        sites_(points.coords()),
        counts_(counts),
        taken_(points.size(), false),
        found_(points.size()) {}

  /// Decides the pairs of a leaf from its cut candidate list.
  void leaf(const Node<2>& node, const Box<2>& box, std::span<const PointId> nearest) {
    search(nearest, box, Region::inside);
    if (!on_root_boundary(node)) return;
    // A cell reaching outside the root crosses its boundary, inside some leaf along it.
    for (const PointId p : nearest) {
      if (!taken_[index(p)]) {
        taken_[index(p)] = true;
        outside_.push_back(p);
      }
    }
  }

  /// Decides the pairs outside the root; the edges found, as sorted keys.
  std::vector<std::uint64_t> finish(const Box<2>& root) {
    counts_.outside_sites = outside_.size();
    by_triangulation(outside_, root, Region::outside);
    return found_.sorted();
  }

 private:
  void search(std::span<const PointId> candidates, const Box<2>& box, Region region) {
    if (candidates.size() < 2) return;
    if (candidates.size() > pairwise_limit) {
      ++counts_.triangulated_leaves;
      by_triangulation(candidates, box, region);
      return;
    }
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      for (std::size_t j = i + 1; j < candidates.size(); ++j) {
        const std::uint64_t k = key(index(candidates[i]), index(candidates[j]));
        if (found_.contains(k)) continue;
        ++counts_.pair_tests;
        if (voronoi_edge_meets(sites_, candidates[i], candidates[j], candidates, box, region))
          found_.insert(k);
      }
    }
  }

  /// Within the region the Voronoi diagram of the list is that of all sites; a pair's edge in it
  /// is bounded by the circumcentres of its triangles, so their apexes are the only others.
  void by_triangulation(std::span<const PointId> list, const Box<2>& box, Region region) {
    for (const DelaunayEdge& e : delaunay_edges(sites_, list)) {
      const std::uint64_t k = key(index(e.a), index(e.b));
      if (found_.contains(k)) continue;
      ++counts_.pair_tests;
      const std::span<const PointId> apexes(e.apex.data(), std::size_t(e.apexes));
      if (voronoi_edge_meets(sites_, e.a, e.b, apexes, box, region)) found_.insert(k);
    }
  }

  const PointSet<2>& points_;
  std::span<const Vec<2>> sites_;
  VoronoiCounts& counts_;
  std::vector<bool> taken_;
  std::vector<PointId> outside_;
  EdgeSet found_;
};

/// The triangles a boundary segment that is no Delaunay edge passes through: each has an edge
/// the segment meets other than at a shared end.
std::vector<bool> passed_by_missing(
    const PointSet<2>& points,
    const std::unordered_map<std::uint64_t, std::array<std::uint32_t, 2>>& sides,
    std::span<const BoundarySegment> segments, std::size_t triangle_count) {
  const std::span<const Vec<2>> xy = points.coords();
  std::vector<bool> passed(triangle_count, false);
  std::vector<std::uint32_t> missing;
  for (std::uint32_t i = 0; i < segments.size(); ++i)
    if (!sides.contains(key(segments[i][0], segments[i][1]))) missing.push_back(i);
  if (missing.empty()) return passed;
  double length = 0;
  for (const std::uint32_t i : missing)
    length += (xy[segments[i][1]] - xy[segments[i][0]]).norm() / double(missing.size());
  EdgeGrid grid(points.bounds(), length, missing.size());
  for (const std::uint32_t i : missing) grid.insert(i, xy[segments[i][0]], xy[segments[i][1]]);
  for (const auto& [k, two] : sides) {
    const Vec<2>&p = xy[k >> 32], &q = xy[k & 0xffffffffu];
    if (!grid.any_near(p, q, [&](std::uint32_t i) {
          return segments_conflict(p, q, xy[segments[i][0]], xy[segments[i][1]]);
        }))
      continue;
    for (const std::uint32_t t : two)
      if (t != UINT32_MAX) passed[t] = true;
  }
  return passed;
}

/// Marks the triangles inside holes: those on the right of a boundary segment, and every
/// triangle reached from them without crossing one. Where a segment is no Delaunay edge (a
/// site too near it), no edge stops the flood: the triangles it passes through are marked when
/// reached but lead no further, so the flood stays on the hole's side of it.
std::vector<bool> in_holes(const PointSet<2>& points,
                           std::span<const std::array<std::uint32_t, 3>> triangles,
                           std::span<const BoundarySegment> segments) {
  std::unordered_map<std::uint64_t, std::array<std::uint32_t, 2>> sides;
  sides.reserve(triangles.size() * 2);
  constexpr std::uint32_t none = UINT32_MAX;
  for (std::uint32_t t = 0; t < triangles.size(); ++t) {
    for (int i = 0; i < 3; ++i) {
      auto [it, fresh] = sides.try_emplace(key(triangles[t][i], triangles[t][(i + 1) % 3]),
                                           std::array<std::uint32_t, 2>{t, none});
      if (!fresh) it->second[1] = t;
    }
  }
  const std::vector<bool> stops = passed_by_missing(points, sides, segments, triangles.size());
  std::unordered_set<std::uint64_t> boundary;
  for (const auto& s : segments) boundary.insert(key(s[0], s[1]));
  std::vector<bool> hole(triangles.size(), false);
  std::vector<std::uint32_t> stack;
  for (const auto& s : segments) {
    const auto it = sides.find(key(s[0], s[1]));
    if (it == sides.end()) continue;
    for (const std::uint32_t t : it->second) {
      if (t == none) continue;
      // The triangle runs b -> a along the segment a -> b when it lies on the segment's right.
      const auto& v = triangles[t];
      for (int i = 0; i < 3; ++i) {
        if (v[i] == s[1] && v[(i + 1) % 3] == s[0] && !hole[t]) {
          hole[t] = true;
          if (!stops[t]) stack.push_back(t);
        }
      }
    }
  }
  while (!stack.empty()) {
    const std::uint32_t t = stack.back();
    stack.pop_back();
    for (int i = 0; i < 3; ++i) {
      const std::uint64_t k = key(triangles[t][i], triangles[t][(i + 1) % 3]);
      if (boundary.count(k)) continue;
      for (const std::uint32_t u : sides.find(k)->second) {
        if (u != none && !hole[u]) {
          hole[u] = true;
          if (!stops[u]) stack.push_back(u);
        }
      }
    }
  }
  return hole;
}

void check_segments(std::span<const Vec<2>> coords, std::span<const BoundarySegment> segments) {
  const auto clash = first_conflicting_segments(coords, segments);
  if (clash[0] >= 0)
    throw InputError("segments " + std::to_string(clash[0] + 1) + " and " +
                     std::to_string(clash[1] + 1) + " cross or overlap: holes may not overlap");
}

}  // namespace

VoronoiInput with_boundary(std::vector<Vec<2>> sites, const PolyFile& poly) {
  std::map<std::pair<double, double>, std::uint32_t> at;
  for (std::uint32_t i = 0; i < sites.size(); ++i) at.try_emplace({sites[i].x(), sites[i].y()}, i);
  std::vector<std::uint32_t> of_vertex;
  for (const Vec<2>& v : poly.vertices) {
    const auto [it, fresh] =
        at.try_emplace({v.x(), v.y()}, static_cast<std::uint32_t>(sites.size()));
    if (fresh) sites.push_back(v);
    of_vertex.push_back(it->second);
  }
  VoronoiInput input{std::move(sites), {}};
  for (const auto& s : poly.segments) input.segments.push_back({of_vertex[s[0]], of_vertex[s[1]]});
  return input;
}

VoronoiMesh mesh_voronoi(std::span<const Vec<2>> input, const VoronoiJob& job) {
  Stopwatch clock;
  PhaseSeconds seconds;
  VoronoiCounts counts;
  DistinctSites<2> distinct = distinct_sites<2>(input);
  counts.duplicates = input.size() - distinct.coords.size();
  if (distinct.coords.size() < 3)
    throw InputError("needs at least 3 distinct sites, got " +
                     std::to_string(distinct.coords.size()));
  std::vector<BoundarySegment> segments;
  for (const auto& s : job.segments) {
    if (std::max(s[0], s[1]) >= input.size())
      throw InputError("a segment refers to site " + std::to_string(std::max(s[0], s[1])) +
                       ", beyond the " + std::to_string(input.size()) + " sites");
    segments.push_back({distinct.of_input[s[0]], distinct.of_input[s[1]]});
    if (segments.back()[0] == segments.back()[1])
      throw InputError("a segment joins two sites at the same position");
  }
  const std::size_t site_count = distinct.coords.size();
  std::vector<Vec<2>> all = distinct.coords;
  if (!segments.empty()) {
    // The boundary's tests square lengths across the sites before any root is made.
    Vec<2> lo = all[0], hi = all[0];
    for (const Vec<2>& p : all) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    require_finite_squares((hi - lo).maxCoeff());
    bool collinear = true;
    for (std::size_t k = 2; k < site_count && collinear; ++k)
      collinear = orient(all[0], all[1], all[k]) == 0;
    if (collinear) throw InputError("the sites all lie on one line: there is no hole to keep");
    check_segments(distinct.coords, segments);
    std::vector<Vec<2>> ghosts = ghost_points(distinct.coords, segments);
    // A ghost on a site (or on another ghost) would be a duplicate: it is left out.
    std::sort(ghosts.begin(), ghosts.end(), lexicographic);
    ghosts.erase(std::unique(ghosts.begin(), ghosts.end()), ghosts.end());
    std::vector<Vec<2>> sorted_sites = distinct.coords;
    std::sort(sorted_sites.begin(), sorted_sites.end(), lexicographic);
    for (const Vec<2>& g : ghosts)
      if (!std::binary_search(sorted_sites.begin(), sorted_sites.end(), g, lexicographic))
        all.push_back(g);
    counts.ghosts = all.size() - site_count;
  }
  auto points = std::make_unique<PointSet<2>>(std::move(all));
  const Cube<2> root = job.root ? *job.root : default_root(*points, 0.0);
  const Box<2> root_box = Box<2>::cube(root.lo, root.side);
  for (std::size_t i = 0; i < points->size(); ++i) {
    if (!root_box.contains((*points)[PointId(i)]))
      throw InputError(std::string(i < site_count ? "site " : "ghost point ") +
                       std::to_string(i < site_count ? distinct.input_index[i] : i - site_count) +
                       " lies outside the root");
  }
  seconds.emplace_back("sites", clock.lap());

  EdgeSearch search(*points, counts);
  NearestRefinement rule;
  rule.limit = job.candidate_limit;
  rule.cut_long_leaves = true;  // a leaf's pair test is quadratic in its list
  rule.max_leaves = job.max_leaves;
  rule.progress = job.progress;
  Tree<2> tree = refine_for_nearest<2>(
      *points, root, rule,
      [&](const Node<2>& node, const Box<2>& box, std::span<const PointId> nearest) {
        search.leaf(node, box, nearest);
      });
  std::vector<std::uint64_t> found = search.finish(tree.root_box());
  seconds.emplace_back("refine and search", clock.lap());

  std::vector<std::array<std::uint32_t, 2>> graph(found.size());
  for (std::size_t k = 0; k < found.size(); ++k)
    graph[k] = {std::uint32_t(found[k] >> 32), std::uint32_t(found[k])};
  Triangulated faces = delaunay_faces(points->coords(), graph);
  auto is_site = [&](std::uint32_t v) { return v < site_count; };
  std::vector<std::uint64_t> edges;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  if (segments.empty()) {
    edges = std::move(found);
    for (const auto& d : faces.diagonals) edges.push_back(key(d[0], d[1]));
    triangles = std::move(faces.triangles);
  } else {
    const std::vector<bool> hole = in_holes(*points, faces.triangles, segments);
    for (std::size_t t = 0; t < faces.triangles.size(); ++t) {
      const auto& v = faces.triangles[t];
      if (!is_site(v[0]) || !is_site(v[1]) || !is_site(v[2])) continue;
      if (hole[t]) {
        ++counts.hole_triangles;
        continue;
      }
      triangles.push_back(v);
      for (int i = 0; i < 3; ++i) edges.push_back(key(v[i], v[(i + 1) % 3]));
    }
    for (const auto& s : segments) {
      if (std::binary_search(found.begin(), found.end(), key(s[0], s[1])))
        edges.push_back(key(s[0], s[1]));
      else
        ++counts.missing_segments;
    }
  }
  VoronoiMesh mesh{std::move(points),
                   site_count,
                   std::move(distinct.input_index),
                   std::move(tree),
                   {},
                   {},
                   counts,
                   {}};
  // Back to input indices, ghosts never appearing, sorted by a counting pass on the first.
  auto input_of = [&](std::uint32_t v) { return mesh.input_index[v]; };
  std::vector<std::uint32_t> start(input.size() + 1, 0);
  std::vector<std::array<std::uint32_t, 2>> mapped;
  mapped.reserve(edges.size());
  for (const std::uint64_t k : edges) {
    const auto a = std::uint32_t(k >> 32), b = std::uint32_t(k);
    if (!is_site(a) || !is_site(b)) continue;
    const std::uint32_t i = input_of(a), j = input_of(b);
    mapped.push_back({std::min(i, j), std::max(i, j)});
    ++start[mapped.back()[0] + 1];
  }
  for (std::size_t i = 0; i < input.size(); ++i) start[i + 1] += start[i];
  mesh.edges.resize(mapped.size());
  for (const auto& e : mapped) mesh.edges[start[e[0]]++] = e;
  for (auto first = mesh.edges.begin(); first != mesh.edges.end();) {
    const auto last =
        std::find_if(first, mesh.edges.end(), [&](const auto& e) { return e[0] != (*first)[0]; });
    std::sort(first, last);
    first = last;
  }
  mesh.edges.erase(std::unique(mesh.edges.begin(), mesh.edges.end()), mesh.edges.end());
  for (const auto& t : triangles)
    mesh.triangles.push_back({input_of(t[0]), input_of(t[1]), input_of(t[2])});
  seconds.emplace_back("triangles", clock.lap());
  mesh.seconds = std::move(seconds);
  return mesh;
}

}  // namespace cdf
