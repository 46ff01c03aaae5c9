#include "core/offset_nodes.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "core/leaf_sampler.h"
#include "core/sorted_search.h"

namespace cdf {
namespace {

/// Which sub-boxes along each side of a node's leaf hold its level: side 2 * axis + upper, then
/// the sub-box's position along the other axes, the lower axis varying fastest. One bit each,
/// packed node after node: a byte each took 150 bytes a node in 3D (five parts), more than the
/// rest of a node's data, and 24 KiB a node at 64 parts.
template <int D>
class SideFlags {
 public:
  /// Bit `first + i` of the flags, for the `per_side` positions of one side.
  struct Side {
    const std::uint64_t* words;
    std::size_t first;
    bool operator[](std::size_t i) const {
      const std::size_t bit = first + i;
      return (words[bit / 64] >> (bit % 64) & 1) != 0;
    }
  };

  explicit SideFlags(int parts) : parts_(parts), per_side_(1) {
    for (int i = 1; i < D; ++i) per_side_ *= parts;
  }
  int per_side() const { return per_side_; }
  /// Starts the flags of a new node, all clear.
  void add_node() { words_.resize(words_for(++nodes_), 0); }
  /// Marks sub-box `at` of the last node on every side it lies along.
  void mark(const std::array<int, D>& at) {
    const std::size_t node = (nodes_ - 1) * bits_per_node();
    for (int axis = 0; axis < D; ++axis) {
      std::size_t along = 0;
      for (int i = D - 1; i >= 0; --i)
        if (i != axis) along = along * parts_ + at[i];
      if (at[axis] == 0) set(node + std::size_t(2 * axis) * per_side_ + along);
      if (at[axis] == parts_ - 1) set(node + std::size_t(2 * axis + 1) * per_side_ + along);
    }
  }
  /// Forgets the last node, clearing its flags in the word it may share with the one before.
  void drop_last() {
    words_.resize(words_for(--nodes_));
    if (const std::size_t used = nodes_ * bits_per_node() % 64; used != 0)
      words_.back() &= (std::uint64_t{1} << used) - 1;
  }
  Side of(std::uint32_t node, int side) const {
    return {words_.data(), node * bits_per_node() + std::size_t(side) * per_side_};
  }

 private:
  std::size_t bits_per_node() const { return std::size_t{2} * D * per_side_; }
  std::size_t words_for(std::size_t nodes) const { return (nodes * bits_per_node() + 63) / 64; }
  void set(std::size_t bit) { words_[bit / 64] |= std::uint64_t{1} << (bit % 64); }

