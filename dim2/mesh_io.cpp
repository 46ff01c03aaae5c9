#include "dim2/mesh_io.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <span>
#include <vector>

#include "core/robust_predicates.h"
#include "core/text_fields.h"
#include "core/text_out.h"
#include "core/vtu_text.h"
#include "dim2/grid_cells.h"

namespace cdf {
void write_nodes_csv(const PolygonMesh& mesh, std::ostream& stream) {
  TextOut out(stream);
  out << "x,y,level\n";
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n)
    out << real_text(mesh.nodes[n].x()) << ',' << real_text(mesh.nodes[n].y()) << ','
        << mesh.levels[n] << '\n';
}

void write_edges_csv(const PolygonMesh& mesh, std::ostream& stream) {
  TextOut out(stream);
  out << "i,j\n";
  for (const MeshEdge& e : mesh.edges) out << e.a << ',' << e.b << '\n';
}

void write_polygons_csv(const PolygonMesh& mesh, std::ostream& stream) {
  TextOut out(stream);
  out << "n,nodes\n";
  for (std::size_t p = 0; p < mesh.polygon_count(); ++p) {
    const std::uint32_t b = mesh.polygon_begin[p], e = mesh.polygon_begin[p + 1];
    out << e - b << ',';
    for (std::uint32_t i = b; i < e; ++i) out << (i > b ? " " : "") << mesh.polygon_nodes[i];
    out << '\n';
  }
}

void write_mesh_vtu(const PolygonMesh& mesh, std::span<const double> wall_distance,
                    std::ostream& stream) {
  TextOut out(stream);
  begin_unstructured_grid(mesh.nodes.size(), mesh.polygon_count(), out);
  out << "<PointData Scalars=\"level\">\n"
         "<DataArray type=\"Int32\" Name=\"level\" format=\"ascii\">\n";
  for (const int level : mesh.levels) out << level << '\n';
  out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"wall_distance\" format=\"ascii\">\n";
  for (const double d : wall_distance) out << real_text(d) << '\n';
  out << "</DataArray>\n</PointData>\n";
  write_vtu_points<2>(mesh.nodes, out);
  out << "<Cells>\n"
         "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t p = 0; p < mesh.polygon_count(); ++p) {
    for (std::uint32_t i = mesh.polygon_begin[p]; i < mesh.polygon_begin[p + 1]; ++i)
      out << mesh.polygon_nodes[i] << ' ';
    out << '\n';
  }
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t p = 1; p <= mesh.polygon_count(); ++p) out << mesh.polygon_begin[p] << '\n';
  out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t p = 0; p < mesh.polygon_count(); ++p) out << "7\n";
  out << "</DataArray>\n</Cells>\n";
  end_unstructured_grid(out);
}

