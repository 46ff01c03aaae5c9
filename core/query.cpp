#include "core/query.h"

#include <algorithm>
#include <cassert>
#include <limits>

#include "core/errors.h"

namespace cdf {

template <int D>
Closest closest(const Field<D>& field, const std::type_identity_t<Vec<D>>& x) {
  if (!x.allFinite()) throw InputError("query: the position is not finite");
  if (!field.tree().root_box().contains(x))
    throw InputError("query: the position is outside the root");
  Closest out{std::numeric_limits<double>::infinity(), {}};
  for (PointId p : field.candidates(field.tree().locate(x))) {
    const double d2 = dist2(field.points()[p], x);
    if (d2 < out.dist2) {
      out.dist2 = d2;
      out.points.clear();
    }
    if (d2 == out.dist2) out.points.push_back(p);
  }
  return out;
}

template <int D>
double nearest_dist2(const Field<D>& field, const std::type_identity_t<Vec<D>>& x) {
  assert(x.allFinite() && field.tree().root_box().contains(x));
  double best = std::numeric_limits<double>::infinity();
  for (PointId p : field.candidates(field.tree().locate(x)))
    best = std::min(best, dist2(field.points()[p], x));
  return best;
}

template Closest closest(const Field<2>&, const Vec<2>&);
template double nearest_dist2(const Field<2>&, const Vec<2>&);
template double nearest_dist2(const Field<3>&, const Vec<3>&);
template Closest closest(const Field<3>&, const Vec<3>&);

}  // namespace cdf
