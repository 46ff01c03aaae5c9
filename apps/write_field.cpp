#include "apps/write_field.h"

#include "apps/staged_output.h"
#include "apps/vdb_module.h"
#include "core/errors.h"
#include "core/leaves_io.h"
#include "dim2/quadtree_svg.h"

namespace cdf::app {

template <int D>
void write_field(const Field<D>& field, const FieldOutputs& out) {
  if constexpr (D != 2)
    if (!out.svg.empty()) throw InputError("--out-svg: pictures are drawn in 2D only");
  if constexpr (D != 3)
    if (!out.vdb.empty()) throw InputError("--out-vdb: OpenVDB grids are 3D; use --dim 3");
  StagedOutput staged;
  if (!out.leaves.empty()) write_leaves_csv(field, staged.open(out.leaves));
  if (!out.vtu.empty()) write_leaves_vtu(field, staged.open(out.vtu));
  if constexpr (D == 2)
    if (!out.svg.empty()) write_quadtree_svg(field, staged.open(out.svg));
  if constexpr (D == 3)
    if (!out.vdb.empty())
      write_vdb_by_module(field, {out.vdb_levels, out.vdb_half_width}, staged.open(out.vdb));
  staged.commit();
}

template void write_field(const Field<2>&, const FieldOutputs&);
template void write_field(const Field<3>&, const FieldOutputs&);

}  // namespace cdf::app
