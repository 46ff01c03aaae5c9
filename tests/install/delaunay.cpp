// The guide's Voronoi-dual example (docs/guide.md), built against the installed package.
#include <algorithms/voronoi_mesh.h>

#include <cstdio>

int main() {
  // A 4 x 4 lattice, co-circular in every square: one of its Delaunay triangulations.
  std::vector<cdf::Vec<2>> sites;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) sites.emplace_back(i, j);
  const cdf::VoronoiMesh mesh = cdf::mesh_voronoi(sites, {});
  std::printf("%zu edges, %zu triangles, %zu leaves\n", mesh.edges.size(), mesh.triangles.size(),
              mesh.tree.leaf_count());
  return mesh.edges.size() == 33 && mesh.triangles.size() == 18 ? 0 : 1;
}
