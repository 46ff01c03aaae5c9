#include "dim2/edge_collapse.h"

#include <numeric>
#include <vector>

namespace cdf {

std::size_t collapse_short_edges(MeshGraph& graph, double tolerance) {
  if (tolerance <= 0) return 0;
  const double tol2 = tolerance * tolerance;
  std::vector<std::uint32_t> parent(graph.size());
  std::iota(parent.begin(), parent.end(), 0u);
  const auto root = [&](std::uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  const auto rank = [&](std::uint32_t v) {
    const int level = graph.level_of[v];
    return level == merged_level ? INT32_MAX : level;
  };
  std::size_t merged = 0;
  for (const MeshEdge& e : graph.edges) {
    std::uint32_t a = root(e.a), b = root(e.b);
    if (a == b || dist2<2>(graph.xy[a], graph.xy[b]) >= tol2) continue;
    if (rank(b) < rank(a) || (rank(b) == rank(a) && b < a)) std::swap(a, b);
    parent[b] = a;
    ++merged;
  }
  for (MeshEdge& e : graph.edges) {
    e.a = root(e.a);
    e.b = root(e.b);
  }
  std::erase_if(graph.edges, [](const MeshEdge& e) { return e.a == e.b; });
  return merged;
}

}  // namespace cdf
