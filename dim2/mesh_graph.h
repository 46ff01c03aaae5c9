/// @file
/// The surface-oriented mesh before polygons (thesis 4.1, step 9): nodes with the level they
/// contour and the leaf they come from, and edges with the rule that made them.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/box.h"
#include "core/types.h"

namespace cdf {

/// Why an edge exists: along the surface, along an offset contour, along a merged region, a
/// normal correspondence between levels (merged nodes' included), or added by the planar repair
/// to join a nested component to the face around it. Lower kinds win conflicts.
enum class EdgeKind : std::uint8_t { surface, contour, merged, correspondence, joining };

struct MeshEdge {
  std::uint32_t a, b;
  EdgeKind kind;
};

/// The level of a merged-region node (nodes.csv writes it as -1).
inline constexpr int merged_level = -1;

class MeshGraph {
 public:
  std::uint32_t add_node(const Vec<2>& x, int level, std::uint32_t leaf) {
    const auto n = static_cast<std::uint32_t>(xy.size());
    xy.push_back(x);
    level_of.push_back(level);
    leaf_of.push_back(leaf);
    by_leaf_.emplace(key(leaf, level), n);
    return n;
  }
  /// The node of `level` in dense leaf `leaf`, or `none`.
  std::uint32_t node_at(std::uint32_t leaf, int level) const {
    const auto it = by_leaf_.find(key(leaf, level));
    return it == by_leaf_.end() ? none : it->second;
  }
  void add_edge(std::uint32_t a, std::uint32_t b, EdgeKind kind) {
    if (a != b) edges.push_back({a, b, kind});
  }
  std::size_t size() const { return xy.size(); }

  static constexpr std::uint32_t none = UINT32_MAX;

  std::vector<Vec<2>> xy;
  std::vector<int> level_of;
  std::vector<std::uint32_t> leaf_of;  ///< dense leaf number (LeafAdjacency)
  std::vector<MeshEdge> edges;

 private:
  static std::uint64_t key(std::uint32_t leaf, int level) {
    return (std::uint64_t{leaf} << 32) | static_cast<std::uint32_t>(level + 1);
  }
  std::unordered_map<std::uint64_t, std::uint32_t> by_leaf_;
};

}  // namespace cdf
