/// @file
/// Writers for a field's leaves: the leaves CSV of the contract, and a VTK XML unstructured grid
/// (VTK_PIXEL cells in 2D, VTK_VOXEL in 3D) with dmin2, dmax2, ncand and level as cell data.
#pragma once

#include <ostream>

#include "core/field.h"

namespace cdf {

/// CSV, header `level,x0,y0[,z0],side,dmin2,dmax2,ncand,candidates`, one row per leaf in Morton
/// order; reals with 17 significant digits so they read back exactly; candidates space-separated
/// 0-based input indices.
template <int D>
void write_leaves_csv(const Field<D>& field, std::ostream& out);

/// VTK XML UnstructuredGrid (ASCII), readable by ParaView and VTK's vtkXMLUnstructuredGridReader.
template <int D>
void write_leaves_vtu(const Field<D>& field, std::ostream& out);

extern template void write_leaves_csv(const Field<2>&, std::ostream&);
extern template void write_leaves_csv(const Field<3>&, std::ostream&);
extern template void write_leaves_vtu(const Field<2>&, std::ostream&);
extern template void write_leaves_vtu(const Field<3>&, std::ostream&);

}  // namespace cdf
