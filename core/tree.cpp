#include "core/tree.h"

#include <cmath>
#include <string>

#include "core/errors.h"

namespace cdf {

template <int D>
Tree<D>::Tree(const Vec<D>& lo, double side) : root_lo_(lo), root_side_(side) {
  if (!lo.allFinite()) throw InputError("root: the lower corner is not finite");
  if (!std::isfinite(side) || !(side > 0))
    throw InputError("root: the side must be a positive finite number, not " +
                     std::to_string(side));
  if (!(lo.array() + side).allFinite()) throw InputError("root: the upper corner overflows");
  nodes_.push_back(Node<D>{{}, 0, 0});
  for (int level = 0; level <= max_depth; ++level) sides_[level] = std::ldexp(side, -level);
}

template <int D>
Box<D> Tree<D>::box(const Node<D>& n) const {
  Box<D> b;
  const std::uint64_t s = cells(n.level);
  for (int i = 0; i < D; ++i) {
    b.lo[i] = lattice_coord(i, n.anchor[i]);
    b.hi[i] = lattice_coord(i, n.anchor[i] + s);
  }
  return b;
}

template <int D>
std::vector<NodeId> Tree<D>::leaves() const {
  std::vector<NodeId> out;
  out.reserve(leaf_count_);
  std::vector<NodeId> stack{root()};
  while (!stack.empty()) {
    const NodeId n = stack.back();
    stack.pop_back();
    if (is_leaf(n)) {
      out.push_back(n);
      continue;
    }
    for (int k = Dim<D>::children - 1; k >= 0; --k) stack.push_back(child(n, k));
  }
  return out;
}

template <int D>
NodeId Tree<D>::locate(const Vec<D>& x) const {
  const Vec<D> y = root_box().clamp(x);
  NodeId n = root();
  while (!is_leaf(n)) {
    const Node<D>& nd = node(n);
    const std::uint64_t half = cells(nd.level + 1);
    int k = 0;
    for (int i = 0; i < D; ++i)
      if (y[i] >= lattice_coord(i, nd.anchor[i] + half)) k |= 1 << i;
    n = child(n, k);
  }
  return n;
}

template <int D>
std::uint64_t morton_key(const std::array<std::uint32_t, D>& anchor) {
  std::uint64_t key = 0;
  for (int b = 0; b < Dim<D>::max_depth; ++b)
    for (int i = 0; i < D; ++i) key |= std::uint64_t{anchor[i] >> b & 1u} << (b * D + i);
  return key;
}

template class Tree<2>;
template class Tree<3>;
template std::uint64_t morton_key<2>(const std::array<std::uint32_t, 2>&);
template std::uint64_t morton_key<3>(const std::array<std::uint32_t, 3>&);

}  // namespace cdf
