#include "dim2/offset_contours.h"

#include <algorithm>

#include "core/disjoint_sets.h"
#include "core/leaf_sampler.h"

namespace cdf {
namespace {

bool face_contact(const LeafAdjacency<2>& adjacency, std::uint32_t a, std::uint32_t b) {
  for (const auto& n : adjacency.neighbours_of(a))
    if (n.leaf == b) return n.contact == Contact::face;
  return false;
}

}  // namespace

void contour_surface(const ContourSetting& s, const Surface& surface, MeshGraph& graph) {
  const PointSet<2>& points = s.field.points();
  std::vector<std::uint32_t> leaf_of_point(points.size());
  std::vector<Vec<2>> sum(s.adjacency.size(), Vec<2>::Zero());
  std::vector<std::uint32_t> count(s.adjacency.size(), 0);
  // With links, only linked points are on the surface curve; the rest thicken it.
  std::vector<char> on_curve(points.size(), surface.links.empty());
  for (const Link& l : surface.links) on_curve[l[0]] = on_curve[l[1]] = 1;
  for (std::uint32_t p = 0; p < points.size(); ++p) {
    const std::uint32_t leaf = s.adjacency.dense(s.field.tree().locate(points[PointId{p}]));
    leaf_of_point[p] = leaf;
    if (!on_curve[p]) continue;
    sum[leaf] += points[PointId{p}];
    ++count[leaf];
  }
  for (std::uint32_t leaf = 0; leaf < s.adjacency.size(); ++leaf)
    if (count[leaf] > 0) graph.add_node(sum[leaf] / count[leaf], 0, leaf);
  if (surface.links.empty()) {
    connect_eight(s.adjacency, 0, EdgeKind::surface, graph);
    return;
  }
  for (const Link& l : surface.links)
    graph.add_edge(graph.node_at(leaf_of_point[l[0]], 0), graph.node_at(leaf_of_point[l[1]], 0),
                   EdgeKind::surface);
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
  const Tree<2>& tree = s.field.tree();
  const int parts = s.subsamples;
  LeafSampler<2> sampler(s.field, parts);
  // For every offset node, which sub-boxes along each side of its leaf hold its level:
  // side 2 * axis + (upper ? 1 : 0), position along the other axis.
  std::vector<std::uint8_t> sides;
  const auto first = static_cast<std::uint32_t>(graph.size());
  std::vector<double> levels2;
  for (double d : s.levels) levels2.push_back(d * d);
  for (std::uint32_t leaf = 0; leaf < s.adjacency.size(); ++leaf) {
    const NodeId id = s.adjacency.leaf(leaf);
    const double lo = s.field.dmin2(id), hi = s.field.dmax2(id);
    auto k = std::lower_bound(levels2.begin() + 1, levels2.end(), lo);
    if (k == levels2.end() || *k > hi) continue;
    sampler.sample(id, s.nearest.of(leaf));
    for (; k != levels2.end() && *k <= hi; ++k) {
      Vec<2> sum = Vec<2>::Zero();
      int holding = 0;
      std::array<std::uint8_t, std::size_t{4} * CellEvaluator<2>::max_subsamples> flags{};
      for (int sub = 0; sub < sampler.sub_count(); ++sub) {
        if (!sampler.crosses(sub, *k)) continue;
        sum += sampler.sub_midpoint(sub);
        ++holding;
        const auto at = sampler.sub_index(sub);
        for (int axis = 0; axis < 2; ++axis) {
          const int along = at[1 - axis];
          if (at[axis] == 0) flags[(2 * axis) * parts + along] = 1;
          if (at[axis] == parts - 1) flags[(2 * axis + 1) * parts + along] = 1;
        }
      }
      if (holding == 0) continue;
      graph.add_node(sum / holding, static_cast<int>(k - levels2.begin()), leaf);
      sides.insert(sides.end(), flags.begin(), flags.begin() + std::ptrdiff_t{4} * parts);
    }
  }
  const auto side_flags = [&](std::uint32_t node, int side) {
    return sides.data() + (std::size_t{node - first} * 4 + side) * parts;
  };
  for (std::uint32_t na = first; na < graph.size(); ++na) {
    const std::uint32_t a = graph.leaf_of[na];
    const int level = graph.level_of[na];
    const Node<2>& node_a = tree.node(s.adjacency.leaf(a));
    for (const auto& n : s.adjacency.neighbours_of(a)) {
      if (n.contact != Contact::face || n.leaf < a) continue;
      const std::uint32_t nb = graph.node_at(n.leaf, level);
      if (nb == MeshGraph::none) continue;
      const Node<2>& node_b = tree.node(s.adjacency.leaf(n.leaf));
      const std::uint64_t ca = Tree<2>::cells(node_a.level), cb = Tree<2>::cells(node_b.level);
      const int axis =
          (node_a.anchor[0] + ca == node_b.anchor[0] || node_b.anchor[0] + cb == node_a.anchor[0])
              ? 0
              : 1;
      const bool a_below = node_a.anchor[axis] + ca == node_b.anchor[axis];
      const std::uint8_t* fa = side_flags(na, 2 * axis + (a_below ? 1 : 0));
      const std::uint8_t* fb = side_flags(nb, 2 * axis + (a_below ? 0 : 1));
      // Positions along the shared face in units of a finest cell / parts: exact integers.
      const int other = 1 - axis;
      const std::uint64_t a0 = std::uint64_t{node_a.anchor[other]} * parts;
      const std::uint64_t b0 = std::uint64_t{node_b.anchor[other]} * parts;
      bool touching = false;
      for (int i = 0; i < parts && !touching; ++i) {
        if (!fa[i]) continue;
        for (int j = 0; j < parts && !touching; ++j)
          touching = fb[j] && a0 + i * ca <= b0 + (j + 1) * cb && b0 + j * cb <= a0 + (i + 1) * ca;
      }
      if (touching) graph.add_edge(na, nb, EdgeKind::contour);
    }
  }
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
