#include "dim3/tetrahedra_vtu.h"

#include "core/text_fields.h"

namespace cdf {

void write_tetrahedra_vtu(std::span<const Vec<3>> sites,
                          std::span<const std::array<std::uint32_t, 4>> tetrahedra,
                          std::ostream& out) {
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
         "<UnstructuredGrid>\n<Piece NumberOfPoints=\""
      << sites.size() << "\" NumberOfCells=\"" << tetrahedra.size()
      << "\">\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec<3>& x : sites)
    out << format_real(x[0]) << ' ' << format_real(x[1]) << ' ' << format_real(x[2]) << '\n';
  out << "</DataArray>\n</Points>\n<Cells>\n"
         "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  // VTK's tetrahedra have the fourth point on the right-hand normal of the first three, the
  // opposite of orientation<3>'s positive sign: two vertices swap.
  for (const auto& t : tetrahedra) out << t[1] << ' ' << t[0] << ' ' << t[2] << ' ' << t[3] << '\n';
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t k = 1; k <= tetrahedra.size(); ++k) out << 4 * k << '\n';
  // VTK_TETRA is 10.
  out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < tetrahedra.size(); ++k) out << "10\n";
  out << "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

}  // namespace cdf
