#include "dim3/offset_surfaces.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/index_pairs.h"
#include "core/leaf_adjacency.h"
#include "core/levels.h"
#include "core/nearest_candidates.h"
#include "core/offset_nodes.h"
#include "core/predicates.h"
#include "core/refine.h"
#include "core/root.h"
#include "core/stopwatch.h"

namespace cdf {
OffsetSurfaces offset_surfaces(const PointSet<3>& input, const OffsetSurfaceJob& job) {
  if (input.empty()) throw InputError("the point set is empty");
  Stopwatch clock;
  std::vector<double> levels = with_surface_level(job.levels);
  auto points = std::make_unique<PointSet<3>>(input);
  const Cube<3> root = job.root ? *job.root : default_root(*points, levels.back());
  require_inside(*points, root);
  const RefineOptions options{.min_leaf = job.min_leaf,
                              .max_leaves = job.max_leaves,
                              .subsamples = job.subsamples,
                              .progress = job.progress};
  const CrossesLevel holds(levels);
  Field<3> field = refine_root_down(*points, root, options, holds);
  PhaseSeconds seconds{{"refine", clock.lap()}};
  // Nodes, and so joins and samples, are only in leaves holding a level (the surface's leaves
  // hold points).
  const auto holding = [&](NodeId leaf) {
    const Node<3>& node = field.tree().node(leaf);
    return holds(CellView<3>{node, {field.dmin2(leaf), field.dmax2(leaf)}, {}, field.tree()});
  };
  const LeafAdjacency<3> adjacency(field.tree(), Neighbourhood::face, holding);
  const NearestCandidates<3> nearest(field, adjacency, holding);
  seconds.emplace_back("neighbours", clock.lap());

  OffsetSurfaces out{std::move(points), std::move(levels), std::move(field), {}, {}, {}, {}, {}};
  const PointSet<3>& surface = *out.points;
  const SurfaceNodes<3> level0 = surface_nodes(out.field, adjacency);
  std::vector<std::uint32_t> node_of_leaf(adjacency.size(), LeafAdjacency<3>::none);
  for (std::uint32_t n = 0; n < level0.leaf.size(); ++n) node_of_leaf[level0.leaf[n]] = n;
  out.nodes = level0.position;
  out.level.assign(out.nodes.size(), 0);
  std::vector<std::uint32_t> leaf_of_node = level0.leaf;
  for (std::uint32_t a = 0; a < adjacency.size(); ++a) {
    if (node_of_leaf[a] == LeafAdjacency<3>::none) continue;
    for (const auto& n : adjacency.neighbours_of(a))
      if (n.contact == Contact::face && a < n.leaf &&
          node_of_leaf[n.leaf] != LeafAdjacency<3>::none)
        out.edges.push_back({node_of_leaf[a], node_of_leaf[n.leaf]});
  }
  const OffsetNodes<3> offsets =
      offset_nodes(out.field, adjacency, nearest, out.levels, job.subsamples);
  const auto first = static_cast<std::uint32_t>(out.nodes.size());
  out.nodes.insert(out.nodes.end(), offsets.position.begin(), offsets.position.end());
  out.level.insert(out.level.end(), offsets.level.begin(), offsets.level.end());
  leaf_of_node.insert(leaf_of_node.end(), offsets.leaf.begin(), offsets.leaf.end());
  for (const auto& [a, b] : offsets.joins) out.edges.push_back({first + a, first + b});
  sort_index_pairs(out.edges);
  seconds.emplace_back("nodes", clock.lap());

  // A node lies in its leaf, where the nearest point is among the leaf's nearest candidates.
  out.wall_distance.reserve(out.nodes.size());
  for (std::size_t n = 0; n < out.nodes.size(); ++n) {
    double best = std::numeric_limits<double>::infinity();
    for (const PointId p : nearest.of(leaf_of_node[n]))
      best = std::min(best, (surface[p] - out.nodes[n]).squaredNorm());
    out.wall_distance.push_back(std::sqrt(best));
  }
  seconds.emplace_back("wall_distance", clock.lap());
  out.seconds = std::move(seconds);
  return out;
}

}  // namespace cdf