void triangulate_polygon(const PolygonMesh& mesh, std::size_t polygon,
                         std::vector<std::array<std::uint32_t, 3>>& out) {
  const std::uint32_t first = mesh.polygon_begin[polygon];
  const std::uint32_t n = mesh.polygon_begin[polygon + 1] - first;
  if (n < 3) return;
  const auto node = [&](std::uint32_t i) { return mesh.polygon_nodes[first + i]; };
  const auto at = [&](std::uint32_t i) -> const Vec<2>& { return mesh.nodes[node(i)]; };
  // The ring as a linked list, from which each ear clipped is unlinked.
  std::vector<std::uint32_t> prev(n), next(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  const auto turns_left = [&](std::uint32_t i) {
    return orient(at(prev[i]), at(i), at(next[i])) > 0;
  };
  // Only a corner that does not turn left can lie in an ear of a simple polygon, and a corner
  // changes only when a neighbour is clipped: the reflex corners only become fewer. They are
  // bucketed once in a grid over the polygon, so an ear test reads only the cells its box
  // covers, not every reflex corner (quadratic in the polygons a joined checkerboard makes).
  std::vector<char> reflex(n);
  std::vector<std::uint32_t> concave;
  for (std::uint32_t i = 0; i < n; ++i) {
    reflex[i] = !turns_left(i);
    if (reflex[i]) concave.push_back(i);
  }
  const Box<2> box = Box<2>::around(mesh.nodes, std::span(mesh.polygon_nodes).subspan(first, n));
  const double per_axis = std::ceil(std::sqrt(double(concave.size()) + 1));
  const GridCells cells(box, (box.hi - box.lo).maxCoeff() / per_axis);
  std::vector<std::uint32_t> cell_begin(cells.size() + 1, 0), in_cell(concave.size());
  for (const std::uint32_t j : concave) ++cell_begin[cells.index(at(j)) + 1];
  std::partial_sum(cell_begin.begin(), cell_begin.end(), cell_begin.begin());
  std::vector<std::uint32_t> fill(cell_begin.begin(), cell_begin.end() - 1);
  for (const std::uint32_t j : concave) in_cell[fill[cells.index(at(j))]++] = j;
  // The reflex corner found in the triangle of corner i, or none if i is an ear.
  constexpr std::uint32_t none = UINT32_MAX;
  const auto blocker = [&](std::uint32_t i) {
    const std::uint32_t u = prev[i], w = next[i];
    const Vec<2>&a = at(u), &b = at(i), &c = at(w);
    const Vec<2> lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
    std::uint32_t found = none;
    // The cells the triangle covers, not its box: long thin ears cross few of their boxes'.
    cells.visit_triangle(a, b, c, [&](std::size_t cell) {
      for (std::uint32_t k = cell_begin[cell]; k < cell_begin[cell + 1]; ++k) {
        const std::uint32_t j = in_cell[k];
        if (!reflex[j] || j == u || j == w) continue;
        const Vec<2>& p = at(j);
        if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any()) continue;
        if (orient(a, b, p) >= 0 && orient(b, c, p) >= 0 && orient(c, a, p) >= 0) {
          found = j;
          return true;
        }
      }
      return false;
    });
    return found;
  };
  // Ears are taken from a stack of candidates. A convex corner that is no ear waits on the reflex
  // corner found in its triangle: it can become one only when a neighbour is clipped (it is
  // pushed again) or when that corner turns convex (its waiting corners are). Walking the ring
  // for ears instead passed the same blocked corners again and again between two clips.
  std::vector<std::uint32_t> candidates;
  for (std::uint32_t i = n; i-- > 0;)
    if (!reflex[i]) candidates.push_back(i);
  std::vector<std::uint32_t> waits_on(n, none), first_waiting(n, none), next_waiting(n, none),
      previous_waiting(n, none);
  const auto stop_waiting = [&](std::uint32_t i) {
    const std::uint32_t j = waits_on[i];
    if (j == none) return;
    if (previous_waiting[i] != none) {
      next_waiting[previous_waiting[i]] = next_waiting[i];
    } else {
      first_waiting[j] = next_waiting[i];
    }
    if (next_waiting[i] != none) previous_waiting[next_waiting[i]] = previous_waiting[i];
    waits_on[i] = none;
  };
  const auto wait = [&](std::uint32_t i, std::uint32_t j) {
    waits_on[i] = j;
    previous_waiting[i] = none;
    next_waiting[i] = first_waiting[j];
    if (first_waiting[j] != none) previous_waiting[first_waiting[j]] = i;
    first_waiting[j] = i;
  };
  const auto release = [&](std::uint32_t j) {
    while (first_waiting[j] != none) {
      const std::uint32_t k = first_waiting[j];
      stop_waiting(k);
      candidates.push_back(k);
    }
  };
  std::vector<char> clipped(n, 0);
  std::uint32_t left = n, last = 0;
  while (left > 3) {
    std::uint32_t i = none;
    while (i == none && !candidates.empty()) {
      const std::uint32_t c = candidates.back();
      candidates.pop_back();
      if (clipped[c] || reflex[c]) continue;
      stop_waiting(c);
      const std::uint32_t j = blocker(c);
      if (j == none) {
        i = c;
      } else {
        wait(c, j);
      }
    }
    // A simple polygon always has an ear; clipping without one only guards a broken invariant.
    if (i == none) i = last;
    out.push_back({node(prev[i]), node(i), node(next[i])});
    clipped[i] = 1;
    stop_waiting(i);
    release(i);  // none wait on an ear; only the guard clips a reflex corner
    next[prev[i]] = next[i];
    prev[next[i]] = prev[i];
    for (const std::uint32_t j : {prev[i], next[i]}) {
      if (reflex[j] && turns_left(j)) {
        reflex[j] = 0;
        release(j);
      }
      candidates.push_back(j);
    }
    last = prev[i];
    --left;
  }
  out.push_back({node(prev[last]), node(last), node(next[last])});
}

