#include "dim2/surface.h"

namespace cdf {

void link_chain(std::vector<Link>& links, std::uint32_t first, std::uint32_t count, bool closed) {
  for (std::uint32_t i = 0; i + 1 < count; ++i) links.push_back({first + i, first + i + 1});
  if (closed && count > 2) links.push_back({first + count - 1, first});
}

void ChainSet::add(const std::vector<Vec<2>>& chain, bool closed) {
  const auto first = static_cast<std::uint32_t>(points.size());
  points.insert(points.end(), chain.begin(), chain.end());
  objects.insert(objects.end(), chain.size(), next_object_++);
  link_chain(links, first, static_cast<std::uint32_t>(chain.size()), closed);
}

void ChainSet::add_body(const std::vector<Vec<2>>& body, std::uint32_t object) {
  points.insert(points.end(), body.begin(), body.end());
  objects.insert(objects.end(), body.size(), object);
}

Surface ChainSet::surface() const {
  return {PointSet<2>(points, objects), links};
}

}  // namespace cdf
