/// @file
/// The spatial 2^D-tree of thesis 3.1.1, as a node pool: integer anchors and levels, the 2^D
/// children of a node in one contiguous block, geometry derived from the root cube.
#pragma once

#include <array>
#include <cassert>
#include <cstdint>
#include <vector>

#include "core/box.h"
#include "core/bulk_array.h"
#include "core/types.h"

namespace cdf {

/// A cell: its lower corner in units of the finest cell, its level, and its first child.
/// Child k of a node takes the upper half along axis i when bit i of k is set (its Morton digit).
template <int D>
struct Node {
  std::array<std::uint32_t, D> anchor;
  std::uint32_t first_child;  ///< 0 for a leaf: the root is never anyone's child
  std::uint8_t level;

  bool is_leaf() const { return first_child == 0; }
};

template <int D>
class Tree {
 public:
  static constexpr int max_depth = Dim<D>::max_depth;

  /// @param lo   lower corner of the root cube
  /// @param side edge length of the root cube
  /// @throw InputError if lo is not finite or side is not a positive finite number
  Tree(const Vec<D>& lo, double side);

  std::size_t size() const { return nodes_.size(); }
  /// Memory of the nodes, every node counted.
  std::size_t bytes() const { return nodes_.size() * sizeof(Node<D>); }
  void reserve(std::size_t nodes) { reserve_what_fits(nodes_, nodes); }
  std::size_t leaf_count() const { return leaf_count_; }
  const Node<D>& node(NodeId n) const { return nodes_[index(n)]; }
  bool is_leaf(NodeId n) const { return node(n).is_leaf(); }
  static constexpr NodeId root() { return NodeId{0}; }
  NodeId child(NodeId n, int k) const { return NodeId{node(n).first_child + std::uint32_t(k)}; }

  /// Splits a leaf into 2^D children appended to the pool; returns the first. Inline: a build
  /// splits millions of times.
  /// @pre is_leaf(n) and node(n).level < max_depth
  NodeId split(NodeId n) {
    assert(is_leaf(n) && node(n).level < max_depth);
    assert(nodes_.size() + Dim<D>::children <= UINT32_MAX);
    const auto first = static_cast<std::uint32_t>(nodes_.size());
    Node<D>* const children = nodes_.extend(Dim<D>::children);
    const Node<D> parent = node(n);
    const auto half = static_cast<std::uint32_t>(cells(parent.level + 1));
    for (int k = 0; k < Dim<D>::children; ++k) {
      Node<D>& c = children[k];
      c = {parent.anchor, 0, static_cast<std::uint8_t>(parent.level + 1)};
      for (int i = 0; i < D; ++i)
        if (k >> i & 1) c.anchor[i] += half;
    }
    nodes_[index(n)].first_child = first;
    leaf_count_ += Dim<D>::children - 1;
    return NodeId{first};
  }

  const Vec<D>& root_lo() const { return root_lo_; }
  double root_side() const { return root_side_; }
  Box<D> root_box() const { return Box<D>::cube(root_lo_, root_side_); }

  /// Edge length of a cell at `level`, in units of the finest cell.
  static std::uint64_t cells(int level) { return std::uint64_t{1} << (max_depth - level); }
  /// Edge length of a cell at `level`.
  double side(int level) const { return sides_[level]; }
  /// The box of a node. Every coordinate comes from lattice_coord, so neighbours share their
  /// faces bit for bit and a child's box lies inside its parent's in floating point too.
  Box<D> box(const Node<D>& n) const;
  Box<D> box(NodeId n) const { return box(node(n)); }
  /// The coordinate along `axis` of lattice position t, in units of the finest cell divided by
  /// `refine`. A monotone function of t: the boxes it builds nest exactly as the integers do.
  /// Inline, as the splits' evaluation calls it for every sub-box edge.
  double lattice_coord(int axis, std::uint64_t t, std::uint64_t refine = 1) const {
    // t and the denominator are exact doubles (< 2^53, so converted as signed integers: one
    // instruction where an unsigned conversion takes several) and the quotient is correctly
    // rounded, so the map is monotone in t and exact wherever t / denominator is a dyadic
    // number. A power-of-two denominator divides exactly, so multiplying by its exact
    // reciprocal is bit-identical and spares a division on the hot path.
    const auto denominator = static_cast<std::int64_t>(refine << max_depth);
    const double numerator = static_cast<double>(static_cast<std::int64_t>(t));
    const double q = (denominator & (denominator - 1)) == 0
                         ? numerator * (1.0 / static_cast<double>(denominator))
                         : numerator / static_cast<double>(denominator);
    return root_lo_[axis] + root_side_ * q;
  }
  /// The N+1 edges along `axis` of a node's box split into N equal parts: out[0..N]. Inline,
  /// as the splits' evaluation calls it with a constant N.
  void sub_edges(const Node<D>& n, int axis, int parts, double* out) const {
    for (int k = 0; k <= parts; ++k)
      out[k] = sub_coord(n, axis, std::uint64_t(k), std::uint64_t(parts));
  }
  /// The coordinate along `axis` at the fraction numerator / denominator of a node's side from
  /// its low corner, correctly rounded from the exact position: positions equal as rationals
  /// are equal bit for bit, whichever node and fraction give them.
  /// @pre denominator << max_depth and the lattice position stay below 2^53
  double sub_coord(const Node<D>& n, int axis, std::uint64_t numerator,
                   std::uint64_t denominator) const {
    return lattice_coord(axis, denominator * n.anchor[axis] + numerator * cells(n.level),
                         denominator);
  }

  /// Leaves in Morton order (depth-first, children in index order).
  std::vector<NodeId> leaves() const;
  /// The leaf whose closed box contains x, x clamped into the root first; on a shared face
  /// the upper leaf.
  NodeId locate(const Vec<D>& x) const;

 private:
  Vec<D> root_lo_;
  double root_side_;
  std::array<double, max_depth + 1> sides_;
  BulkArray<Node<D>> nodes_;
  std::size_t leaf_count_ = 1;
};

/// Interleaves the anchor's bits (axis 0 least significant): the leaves' order along the
/// Morton curve, and a key unique among leaves.
template <int D>
std::uint64_t morton_key(const std::array<std::uint32_t, D>& anchor);

extern template class Tree<2>;
extern template class Tree<3>;

}  // namespace cdf
