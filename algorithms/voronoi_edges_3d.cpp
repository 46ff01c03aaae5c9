#include "algorithms/voronoi_edges_3d.h"

#include <numeric>

#include "core/distinct_sites.h"
#include "core/errors.h"
#include "dim3/tetrahedralization.h"

namespace cdf {

VoronoiEdges3d voronoi_edges_3d(std::span<const Vec<3>> sites, const std::optional<Cube<3>>& root) {
  Stopwatch clock;
  VoronoiEdges3d out;
  if (root) {
    const Box<3> box = Box<3>::cube(root->lo, root->side);
    for (std::size_t i = 0; i < sites.size(); ++i)
      if (!box.contains(sites[i]))
        throw InputError("site " + std::to_string(i) + " lies outside the root");
  }
  if (sites.empty()) throw InputError("needs at least 4 distinct sites, got 0");
  const DistinctSites<3> distinct = distinct_sites<3>(sites);
  out.site_count = distinct.coords.size();
  out.duplicates = sites.size() - out.site_count;
  if (out.site_count < 4)
    throw InputError("needs at least 4 distinct sites, got " + std::to_string(out.site_count));
  std::vector<std::uint32_t> order(out.site_count);
  std::iota(order.begin(), order.end(), 0u);
  out.seconds.emplace_back("sites", clock.lap());
  const std::optional<Tetrahedralization> spanning =
      delaunay_tetrahedralization(distinct.coords, order);
  if (!spanning) throw InputError("the sites all lie on one plane: use --dim 2 for planar sites");
  const Tetrahedralization& t = *spanning;
  out.seconds.emplace_back("tetrahedralisation", clock.lap());
  const auto input = [&](std::uint32_t v) { return distinct.input_index[v]; };
  std::vector<std::uint64_t> keys;
  keys.reserve(t.edges.size());
  for (const auto& [a, b] : t.edges)
    keys.push_back(std::uint64_t{std::min(input(a), input(b))} << 32 |
                   std::max(input(a), input(b)));
  std::sort(keys.begin(), keys.end());
  out.edges.reserve(keys.size());
  for (const std::uint64_t k : keys)
    out.edges.push_back({std::uint32_t(k >> 32), std::uint32_t(k)});
  out.tetrahedra.reserve(t.tetrahedra.size());
  for (const auto& v : t.tetrahedra)
    out.tetrahedra.push_back({input(v[0]), input(v[1]), input(v[2]), input(v[3])});
  out.seconds.emplace_back("edges", clock.lap());
  return out;
}

}  // namespace cdf