void write_mesh_msh(const PolygonMesh& mesh, std::ostream& stream) {
  TextOut out(stream);
  int outermost = 0;
  for (const int level : mesh.levels) outermost = std::max(outermost, level);
  std::vector<std::array<std::uint32_t, 2>> surface, outer;
  for (const MeshEdge& e : mesh.edges) {
    if (e.kind == EdgeKind::surface) surface.push_back({e.a, e.b});
    if (e.kind == EdgeKind::contour && mesh.levels[e.a] == outermost &&
        mesh.levels[e.b] == outermost)
      outer.push_back({e.a, e.b});
  }
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::array<std::uint32_t, 4>> quads;
  for (std::size_t p = 0; p < mesh.polygon_count(); ++p) {
    const std::uint32_t b = mesh.polygon_begin[p], n = mesh.polygon_begin[p + 1] - b;
    if (n == 3) {
      triangles.push_back(
          {mesh.polygon_nodes[b], mesh.polygon_nodes[b + 1], mesh.polygon_nodes[b + 2]});
    } else if (n == 4) {
      quads.push_back({mesh.polygon_nodes[b], mesh.polygon_nodes[b + 1], mesh.polygon_nodes[b + 2],
                       mesh.polygon_nodes[b + 3]});
    } else {
      triangulate_polygon(mesh, p, triangles);
    }
  }
  Vec<2> lo = Vec<2>::Zero(), hi = Vec<2>::Zero();
  if (!mesh.nodes.empty()) lo = hi = mesh.nodes[0];
  for (const Vec<2>& x : mesh.nodes) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const std::string box = format_real(lo.x()) + ' ' + format_real(lo.y()) + " 0 " +
                          format_real(hi.x()) + ' ' + format_real(hi.y()) + " 0";
  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
         "$PhysicalNames\n3\n1 1 \"surface\"\n1 2 \"outermost\"\n2 3 \"domain\"\n"
         "$EndPhysicalNames\n$Entities\n0 2 1 0\n"
      << "1 " << box << " 1 1 0\n2 " << box << " 1 2 0\n1 " << box << " 1 3 0\n$EndEntities\n";
  const std::size_t n = mesh.nodes.size();
  out << "$Nodes\n1 " << n << " 1 " << n << "\n2 1 0 " << n << '\n';
  for (std::size_t i = 1; i <= n; ++i) out << i << '\n';
  for (const Vec<2>& x : mesh.nodes) out << real_text(x.x()) << ' ' << real_text(x.y()) << " 0\n";
  out << "$EndNodes\n";
  const int blocks = !surface.empty() + !outer.empty() + !triangles.empty() + !quads.empty();
  const std::size_t elements = surface.size() + outer.size() + triangles.size() + quads.size();
  out << "$Elements\n" << blocks << ' ' << elements << " 1 " << elements << '\n';
  std::size_t tag = 1;
  const auto block = [&](int dim, int entity, int type, const auto& list) {
    if (list.empty()) return;
    out << dim << ' ' << entity << ' ' << type << ' ' << list.size() << '\n';
    for (const auto& element : list) {
      out << tag++;
      for (const std::uint32_t v : element) out << ' ' << v + 1;
      out << '\n';
    }
  };
  block(1, 1, 1, surface);
  block(1, 2, 1, outer);
  block(2, 1, 2, triangles);
  block(2, 1, 3, quads);
  out << "$EndElements\n";
}

}  // namespace cdf
