#include "dim2/merged_regions.h"

#include <algorithm>

#include "core/leaf_sampler.h"
#include "core/predicates.h"

namespace cdf {

void contour_merged(const ContourSetting& s, MergeKinds kinds, MeshGraph& graph) {
  if (!kinds.interior && !kinds.between) return;
  const double last2 = s.levels.back() * s.levels.back();
  const PointSet<2>& points = s.field.points();
  LeafSampler<2> sampler(s.field, s.subsamples);
  for (std::uint32_t leaf = 0; leaf < s.adjacency.size(); ++leaf) {
    const NodeId id = s.adjacency.leaf(leaf);
    const double dmin2 = s.field.dmin2(id);
    if (dmin2 <= 0 || dmin2 >= last2) continue;
    const bool maximum =
        kinds.interior && std::all_of(s.adjacency.neighbours_of(leaf).begin(),
                                      s.adjacency.neighbours_of(leaf).end(), [&](const auto& n) {
                                        return s.field.dmin2(s.adjacency.leaf(n.leaf)) <= dmin2;
                                      });
    const bool several_objects =
        kinds.between &&
        candidates_differ(s.nearest.of(leaf), [&](PointId p) { return points.object(p); });
    if (!maximum && !several_objects) continue;
    sampler.sample(id, s.nearest.of(leaf));
    int best = -1;
    for (int sub = 0; sub < sampler.sub_count(); ++sub) {
      if (!maximum && !sampler.objects_differ(sub)) continue;
      if (best < 0 || sampler.sub_min2(sub) > sampler.sub_min2(best)) best = sub;
    }
    if (best >= 0) graph.add_node(sampler.sub_midpoint(best), merged_level, leaf);
  }
  connect_eight(s.adjacency, merged_level, EdgeKind::merged, graph);
}

}  // namespace cdf
