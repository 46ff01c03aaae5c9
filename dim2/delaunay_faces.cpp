#include "dim2/delaunay_faces.h"

#include <algorithm>
#include <cassert>

#include "core/robust_predicates.h"
#include "dim2/angular_order.h"

namespace cdf {

Triangulated delaunay_faces(std::span<const Vec<2>> points,
                            std::span<const std::array<std::uint32_t, 2>> edges) {
  const auto n = static_cast<std::uint32_t>(points.size());
  // Half-edges grouped by origin, each group sorted counter-clockwise by direction.
  std::vector<std::uint32_t> begin(n + 1, 0);
  for (const auto& e : edges) {
    ++begin[e[0] + 1];
    ++begin[e[1] + 1];
  }
  for (std::uint32_t v = 0; v < n; ++v) begin[v + 1] += begin[v];
  std::vector<std::uint32_t> to(begin[n]);
  {
    std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1);
    for (const auto& e : edges) {
      to[fill[e[0]]++] = e[1];
      to[fill[e[1]]++] = e[0];
    }
  }
  for (std::uint32_t v = 0; v < n; ++v) {
    std::sort(to.begin() + begin[v], to.begin() + begin[v + 1],
              [&](std::uint32_t a, std::uint32_t b) {
                return counter_clockwise_before(points[v], points[a], points[b]);
              });
  }
  // The half-edge v -> to[h]; its twin found by a search in the sorted group of to[h].
  auto twin = [&](std::uint32_t v, std::uint32_t h) {
    const std::uint32_t w = to[h];
    std::uint32_t k = begin[w];
    while (to[k] != v) ++k;  // every edge is in both its ends' groups
    assert(k < begin[w + 1]);
    return k;
  };
  std::vector<std::uint32_t> origin(to.size());
  for (std::uint32_t v = 0; v < n; ++v)
    for (std::uint32_t h = begin[v]; h < begin[v + 1]; ++h) origin[h] = v;
  Triangulated out;
  std::vector<bool> seen(to.size(), false);
  std::vector<std::uint32_t> face;
  for (std::uint32_t start = 0; start < to.size(); ++start) {
    if (seen[start]) continue;
    face.clear();
    // The face on the left of u -> v continues at v with the neighbour just before u in
    // counter-clockwise order.
    for (std::uint32_t h = start; !seen[h];) {
      seen[h] = true;
      face.push_back(origin[h]);
      const std::uint32_t t = twin(origin[h], h);
      const std::uint32_t w = to[h];
      h = t == begin[w] ? begin[w + 1] - 1 : t - 1;
    }
    // Bounded faces are convex and counter-clockwise; the outer face turns clockwise or not at all.
    if (face.size() < 3 || orient(points[face[0]], points[face[1]], points[face[2]]) <= 0) continue;
    for (std::size_t k = 1; k + 1 < face.size(); ++k) {
      out.triangles.push_back({face[0], face[k], face[k + 1]});
      if (k > 1) out.diagonals.push_back({std::min(face[0], face[k]), std::max(face[0], face[k])});
    }
  }
  return out;
}

}  // namespace cdf
