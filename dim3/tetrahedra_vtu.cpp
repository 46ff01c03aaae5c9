#include "dim3/tetrahedra_vtu.h"

#include "core/vtu_text.h"

namespace cdf {

void write_tetrahedra_vtu(std::span<const Vec<3>> sites,
                          std::span<const std::array<std::uint32_t, 4>> tetrahedra,
                          std::ostream& stream) {
  TextOut out(stream);
  begin_unstructured_grid(sites.size(), tetrahedra.size(), out);
  write_vtu_points<3>(sites, out);
  // VTK_TETRA (10) has the fourth point on the right-hand normal of the first three, the
  // opposite of orientation<3>'s positive sign: two vertices swap.
  write_uniform_cells<4>(tetrahedra, 10, {1, 0, 2, 3}, out);
  end_unstructured_grid(out);
}

}  // namespace cdf
