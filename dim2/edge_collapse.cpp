#include "dim2/edge_collapse.h"

#include <vector>

#include "core/disjoint_sets.h"

namespace cdf {

std::size_t collapse_short_edges(MeshGraph& graph, double tolerance) {
  if (tolerance <= 0) return 0;
  const double tol2 = tolerance * tolerance;
  DisjointSets kept(graph.size());
  const auto rank = [&](std::uint32_t v) {
    const int level = graph.level_of[v];
    return level == merged_level ? INT32_MAX : level;
  };
  std::size_t merged = 0;
  for (const MeshEdge& e : graph.edges) {
    std::uint32_t a = kept.find(e.a), b = kept.find(e.b);
    if (a == b || dist2<2>(graph.xy[a], graph.xy[b]) >= tol2) continue;
    if (rank(b) < rank(a) || (rank(b) == rank(a) && b < a)) std::swap(a, b);
    kept.join_under(a, b);
    ++merged;
  }
  for (MeshEdge& e : graph.edges) {
    e.a = kept.find(e.a);
    e.b = kept.find(e.b);
  }
  std::erase_if(graph.edges, [](const MeshEdge& e) { return e.a == e.b; });
  return merged;
}

}  // namespace cdf
