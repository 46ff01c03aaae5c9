#include "algorithms/voronoi_edges_3d.h"

#include <algorithm>
#include <numeric>

#include "core/distinct_sites.h"
#include "core/errors.h"
#include "core/nearest_refinement.h"
#include "core/robust_predicates.h"
#include "core/root.h"
#include "dim3/tetrahedralization.h"
#include "dim3/voronoi_vertices.h"

namespace cdf {
namespace {

/// Whether the circumcentre lies in the closed box of a leaf under n whose Morton key is in
/// `marked` (sorted): an exact descent, down both sides of a splitting plane it lies on.
bool in_marked_leaf(const Tree<3>& tree, NodeId n, const Circumcentre& c,
                    std::span<const std::uint64_t> marked) {
  const Node<3>& node = tree.node(n);
  if (node.is_leaf())
    return std::binary_search(marked.begin(), marked.end(), morton_key<3>(node.anchor));
  std::array<int, 3> side{};
  for (int a = 0; a < 3; ++a)
    side[a] = c.side(a, tree.lattice_coord(a, node.anchor[a] + Tree<3>::cells(node.level + 1)));
  for (int k = 0; k < Dim<3>::children; ++k) {
    bool holds = true;
    for (int a = 0; a < 3 && holds; ++a) holds = (k >> a) & 1 ? side[a] >= 0 : side[a] <= 0;
    if (holds && in_marked_leaf(tree, tree.child(n, k), c, marked)) return true;
  }
  return false;
}

/// Appends the tetrahedra of the sites in `shared` (sorted indices) whose circumcentre lies
/// outside the root or in one of the marked leaves: exactly the Delaunay tetrahedra centred
/// there, when `shared` holds every site nearest somewhere in those regions.
void shared_tetrahedra(const Tree<3>& tree, std::span<const Vec<3>> sites,
                       std::span<const PointId> shared, std::span<const std::uint64_t> marked,
                       std::vector<std::array<std::uint32_t, 4>>& found) {
  std::vector<std::uint32_t> order(shared.size());
  for (std::size_t i = 0; i < shared.size(); ++i) order[i] = index(shared[i]);
  const auto t = delaunay_tetrahedralization(sites, order);
  if (!t) return;
  const Box<3> root = tree.root_box();
  for (std::array<std::uint32_t, 4> v : t->tetrahedra) {
    const Circumcentre c({sites[v[0]], sites[v[1]], sites[v[2]], sites[v[3]]});
    if (c.in(root) && !in_marked_leaf(tree, Tree<3>::root(), c, marked)) continue;
    std::sort(v.begin(), v.end());
    found.push_back(v);
  }
}

/// The Delaunay tetrahedra from the octree (thesis 6.2): each leaf, with its candidates cut to
/// those that may be nearest in it, finds the tetrahedra whose circumcentre it holds. Two kinds
/// of region are decided together, by one tetrahedralisation of the sites nearest in them: the
/// leaves whose lists stay long (many sites nearly co-spherical, as at the centre of a sphere
/// of sites), and the outside of the root, whose nearest sites have cells crossing the root's
/// boundary and so are nearest in the leaves along it.
std::vector<std::array<std::uint32_t, 4>> octree_tetrahedra(const PointSet<3>& points,
                                                            const Cube<3>& root,
                                                            const VoronoiJob3d& job,
                                                            VoronoiEdges3d& out) {
  const std::span<const Vec<3>> sites = points.coords();
  std::vector<std::array<std::uint32_t, 4>> found;
  std::vector<bool> taken(sites.size(), false);
  std::vector<PointId> shared;
  std::vector<std::uint64_t> long_leaves;
  const auto share = [&](std::span<const PointId> list) {
    for (const PointId p : list) {
      if (!taken[index(p)]) {
        taken[index(p)] = true;
        shared.push_back(p);
      }
    }
  };
  NearestRefinement rule;
  rule.limit = job.candidate_limit;
  // In space a cell 64 times smaller than its distance to the sites (the plane's rule) means
  // 64^3 cells around nearly co-spherical sites; 4 keeps the leaves few (measured on uniform,
  // clustered and sphere sites), and the lists left long go to the shared tetrahedralisation.
  rule.resolution = 4;
  rule.max_leaves = job.max_leaves;
  rule.progress = job.progress;
  const Tree<3> tree = refine_for_nearest<3>(
      points, root, rule,
      [&](const Node<3>& node, const Box<3>& box, std::span<const PointId> nearest) {
        if (nearest.size() <= quadruple_limit) {
          centred_quadruples(sites, nearest, box, found);
        } else {
          long_leaves.push_back(morton_key<3>(node.anchor));
          share(nearest);
        }
        if (on_root_boundary(node)) share(nearest);
      });
  out.leaves = tree.leaf_count();
  out.triangulated_leaves = long_leaves.size();
  out.shared_sites = shared.size();
  std::sort(long_leaves.begin(), long_leaves.end());
  shared_tetrahedra(tree, sites, shared, long_leaves, found);
  // A circumcentre on a face shared by leaves is found in each.
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  for (auto& v : found)
    if (orient(sites[v[0]], sites[v[1]], sites[v[2]], sites[v[3]]) < 0) std::swap(v[0], v[1]);
  return found;
}

/// The edges of tetrahedra, as sorted keys of input indices.
std::vector<std::uint64_t> edge_keys(std::span<const std::array<std::uint32_t, 2>> edges,
                                     std::span<const std::uint32_t> input) {
  std::vector<std::uint64_t> keys;
  keys.reserve(edges.size());
  for (const auto& [a, b] : edges)
    keys.push_back(std::uint64_t{std::min(input[a], input[b])} << 32 |
                   std::max(input[a], input[b]));
  std::sort(keys.begin(), keys.end());
  return keys;
}

}  // namespace

VoronoiEdges3d voronoi_edges_3d(std::span<const Vec<3>> sites, const VoronoiJob3d& job) {
  Stopwatch clock;
  VoronoiEdges3d out;
  if (job.root) {
    const Box<3> box = Box<3>::cube(job.root->lo, job.root->side);
    for (std::size_t i = 0; i < sites.size(); ++i)
      if (!box.contains(sites[i]))
        throw InputError("site " + std::to_string(i) + " lies outside the root");
  }
  if (sites.empty()) throw InputError("needs at least 4 distinct sites, got 0");
  DistinctSites<3> distinct = distinct_sites<3>(sites);
  out.site_count = distinct.coords.size();
  out.duplicates = sites.size() - out.site_count;
  if (out.site_count < 4)
    throw InputError("needs at least 4 distinct sites, got " + std::to_string(out.site_count));
  std::vector<std::uint32_t> order(out.site_count);
  std::iota(order.begin(), order.end(), 0u);
  out.seconds.emplace_back("sites", clock.lap());
  std::vector<std::array<std::uint32_t, 4>> tetrahedra;
  std::vector<std::array<std::uint32_t, 2>> edges;
  if (job.method == Voronoi3dMethod::incremental) {
    if (auto t = delaunay_tetrahedralization(distinct.coords, order)) {
      tetrahedra = std::move(t->tetrahedra);
      edges = std::move(t->edges);
    }
    out.seconds.emplace_back("tetrahedralisation", clock.lap());
  } else {
    const PointSet<3> points(std::move(distinct.coords));
    const Cube<3> root = job.root ? *job.root : default_root(points, 0.0);
    tetrahedra = octree_tetrahedra(points, root, job, out);
    edges = tetrahedra_edges(tetrahedra, out.site_count);
    out.seconds.emplace_back("refine and search", clock.lap());
  }
  // Sites spanning space have at least one tetrahedron, by either method.
  if (tetrahedra.empty())
    throw InputError("the sites all lie on one plane: use --dim 2 for planar sites");
  const std::vector<std::uint64_t> keys = edge_keys(edges, distinct.input_index);
  out.edges.reserve(keys.size());
  for (const std::uint64_t k : keys)
    out.edges.push_back({std::uint32_t(k >> 32), std::uint32_t(k)});
  out.tetrahedra.reserve(tetrahedra.size());
  const auto input = [&](std::uint32_t v) { return distinct.input_index[v]; };
  for (const auto& v : tetrahedra)
    out.tetrahedra.push_back({input(v[0]), input(v[1]), input(v[2]), input(v[3])});
  out.seconds.emplace_back("edges", clock.lap());
  return out;
}

}  // namespace cdf
