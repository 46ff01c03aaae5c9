/// @file
/// Union-find over 0..n-1 with path halving: connected components of curves, meshes, surfaces.
#pragma once

#include <cstdint>
#include <numeric>
#include <vector>

namespace cdf {

class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), std::uint32_t{0});
  }
  std::uint32_t find(std::uint32_t v) {
    while (parent_[v] != v) v = parent_[v] = parent_[parent_[v]];
    return v;
  }
  /// Joins the sets of a and b; the representative of b's set becomes a's representative.
  void join_under(std::uint32_t a, std::uint32_t b) { parent_[find(b)] = find(a); }

 private:
  std::vector<std::uint32_t> parent_;
};

}  // namespace cdf