  int parts_, per_side_;
  std::size_t nodes_ = 0;
  std::vector<std::uint64_t> words_;
};

/// Whether a flagged sub-box of a's side touches one of b's across their shared face. Positions
/// along the face are in units of a finest cell / parts: exact integers.
template <int D>
bool touching(const Node<D>& a, const Node<D>& b, int axis, typename SideFlags<D>::Side fa,
              typename SideFlags<D>::Side fb, int parts, int per_side) {
  const std::uint64_t ca = Tree<D>::cells(a.level), cb = Tree<D>::cells(b.level);
  for (int i = 0; i < per_side; ++i) {
    if (!fa[i]) continue;
    for (int j = 0; j < per_side; ++j) {
      if (!fb[j]) continue;
      bool overlap = true;
      for (int k = 0, ri = i, rj = j; k < D && overlap; ++k) {
        if (k == axis) continue;
        const std::uint64_t a0 = std::uint64_t{a.anchor[k]} * parts + (ri % parts) * ca;
        const std::uint64_t b0 = std::uint64_t{b.anchor[k]} * parts + (rj % parts) * cb;
        overlap = a0 <= b0 + cb && b0 <= a0 + ca;
        ri /= parts;
        rj /= parts;
      }
      if (overlap) return true;
    }
  }
  return false;
}

}  // namespace

template <int D>
SurfaceNodes<D> surface_nodes(const Field<D>& field, const LeafAdjacency<D>& adjacency,
                              std::span<const char> counted) {
  const PointSet<D>& points = field.points();
  SurfaceNodes<D> out;
  out.leaf_of_point.resize(points.size());
  std::vector<Vec<D>> sum(adjacency.size(), Vec<D>::Zero());
  std::vector<std::uint32_t> count(adjacency.size(), 0);
  for (std::uint32_t p = 0; p < points.size(); ++p) {
    const std::uint32_t leaf = adjacency.dense(field.tree().locate(points[PointId{p}]));
    out.leaf_of_point[p] = leaf;
    if (!counted.empty() && !counted[p]) continue;
    sum[leaf] += points[PointId{p}];
    ++count[leaf];
  }
  for (std::uint32_t leaf = 0; leaf < adjacency.size(); ++leaf) {
    if (count[leaf] == 0) continue;
    out.position.push_back(sum[leaf] / count[leaf]);
    out.leaf.push_back(leaf);
  }
  return out;
}

template <int D>
OffsetNodes<D> offset_nodes(const Field<D>& field, const LeafAdjacency<D>& adjacency,
                            const NearestCandidates<D>& nearest, std::span<const double> levels,
                            int subsamples) {
  const Tree<D>& tree = field.tree();
  const int parts = subsamples;
  LeafSampler<D> sampler(field, parts);
  SideFlags<D> sides(parts);
  OffsetNodes<D> out;
  std::vector<std::uint32_t> first_of_leaf(adjacency.size() + 1, 0);
  std::vector<double> levels2;
  for (double d : levels) levels2.push_back(d * d);
  std::vector<int> crossing(sampler.sub_count());
  for (std::uint32_t leaf = 0; leaf < adjacency.size(); ++leaf) {
    first_of_leaf[leaf] = static_cast<std::uint32_t>(out.size());
    const NodeId id = adjacency.leaf(leaf);
    const double lo = field.dmin2(id), hi = field.dmax2(id);
    auto k = levels2.begin() + 1 +
             std::ptrdiff_t(count_below(std::span<const double>(levels2).subspan(1), lo));
    if (k == levels2.end() || *k > hi) continue;
    sampler.sample(id, nearest.of(leaf));
    for (; k != levels2.end() && *k <= hi; ++k) {
      std::array<std::uint64_t, D> odd_sum{};  // per axis, 2 i + 1 summed over positions i
      std::uint64_t holding = 0;
      sides.add_node();
      // The sub-boxes the level crosses, gathered branch-free: which ones is unpredictable.
      std::size_t count = 0;
      for (int sub = 0; sub < sampler.sub_count(); ++sub) {
        crossing[count] = sub;
        count += sampler.crosses(sub, *k);
      }
      for (std::size_t c = 0; c < count; ++c) {
        const std::array<int, D>& at = sampler.sub_index(crossing[c]);
        for (int i = 0; i < D; ++i) odd_sum[i] += 2 * std::uint64_t(at[i]) + 1;
        ++holding;
        sides.mark(at);
      }
      if (holding == 0) {
        sides.drop_last();
        continue;
      }
      out.position.push_back(sampler.mean_midpoint(odd_sum, holding));
      out.level.push_back(static_cast<int>(k - levels2.begin()));
      out.leaf.push_back(leaf);
    }
  }
  first_of_leaf.back() = static_cast<std::uint32_t>(out.size());
  const auto node_at = [&](std::uint32_t leaf, int level) {
    for (std::uint32_t n = first_of_leaf[leaf]; n < first_of_leaf[leaf + 1]; ++n)
      if (out.level[n] == level) return n;
    return LeafAdjacency<D>::none;
  };
  // Per leaf, its face neighbours after it, gathered without a branch: which of a leaf's
  // neighbours they are is unpredictable.
  std::vector<std::uint32_t> later_faces;
  std::size_t later_count = 0;
  std::uint32_t gathered_for = LeafAdjacency<D>::none;
  for (std::uint32_t na = 0; na < out.size(); ++na) {
    const std::uint32_t a = out.leaf[na];
    const Node<D>& node_a = tree.node(adjacency.leaf(a));
    if (a != gathered_for) {
      const auto around = adjacency.neighbours_of(a);
      if (later_faces.size() < around.size()) later_faces.resize(around.size());
      later_count = 0;
      for (const auto& n : around) {
        later_faces[later_count] = n.leaf;
        later_count += (n.contact == Contact::face) & (n.leaf > a);
      }
      gathered_for = a;
    }
    for (std::size_t i = 0; i < later_count; ++i) {
      const std::uint32_t b = later_faces[i];
      const std::uint32_t nb = node_at(b, out.level[na]);
      if (nb == LeafAdjacency<D>::none) continue;
      const Node<D>& node_b = tree.node(adjacency.leaf(b));
      const std::uint64_t ca = Tree<D>::cells(node_a.level), cb = Tree<D>::cells(node_b.level);
      int axis = 0;
      while (node_a.anchor[axis] + ca != node_b.anchor[axis] &&
             node_b.anchor[axis] + cb != node_a.anchor[axis])
        ++axis;
      const bool a_below = node_a.anchor[axis] + ca == node_b.anchor[axis];
      if (touching<D>(node_a, node_b, axis, sides.of(na, 2 * axis + (a_below ? 1 : 0)),
                      sides.of(nb, 2 * axis + (a_below ? 0 : 1)), parts, sides.per_side()))
        out.joins.push_back({na, nb});
    }
  }
  return out;
}

template SurfaceNodes<2> surface_nodes(const Field<2>&, const LeafAdjacency<2>&,
                                       std::span<const char>);
template SurfaceNodes<3> surface_nodes(const Field<3>&, const LeafAdjacency<3>&,
                                       std::span<const char>);
template OffsetNodes<2> offset_nodes(const Field<2>&, const LeafAdjacency<2>&,
                                     const NearestCandidates<2>&, std::span<const double>, int);
template OffsetNodes<3> offset_nodes(const Field<3>&, const LeafAdjacency<3>&,
                                     const NearestCandidates<3>&, std::span<const double>, int);

}  // namespace cdf
