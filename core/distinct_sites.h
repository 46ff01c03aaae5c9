/// @file
/// Sites numbered along the Morton curve of their positions, duplicates merged: sites near in
/// space are near in memory (and in insertion order) for every phase that follows.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "core/box.h"
#include "core/tree.h"

namespace cdf {

/// The distinct sites along the curve, each duplicate mapped to the first input site at its
/// position.
template <int D>
struct DistinctSites {
  std::vector<Vec<D>> coords;
  std::vector<std::uint32_t> input_index;  ///< per distinct site
  std::vector<std::uint32_t> of_input;     ///< per input site, its distinct site
};

/// @pre !sites.empty()
template <int D>
DistinctSites<D> distinct_sites(std::span<const Vec<D>> sites) {
  Box<D> box{sites[0], sites[0]};
  for (const Vec<D>& x : sites) box = {box.lo.cwiseMin(x), box.hi.cwiseMax(x)};
  const double top = std::ldexp(1.0, Dim<D>::max_depth) - 1;
  const double scale = (top + 1) / std::max((box.hi - box.lo).maxCoeff(), 1e-300);
  std::vector<std::pair<std::uint64_t, std::uint32_t>> curve(sites.size());
  for (std::uint32_t i = 0; i < sites.size(); ++i) {
    const Vec<D> t = ((sites[i] - box.lo) * scale).cwiseMin(top);
    std::array<std::uint32_t, D> cell{};
    for (int a = 0; a < D; ++a) cell[a] = std::uint32_t(t[a]);
    curve[i] = {morton_key<D>(cell), i};
  }
  // One sort by curve, position and index brings each run of duplicates together, the first
  // input index leading.
  const auto before = [](const Vec<D>& x, const Vec<D>& y) {
    return std::lexicographical_compare(x.data(), x.data() + D, y.data(), y.data() + D);
  };
  std::sort(curve.begin(), curve.end(), [&](const auto& a, const auto& b) {
    if (a.first != b.first) return a.first < b.first;
    const Vec<D>&x = sites[a.second], &y = sites[b.second];
    return x != y ? before(x, y) : a.second < b.second;
  });
  DistinctSites<D> d;
  d.of_input.resize(sites.size());
  for (std::size_t k = 0; k < curve.size(); ++k) {
    const std::uint32_t i = curve[k].second;
    if (k > 0 && sites[i] == sites[curve[k - 1].second]) {
      d.of_input[i] = d.of_input[curve[k - 1].second];
      continue;
    }
    d.of_input[i] = static_cast<std::uint32_t>(d.coords.size());
    d.coords.push_back(sites[i]);
    d.input_index.push_back(i);
  }
  return d;
}

}  // namespace cdf
