/// @file
/// Neighbour finding (thesis 3.1.1) by a top-down walk, in exact integer arithmetic: a leaf's
/// all-neighbours are the other leaves touching its closed box, its face neighbours those sharing
/// a (D-1)-dimensional piece of boundary, its corner neighbours the rest.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/tree.h"

namespace cdf {

/// How two closed cells meet.
enum class Contact { none, same, face, corner };

template <int D>
Contact contact(const Tree<D>& tree, NodeId a, NodeId b) {
  const Node<D>& na = tree.node(a);
  const Node<D>& nb = tree.node(b);
  const std::uint64_t sa = Tree<D>::cells(na.level);
  const std::uint64_t sb = Tree<D>::cells(nb.level);
  int touching_axes = 0;
  for (int i = 0; i < D; ++i) {
    const std::uint64_t alo = na.anchor[i], ahi = alo + sa;
    const std::uint64_t blo = nb.anchor[i], bhi = blo + sb;
    if (ahi < blo || bhi < alo) return Contact::none;
    if (ahi == blo || bhi == alo) ++touching_axes;
  }
  if (touching_axes == 0) return a == b ? Contact::same : Contact::none;
  return touching_axes == 1 ? Contact::face : Contact::corner;
}

/// Calls fn(leaf) for every leaf whose closed box meets the closed integer box [lo, hi] (in
/// units of the finest cell), visiting only subtrees that meet it.
template <int D, class Fn>
void for_each_leaf_meeting(const Tree<D>& tree, const std::array<std::uint64_t, D>& lo,
                           const std::array<std::uint64_t, D>& hi, Fn&& fn) {
  NodeId stack[Tree<D>::max_depth * Dim<D>::children + 1];
  int top = 0;
  stack[top++] = Tree<D>::root();
  while (top > 0) {
    const NodeId n = stack[--top];
    const Node<D>& nd = tree.node(n);
    const std::uint64_t s = Tree<D>::cells(nd.level);
    bool meets = true;
    for (int i = 0; i < D; ++i) meets = meets && nd.anchor[i] <= hi[i] && lo[i] <= nd.anchor[i] + s;
    if (!meets) continue;
    if (nd.is_leaf()) {
      fn(n);
      continue;
    }
    for (int k = Dim<D>::children - 1; k >= 0; --k) stack[top++] = tree.child(n, k);
  }
}

/// The child of internal node n whose box holds lattice position p (in finest cells).
template <int D>
NodeId child_towards(const Tree<D>& tree, NodeId n, const std::array<std::uint64_t, D>& p) {
  const Node<D>& at = tree.node(n);
  const std::uint64_t half = Tree<D>::cells(at.level + 1);
  int k = 0;
  for (int i = 0; i < D; ++i)
    if (p[i] >= at.anchor[i] + half) k |= 1 << i;
  return tree.child(n, k);
}

/// Appends to `out` the leaves sharing a face with `leaf`: across each face, a descent to the
/// cell of its size there, which is a leaf no smaller (the one neighbour) or holds the smaller
/// leaves along that face. A few steps per face, not a walk over the whole closed box.
template <int D>
void face_neighbours(const Tree<D>& tree, NodeId leaf, std::vector<NodeId>& out) {
  if (leaf == Tree<D>::root()) return;  // it has no ancestors, and no neighbours either
  const Node<D>& nd = tree.node(leaf);
  const std::uint64_t side = Tree<D>::cells(nd.level), full = Tree<D>::cells(0);
  // The leaf's ancestors, root first. The descent to the cell across a face passes through
  // every ancestor whose box holds that cell, so it starts from the deepest: mostly the parent
  // or the grandparent, a step or two instead of the whole depth per face.
  NodeId path[Tree<D>::max_depth + 1];
  int depth = 0;
  std::array<std::uint64_t, D> own;
  for (int i = 0; i < D; ++i) own[i] = nd.anchor[i];
  for (NodeId n = Tree<D>::root(); n != leaf; n = child_towards<D>(tree, n, own)) path[depth++] = n;
  NodeId stack[Tree<D>::max_depth * Dim<D>::children + 1];
  for (int axis = 0; axis < D; ++axis) {
    for (const bool upper : {false, true}) {
      if (upper ? nd.anchor[axis] + side == full : nd.anchor[axis] == 0) continue;
      std::array<std::uint64_t, D> target = own;
      target[axis] = upper ? target[axis] + side : target[axis] - side;
      // Only the face's axis moved: an ancestor holds the target if it does along that axis.
      int from = depth - 1;
      while (from > 0) {
        const Node<D>& a = tree.node(path[from]);
        if (target[axis] >= a.anchor[axis] &&
            target[axis] < a.anchor[axis] + Tree<D>::cells(a.level))
          break;
        --from;
      }
      NodeId n = path[from];
      while (!tree.is_leaf(n) && tree.node(n).level < nd.level)
        n = child_towards<D>(tree, n, target);
      // Below the cell across the face, the children on the face's side: bit `axis` clear when
      // the face is the leaf's upper one.
      int top = 0;
      stack[top++] = n;
      while (top > 0) {
        const NodeId m = stack[--top];
        if (tree.is_leaf(m)) {
          out.push_back(m);
          continue;
        }
        for (int k = Dim<D>::children - 1; k >= 0; --k)
          if (((k >> axis) & 1) == (upper ? 0 : 1)) stack[top++] = tree.child(m, k);
      }
    }
  }
}

/// The children of a node that lie on one side of its centre along each axis: bit k of
/// lower_half(i) is set when child k's box is the lower half along axis i.
template <int D>
constexpr std::uint32_t lower_half(int axis) {
  std::uint32_t mask = 0;
  for (int k = 0; k < Dim<D>::children; ++k)
    if (((k >> axis) & 1) == 0) mask |= 1u << k;
  return mask;
}

/// How two distinct nodes known to touch meet: across a face if they abut along one axis only,
/// else at a corner. The walk below has both nodes at hand, where contact() reads them again and
/// first tests whether they touch at all.
template <int D>
Contact touching_contact(const Node<D>& a, const Node<D>& b) {
  const std::uint64_t sa = Tree<D>::cells(a.level), sb = Tree<D>::cells(b.level);
  int abutting = 0;
  for (int i = 0; i < D; ++i) {
    const std::uint64_t alo = a.anchor[i], blo = b.anchor[i];
    abutting += (alo + sa == blo) | (blo + sb == alo);
  }
  return abutting == 1 ? Contact::face : Contact::corner;
}

/// Calls fn(a, b, contact) once for every unordered pair of distinct leaves whose closed boxes
/// meet, with how they meet (face or corner), in time linear in the pairs: within each node its
/// children's pairs (every 2^D children meet at their centre), then of two touching nodes the
/// children of the larger that touch the other, until both are leaves. Each leaf pair descends from
/// one pair of siblings, by one path.
template <int D, class Fn>
void for_each_touching_pair(const Tree<D>& tree, Fn&& fn) {
  constexpr int children = Dim<D>::children;
  constexpr std::uint32_t all = (1u << children) - 1;
  // Depth first: each split adds at most 2^D - 1 pairs, and a path splits at most twice per
  // level (once each side).
  struct Pair {
    NodeId a, b;
  };
  Pair stack[children * (children - 1) / 2 + 2 * Tree<D>::max_depth * (children - 1)];
  for (std::uint32_t n = 0; n < tree.size(); ++n) {
    if (tree.is_leaf(NodeId{n})) continue;
    int top = 0;
    for (int k = children - 1; k >= 0; --k)
      for (int l = children - 1; l > k; --l)
        stack[top++] = {tree.child(NodeId{n}, k), tree.child(NodeId{n}, l)};
    while (top > 0) {
      const Pair p = stack[--top];
      const Node<D>& na = tree.node(p.a);
      const Node<D>& nb = tree.node(p.b);
      if (na.is_leaf() && nb.is_leaf()) {
        fn(p.a, p.b, touching_contact<D>(na, nb));
        continue;
      }
      const bool split_a = !na.is_leaf() && (nb.is_leaf() || na.level <= nb.level);
      const Node<D>& big = split_a ? na : nb;
      const Node<D>& other = split_a ? nb : na;
      const NodeId stays = split_a ? p.b : p.a;
      // A half of the larger box meets the other box where the other reaches its centre plane.
      const std::uint64_t half = Tree<D>::cells(big.level + 1);
      const std::uint64_t other_side = Tree<D>::cells(other.level);
      std::uint32_t touching = all;
      for (int i = 0; i < D; ++i) {
        const std::uint64_t centre = std::uint64_t{big.anchor[i]} + half;
        const std::uint64_t lo = other.anchor[i], hi = lo + other_side;
        const std::uint32_t lower = lo <= centre ? lower_half<D>(i) : 0;
        const std::uint32_t upper = hi >= centre ? all & ~lower_half<D>(i) : 0;
        touching &= lower | upper;
      }
      for (int k = children - 1; k >= 0; --k)
        if ((touching >> k) & 1) stack[top++] = {NodeId{big.first_child + std::uint32_t(k)}, stays};
    }
  }
}

/// Appends to `out` the leaves meeting `leaf` of the wanted kind: all (face or corner), face only,
/// or corner only. The leaf itself is never included.
enum class Neighbourhood { all, face, corner };

template <int D>
void neighbours(const Tree<D>& tree, NodeId leaf, Neighbourhood kind, std::vector<NodeId>& out) {
  if (kind == Neighbourhood::face) {
    face_neighbours(tree, leaf, out);
    return;
  }
  const Node<D>& nd = tree.node(leaf);
  std::array<std::uint64_t, D> lo, hi;
  for (int i = 0; i < D; ++i) {
    lo[i] = nd.anchor[i];
    hi[i] = lo[i] + Tree<D>::cells(nd.level);
  }
  for_each_leaf_meeting<D>(tree, lo, hi, [&](NodeId m) {
    const Contact c = contact(tree, leaf, m);
    const bool wanted = (c == Contact::face && kind != Neighbourhood::corner) ||
                        (c == Contact::corner && kind != Neighbourhood::face);
    if (wanted) out.push_back(m);
  });
}

}  // namespace cdf
