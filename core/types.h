/// @file
/// The dimension parameter and the small types everything else is written in.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace cdf {

/// A point or vector of the D-dimensional space, D = 2 or 3.
template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

/// Counts that follow from the dimension, derived in one place.
template <int D>
struct Dim {
  static_assert(D == 2 || D == 3, "cdfmesh supports D = 2 and D = 3");
  static constexpr int children = 1 << D;
  static constexpr int faces = 2 * D;
  /// Deepest level: anchors are uint32 in units of the finest cell, and a Morton key of D * depth
  /// bits fits 64 bits (31 levels in 2D, 21 in 3D).
  static constexpr int max_depth = (63 / D < 31) ? 63 / D : 31;
};

/// Index of a node in a Tree's pool.
enum class NodeId : std::uint32_t {};
/// Index of a point in a PointSet, in input order.
enum class PointId : std::uint32_t {};

constexpr std::uint32_t index(NodeId n) {
  return static_cast<std::uint32_t>(n);
}
constexpr std::uint32_t index(PointId p) {
  return static_cast<std::uint32_t>(p);
}

}  // namespace cdf
