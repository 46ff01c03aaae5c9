/// @file
/// The pieces every VTK XML unstructured grid this project writes is made of (ASCII, one piece):
/// the opening, the points, cells of one kind, the closing.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "core/text_out.h"
#include "core/types.h"

namespace cdf {

/// Up to the point data (which the caller may write next, inside <PointData>).
inline void begin_unstructured_grid(std::size_t points, std::size_t cells, TextOut& out) {
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
         "<UnstructuredGrid>\n<Piece NumberOfPoints=\""
      << points << "\" NumberOfCells=\"" << cells << "\">\n";
}

/// The Points section: x y z per point, z = 0 in the plane; reals read back exactly.
template <int D>
void write_vtu_points(std::span<const Vec<D>> points, TextOut& out) {
  out << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec<D>& x : points) {
    out << real_text(x[0]) << ' ' << real_text(x[1]) << ' ';
    if constexpr (D == 3) {
      out << real_text(x[2]) << '\n';
    } else {
      out << "0\n";
    }
  }
  out << "</DataArray>\n</Points>\n";
}

/// The Cells section of cells of N points each, of VTK cell type `type`, each written in the
/// point order `order` (VTK's own orientation conventions).
template <std::size_t N>
void write_uniform_cells(std::span<const std::array<std::uint32_t, N>> cells, int type,
                         const std::array<int, N>& order, TextOut& out) {
  out << "<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& c : cells) {
    for (std::size_t k = 0; k < N; ++k) out << c[order[k]] << (k + 1 < N ? ' ' : '\n');
  }
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t k = 1; k <= cells.size(); ++k) out << N * k << '\n';
  out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < cells.size(); ++k) out << type << '\n';
  out << "</DataArray>\n</Cells>\n";
}

inline void end_unstructured_grid(TextOut& out) {
  out << "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

}  // namespace cdf
