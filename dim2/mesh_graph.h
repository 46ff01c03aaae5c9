/// @file
/// The surface-oriented mesh before polygons (thesis 4.1, step 9): nodes with the level they
/// contour and the leaf they come from, and edges with the rule that made them.
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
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
    if (2 * (by_leaf_count_ + 1) > by_leaf_.size()) grow();
    Slot& slot = by_leaf_[find(key(leaf, level))];
    if (slot.node == none) {  // the first node of a leaf and level is the one found
      slot = {key(leaf, level), n};
      ++by_leaf_count_;
    }
    return n;
  }
  /// The node of `level` in dense leaf `leaf`, or `none`.
  std::uint32_t node_at(std::uint32_t leaf, int level) const {
    return by_leaf_.empty() ? none : by_leaf_[find(key(leaf, level))].node;
  }
  /// Room for `nodes` nodes in all, so that adding that many neither copies nor rehashes.
  void reserve(std::size_t nodes) {
    xy.reserve(nodes);
    level_of.reserve(nodes);
    leaf_of.reserve(nodes);
    if (2 * (nodes + 1) > by_leaf_.size()) rehash(std::bit_ceil(2 * (nodes + 1)));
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
  /// The slot holding `k`, or the empty one where it would go (open addressing, linear probes).
  std::size_t find(std::uint64_t k) const {
    const std::size_t mask = by_leaf_.size() - 1;
    std::size_t i = (k * 0x9E3779B97F4A7C15ull) >> 32 & mask;
    while (by_leaf_[i].node != none && by_leaf_[i].key != k) i = (i + 1) & mask;
    return i;
  }
  void grow() { rehash(std::max<std::size_t>(64, 2 * by_leaf_.size())); }
  /// @pre slots is a power of two
  void rehash(std::size_t slots) {
    std::vector<Slot> old(slots);
    old.swap(by_leaf_);
    for (const Slot& slot : old)
      if (slot.node != none) by_leaf_[find(slot.key)] = slot;
  }

  /// A flat table from (leaf, level) to node, not a node per entry: a mesh adds one per node.
  struct Slot {
    std::uint64_t key = 0;
    std::uint32_t node = none;
  };
  std::vector<Slot> by_leaf_;
  std::size_t by_leaf_count_ = 0;
};

}  // namespace cdf
