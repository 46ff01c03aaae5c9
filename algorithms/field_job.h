/// @file
/// A field as a job: which feature to refine about, by which method to compute it, over which
/// root. The composite behind `cdfmesh field` and the field cases.
#pragma once

#include <optional>
#include <vector>

#include "core/field.h"
#include "core/refine.h"

namespace cdf {

/// The feature predicates of thesis 3.2.
/// `short_lists` refines while a leaf has more than `short_limit` candidates at several places.
enum class Refinement { levels, voronoi, objects, short_lists };
/// Root-down filters a parent's candidates; surface-out recomputes the same tree's field by
/// propagation from the points (thesis 3.1.3).
enum class Method { root_down, surface_out };

template <int D>
struct FieldJob {
  Refinement refinement = Refinement::voronoi;
  std::vector<double> levels;   ///< distances, ascending; used by Refinement::levels
  std::size_t short_limit = 8;  ///< used by Refinement::short_lists
  Method method = Method::root_down;
  std::optional<Cube<D>> root;  ///< default_root(points, largest level) when empty
  RefineOptions options;
};

/// @pre points outlive the returned field
/// @throw InputError, LimitError as refine_root_down does
template <int D>
Field<D> build_field(const PointSet<D>& points, const FieldJob<D>& job);

extern template Field<2> build_field(const PointSet<2>&, const FieldJob<2>&);
extern template Field<3> build_field(const PointSet<3>&, const FieldJob<3>&);

}  // namespace cdf
