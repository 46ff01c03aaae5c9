// The guide's meshing example (docs/guide.md), built against the installed package.
#include <algorithms/surface_mesh.h>
#include <dim2/generators.h>

#include <cstdio>

int main() {
  cdf::ChainSet chains;  // one closed curve: its points are linked in order
  const cdf::PointSet<2> circle = cdf::circle_points(cdf::Vec<2>(4, 4), 1, 50);
  chains.add({circle.coords().begin(), circle.coords().end()}, true);
  cdf::SurfaceJob job;
  job.levels = {0.7, 2, 5};  // the surface, level 0, comes first by itself
  job.min_leaf = 0.2;
  job.merge.interior = true;
  const cdf::SurfaceMesh result = cdf::mesh_surface(chains.surface(), job);
  const cdf::PolygonMesh& mesh = result.mesh;
  std::printf("%zu nodes, %zu edges, %zu polygons, %zu repairs\n", mesh.nodes.size(),
              mesh.edges.size(), mesh.polygon_count(), mesh.repairs.total());
  return mesh.polygon_count() > 0 ? 0 : 1;
}
