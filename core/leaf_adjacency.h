/// @file
/// Every leaf's neighbours at once, in flat arrays: the graph that flood fills, connectivity and
/// local-maximum tests walk many times over, found once by the exact integer walks of neighbours.h:
/// over the touching leaf pairs for all neighbours, a descent per face for some leaves' faces.
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <numeric>
#include <span>
#include <type_traits>
#include <vector>

#include "core/bulk_array.h"
#include "core/neighbours.h"

namespace cdf {

template <int D>
class LeafAdjacency {
 public:
  struct Neighbour {
    std::uint32_t leaf;  ///< dense leaf number
    Contact contact;     ///< face or corner
  };

  /// Every leaf's face and corner neighbours, from one walk over the touching pairs.
  explicit LeafAdjacency(const Tree<D>& tree)
      : leaves_(tree.leaves()),
        dense_(dense_numbers(tree, leaves_)),
        begin_(leaves_.size() + 1, 0) {
    struct Pair {
      std::uint32_t a, b;
      Contact contact;
    };
    std::vector<Pair> pairs;
    // A uniform grid's count, (3^D - 1) / 2 per leaf; graded trees have about as many.
    pairs.reserve(leaves_.size() * (D == 2 ? 4 : 13));
    for_each_touching_pair<D>(tree, [&](NodeId a, NodeId b, Contact c) {
      const std::uint32_t da = dense_[index(a)], db = dense_[index(b)];
      pairs.push_back({da, db, c});
      ++begin_[da + 1];
      ++begin_[db + 1];
    });
    std::partial_sum(begin_.begin(), begin_.end(), begin_.begin());
    // Both lists are written whole before they are read: not zeroed first (megabytes).
    const auto unordered = std::make_unique_for_overwrite<Neighbour[]>(begin_.back());
    std::vector<std::uint32_t> fill(begin_.begin(), begin_.end() - 1);
    for (const Pair& p : pairs) {
      unordered[fill[p.a]++] = {p.b, p.contact};
      unordered[fill[p.b]++] = {p.a, p.contact};
    }
    // In Morton order, as the walk of neighbours() lists them: read back by neighbour, in
    // increasing order, each list fills in that order (a counting sort, not a sort per list).
    list_.extend(begin_.back());
    std::copy(begin_.begin(), begin_.end() - 1, fill.begin());
    for (std::uint32_t i = 0; i < leaves_.size(); ++i)
      for (std::uint32_t k = begin_[i]; k < begin_[i + 1]; ++k)
        list_[fill[unordered[k].leaf]++] = {i, unordered[k].contact};
  }

  /// Only the neighbours of `kind`, and only of the leaves `wanted` says (every leaf if null;
  /// the others get none): walks that need a few leaves' faces skip most of the work.
  template <class Wanted>
  LeafAdjacency(const Tree<D>& tree, Neighbourhood kind, const Wanted& wanted)
      : leaves_(tree.leaves()), dense_(dense_numbers(tree, leaves_)), begin_{0} {
    std::vector<NodeId> found;
    for (const NodeId leaf : leaves_) {
      found.clear();
      bool want = true;
      if constexpr (!std::is_null_pointer_v<Wanted>) want = wanted(leaf);
      if (want) neighbours(tree, leaf, kind, found);
      // Face neighbours are found across faces: their contact needs no test.
      for (const NodeId m : found)
        list_.push_back({dense_[index(m)],
                         kind == Neighbourhood::face ? Contact::face : contact(tree, leaf, m)});
      begin_.push_back(static_cast<std::uint32_t>(list_.size()));
    }
  }

  static constexpr std::uint32_t none = UINT32_MAX;

  std::size_t size() const { return leaves_.size(); }
  /// Leaves in Morton order; dense leaf number i is leaves()[i].
  const std::vector<NodeId>& leaves() const { return leaves_; }
  NodeId leaf(std::uint32_t i) const { return leaves_[i]; }
  /// The dense number of a tree node, `none` for an internal node.
  std::uint32_t dense(NodeId n) const { return dense_[index(n)]; }
  std::span<const Neighbour> neighbours_of(std::uint32_t i) const {
    return {list_.data() + begin_[i], begin_[i + 1] - begin_[i]};
  }

 private:
  /// Per tree node, the leaf's position in `leaves`, `none` for an internal node.
  static std::vector<std::uint32_t> dense_numbers(const Tree<D>& tree,
                                                  const std::vector<NodeId>& leaves) {
    std::vector<std::uint32_t> dense(tree.size(), none);
    for (std::uint32_t i = 0; i < leaves.size(); ++i) dense[index(leaves[i])] = i;
    return dense;
  }

  std::vector<NodeId> leaves_;
  std::vector<std::uint32_t> dense_;
  std::vector<std::uint32_t> begin_;
  BulkArray<Neighbour, std::allocator<Neighbour>> list_;
};

}  // namespace cdf
