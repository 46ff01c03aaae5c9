#include <cmath>
#include <random>

#include "algorithms/case_registry.h"
#include "algorithms/cases.h"
#include "core/errors.h"
#include "core/robust_predicates.h"
#include "dim2/planar_subdivision.h"

namespace cdf {
namespace {

/// Boundary vertices every `spacing` along a closed polygon, corners included, in its order.
std::vector<Vec<2>> sample_polygon(const std::vector<Vec<2>>& corners, double spacing) {
  std::vector<Vec<2>> out;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const Vec<2>& a = corners[k];
    const Vec<2>& b = corners[(k + 1) % corners.size()];
    const int parts = std::max(1, int(std::lround((b - a).norm() / spacing)));
    for (int i = 0; i < parts; ++i) out.push_back(a + (b - a) * (double(i) / parts));
  }
  return out;
}

/// The closed polygon through `ring` as .poly segments in its order.
PolyFile ring_poly(const std::vector<Vec<2>>& ring) {
  PolyFile poly;
  poly.vertices = ring;
  const auto n = static_cast<std::uint32_t>(ring.size());
  for (std::uint32_t i = 0; i < n; ++i) poly.segments.push_back({i, (i + 1) % n});
  return poly;
}

VoronoiCase voronoi_hole() {
  // A jittered 16 x 16 grid of sites around a four-sided hole, its boundary clockwise so that
  // the domain lies to the left; the root is the sites' bounding square, as tight as the
  // thesis's, whose far-corner edges it lost.
  const std::vector<Vec<2>> corners = {{0.33, 0.31}, {0.30, 0.64}, {0.63, 0.71}, {0.70, 0.37}};
  const std::vector<Vec<2>> ring = sample_polygon(corners, 0.06);
  std::vector<Vec<2>> sites;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> jitter(-0.015, 0.015);
  for (int i = 0; i < 16; ++i) {
    for (int j = 0; j < 16; ++j) {
      const Vec<2> x((i + 0.5) / 16 + jitter(rng), (j + 0.5) / 16 + jitter(rng));
      // Sites outside the hole (right of every clockwise side is inside), half a spacing clear.
      bool inside = true, near = false;
      for (std::size_t k = 0; k < corners.size(); ++k) {
        const Vec<2>& a = corners[k];
        const Vec<2>& b = corners[(k + 1) % corners.size()];
        const Vec<2> d = b - a;
        const double t = std::clamp((x - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
        near = near || (x - (a + t * d)).norm() < 0.03;
        inside = inside && orient(a, b, x) < 0;
      }
      if (!inside && !near) sites.push_back(x);
    }
  }
  VoronoiCase c{"voronoi-hole",
                "Figs. 5.23-5.24: Delaunay edges of 16 x 16 sites around a four-sided hole, "
                "ghost points blocking it, root as tight as the sites",
                {},
                {},
                ring_poly(ring),
                {}};
  c.input = with_boundary(std::move(sites), c.poly);
  c.job.segments = c.input.segments;
  Box<2> box{c.input.sites[0], c.input.sites[0]};
  for (const Vec<2>& s : c.input.sites) box = {box.lo.cwiseMin(s), box.hi.cwiseMax(s)};
  c.job.root = Cube<2>{box.lo, (box.hi - box.lo).maxCoeff()};
  return c;
}

VoronoiCase naca0012_combined() {
  // The nodes of the naca0012 surface mesh outside the airfoil are the sites (thesis 5.2.2);
  // its surface edges are the hole, oriented with the airfoil (convex) on their right.
  const SurfaceCase s = surface_case("naca0012");
  const SurfaceMesh m = mesh_surface(s.surface, s.job);
  std::vector<MeshEdge> surface;
  for (const MeshEdge& e : m.mesh.edges)
    if (e.kind == EdgeKind::surface) surface.push_back(e);
  std::vector<std::uint32_t> site_of(m.mesh.nodes.size(), UINT32_MAX);
  VoronoiCase c{"naca0012-combined",
                "Fig. 5.25: the naca0012 surface mesh's nodes outside the airfoil as sites, the "
                "airfoil a hole blocked by ghost points, trailing edge included",
                {},
                {},
                {},
                Box<2>{Vec<2>(0.9, -0.05), Vec<2>(1.05, 0.05)}};
  // The surface edges directed with the airfoil on their right (it is convex: its centre is).
  Vec<2> centre = Vec<2>::Zero();
  for (const MeshEdge& e : surface) centre += m.mesh.nodes[e.a];
  centre /= double(surface.size());
  std::vector<BoundarySegment> hole;
  for (const MeshEdge& e : surface) {
    const bool left = orient(m.mesh.nodes[e.a], m.mesh.nodes[e.b], centre) > 0;
    hole.push_back(left ? BoundarySegment{e.b, e.a} : BoundarySegment{e.a, e.b});
  }
  for (std::uint32_t i = 0; i < m.mesh.nodes.size(); ++i) {
    int turns = 0;
    if (m.mesh.levels[i] != 0)
      for (const auto& h : hole)
        turns += winding(m.mesh.nodes[h[0]], m.mesh.nodes[h[1]], m.mesh.nodes[i]);
    if (turns != 0) continue;
    site_of[i] = static_cast<std::uint32_t>(c.input.sites.size());
    c.input.sites.push_back(m.mesh.nodes[i]);
  }
  for (const auto& h : hole) c.input.segments.push_back({site_of[h[0]], site_of[h[1]]});
  c.poly.vertices = c.input.sites;
  c.poly.segments = c.input.segments;
  c.job.segments = c.input.segments;
  c.job.root = s.job.root;
  return c;
}

constexpr CaseEntry<VoronoiCase> voronoi_entries[] = {
    {"voronoi-hole", voronoi_hole},
    {"naca0012-combined", naca0012_combined},
};

}  // namespace

bool is_voronoi_case(const std::string& name) {
  return has_case<VoronoiCase>(voronoi_entries, name);
}

std::vector<std::pair<std::string, std::string>> list_voronoi_cases() {
  return describe_cases<VoronoiCase>(voronoi_entries);
}

VoronoiCase voronoi_case(const std::string& name) {
  return make_case<VoronoiCase>(voronoi_entries, name);
}

}  // namespace cdf
