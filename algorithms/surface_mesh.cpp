#include "algorithms/surface_mesh.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/leaf_adjacency.h"
#include "core/levels.h"
#include "core/predicates.h"
#include "core/root.h"
#include "core/stopwatch.h"
#include "dim2/edge_collapse.h"
#include "dim2/offset_contours.h"

namespace cdf {
namespace {

/// Refines about the levels and, when regions between objects are merged, wherever nearest
/// points of different objects meet within the largest level.
class SurfacePredicate {
 public:
  SurfacePredicate(const std::vector<double>& levels, const PointSet<2>* objects)
      : levels_(levels), last2_(levels.back() * levels.back()) {
    if (objects) objects_.emplace(*objects);
  }
  bool operator()(const CellView<2>& c) const {
    return levels_(c) || (objects_ && c.bounds.dmin2 < last2_ && (*objects_)(c));
  }

 private:
  CrossesLevel levels_;
  double last2_;
  std::optional<SeveralObjects<2>> objects_;
};

}  // namespace

SurfaceMesh mesh_surface(const Surface& surface, const SurfaceJob& job) {
  if (surface.points.empty()) throw InputError("the surface has no points");
  Stopwatch clock;
  std::vector<double> levels = with_surface_level(job.levels);
  auto points = std::make_unique<PointSet<2>>(surface.points);
  const Cube<2> root = job.root ? *job.root : default_root(*points, levels.back());
  require_inside(*points, root);
  // Everything after the refinement reads the narrowed correspondences (NearestCandidates), so
  // the field is refined narrowed too: a split of the image cases then filters a few candidates
  // instead of about ninety.
  const RefineOptions options{.min_leaf = job.min_leaf,
                              .max_leaves = job.max_leaves,
                              .subsamples = job.subsamples,
                              .narrow = true,
                              .progress = job.progress};
  const bool between = job.merge.between;
  PhaseSeconds seconds;
  // A bare point cloud has no objects until its surface contour is traced (thesis 3.4.2).
  if (between && !points->has_objects() && surface.links.empty()) {
    const Field<2> first =
        refine_root_down(*points, root, options, SurfacePredicate(levels, nullptr));
    const LeafAdjacency<2> adjacency(first.tree());
    const NearestCandidates<2> nearest(first, adjacency);
    MeshGraph graph;
    contour_surface({first, adjacency, nearest, levels, job.subsamples}, surface, graph);
    std::vector<Vec<2>> coords(points->coords().begin(), points->coords().end());
    points = std::make_unique<PointSet<2>>(std::move(coords),
                                           surface_components(first, adjacency, graph));
    seconds.emplace_back("objects", clock.lap());
  }
  Field<2> field = refine_root_down(*points, root, options,
                                    SurfacePredicate(levels, between ? points.get() : nullptr));
  const LeafAdjacency<2> adjacency(field.tree());
  const NearestCandidates<2> nearest(field, adjacency);
  seconds.emplace_back("refine", clock.lap());
  const ContourSetting setting{field, adjacency, nearest, levels, job.subsamples};
  MeshGraph graph;
  contour_surface(setting, surface, graph);
  contour_offsets(setting, graph);
  seconds.emplace_back("contour", clock.lap());
  contour_merged(setting, job.merge, graph);
  seconds.emplace_back("merge", clock.lap());
  const CorrespondenceSearch search = correspond(setting, graph);
  seconds.emplace_back("correspond", clock.lap());
  const std::size_t collapsed = collapse_short_edges(graph, job.collapse);
  seconds.emplace_back("collapse", clock.lap());
  PolygonMesh mesh = planar_subdivision(graph);
  seconds.emplace_back("polygons", clock.lap());
  return {std::move(points), std::move(levels), std::move(field),  search,
          collapsed,         std::move(mesh),   std::move(seconds)};
}

CorrespondenceKinds classify_correspondences(const PolygonMesh& mesh) {
  std::vector<std::uint32_t> up(mesh.nodes.size(), 0), down(mesh.nodes.size(), 0);
  const auto ordered = [&](const MeshEdge& e) {
    return mesh.levels[e.a] < mesh.levels[e.b] ? std::make_pair(e.a, e.b)
                                               : std::make_pair(e.b, e.a);
  };
  const auto between_levels = [&](const MeshEdge& e) {
    return e.kind == EdgeKind::correspondence && mesh.levels[e.a] != merged_level &&
           mesh.levels[e.b] != merged_level;
  };
  CorrespondenceKinds kinds;
  for (const MeshEdge& e : mesh.edges) {
    if (e.kind != EdgeKind::correspondence) continue;
    if (!between_levels(e)) {
      ++kinds.to_merged;
      continue;
    }
    const auto [p, q] = ordered(e);
    ++up[p];
    ++down[q];
  }
  for (const MeshEdge& e : mesh.edges) {
    if (!between_levels(e)) continue;
    const auto [p, q] = ordered(e);
    if (down[q] >= 2) {
      ++kinds.shock;
    } else if (up[p] >= 2) {
      ++kinds.fan;
    } else {
      ++kinds.one_to_one;
    }
  }
  return kinds;
}

}  // namespace cdf
