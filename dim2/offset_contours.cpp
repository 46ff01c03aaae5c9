#include "dim2/offset_contours.h"

#include <algorithm>

#include "core/disjoint_sets.h"
#include "core/offset_nodes.h"

namespace cdf {
namespace {

bool face_contact(const LeafAdjacency<2>& adjacency, std::uint32_t a, std::uint32_t b) {
  for (const auto& n : adjacency.neighbours_of(a))
    if (n.leaf == b) return n.contact == Contact::face;
  return false;
}

}  // namespace

void contour_surface(const ContourSetting& s, const Surface& surface, MeshGraph& graph) {
  // With links, only linked points are on the surface curve; the rest thicken it.
  std::vector<char> on_curve(s.field.points().size(), surface.links.empty());
  for (const Link& l : surface.links) on_curve[l[0]] = on_curve[l[1]] = 1;
  const SurfaceNodes<2> nodes = surface_nodes(s.field, s.adjacency, on_curve);
  for (std::size_t n = 0; n < nodes.position.size(); ++n)
    graph.add_node(nodes.position[n], 0, nodes.leaf[n]);
  if (surface.links.empty()) {
    connect_eight(s.adjacency, 0, EdgeKind::surface, graph);
    return;
  }
  for (const Link& l : surface.links)
    graph.add_edge(graph.node_at(nodes.leaf_of_point[l[0]], 0),
                   graph.node_at(nodes.leaf_of_point[l[1]], 0), EdgeKind::surface);
}

void connect_eight(const LeafAdjacency<2>& adjacency, int level, EdgeKind kind, MeshGraph& graph) {
  std::vector<std::uint32_t> face_linked;
  for (std::uint32_t a = 0; a < adjacency.size(); ++a) {
    const std::uint32_t na = graph.node_at(a, level);
    if (na == MeshGraph::none) continue;
    face_linked.clear();
    for (const auto& n : adjacency.neighbours_of(a)) {
      if (n.contact == Contact::face && graph.node_at(n.leaf, level) != MeshGraph::none) {
        face_linked.push_back(n.leaf);
        if (a < n.leaf) graph.add_edge(na, graph.node_at(n.leaf, level), kind);
      }
    }
    for (const auto& n : adjacency.neighbours_of(a)) {
      if (n.contact != Contact::corner || n.leaf < a) continue;
      const std::uint32_t nc = graph.node_at(n.leaf, level);
      if (nc == MeshGraph::none) continue;
      const bool joined = std::any_of(face_linked.begin(), face_linked.end(), [&](std::uint32_t b) {
        return face_contact(adjacency, b, n.leaf);
      });
      if (!joined) graph.add_edge(na, nc, kind);
    }
  }
}

void contour_offsets(const ContourSetting& s, MeshGraph& graph) {
  const OffsetNodes<2> offsets =
      offset_nodes(s.field, s.adjacency, s.nearest, s.levels, s.subsamples);
  const auto first = static_cast<std::uint32_t>(graph.size());
  // An eighth more for the merged nodes that follow (donut has two per hundred offset nodes).
  graph.reserve(graph.size() + offsets.size() + offsets.size() / 8);
  for (std::size_t n = 0; n < offsets.size(); ++n)
    graph.add_node(offsets.position[n], offsets.level[n], offsets.leaf[n]);
  for (const auto& [a, b] : offsets.joins) graph.add_edge(first + a, first + b, EdgeKind::contour);
}

std::vector<std::uint32_t> surface_components(const Field<2>& field,
                                              const LeafAdjacency<2>& adjacency,
                                              const MeshGraph& graph) {
  DisjointSets components(graph.size());
  for (const MeshEdge& e : graph.edges)
    if (e.kind == EdgeKind::surface) components.join_under(e.b, e.a);
  std::vector<std::uint32_t> number(graph.size(), MeshGraph::none);
  std::uint32_t next = 0;
  const PointSet<2>& points = field.points();
  std::vector<std::uint32_t> objects(points.size());
  for (std::uint32_t p = 0; p < points.size(); ++p) {
    const std::uint32_t leaf = adjacency.dense(field.tree().locate(points[PointId{p}]));
    std::uint32_t& c = number[components.find(graph.node_at(leaf, 0))];
    if (c == MeshGraph::none) c = next++;
    objects[p] = c;
  }
  return objects;
}

}  // namespace cdf
