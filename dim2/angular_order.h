/// @file
/// The exact counter-clockwise order of directions around a point, starting from +x: what face
/// tracing sorts each node's edges by.
#pragma once

#include "core/robust_predicates.h"
#include "core/types.h"

namespace cdf {

/// Whether the direction from c to p comes before the direction from c to q, counter-clockwise
/// from +x: the upper half-plane and the +x axis first, then by exact turns.
/// @pre p != c and q != c
inline bool counter_clockwise_before(const Vec<2>& c, const Vec<2>& p, const Vec<2>& q) {
  const auto upper = [&c](const Vec<2>& r) {
    return r.y() > c.y() || (r.y() == c.y() && r.x() > c.x());
  };
  const bool p_upper = upper(p);
  if (p_upper != upper(q)) return p_upper;
  return orient(c, p, q) > 0;
}

}  // namespace cdf
