#include "dim3/offset_surface_io.h"

#include "core/text_fields.h"
#include "core/text_out.h"
#include "core/vtu_text.h"

namespace cdf {

void write_offset_nodes_csv(const OffsetSurfaces& s, std::ostream& stream) {
  TextOut out(stream);
  out << "x,y,z,level\n";
  for (std::size_t n = 0; n < s.nodes.size(); ++n)
    out << real_text(s.nodes[n][0]) << ',' << real_text(s.nodes[n][1]) << ','
        << real_text(s.nodes[n][2]) << ',' << s.level[n] << '\n';
}

void write_offset_surfaces_vtu(const OffsetSurfaces& s, std::ostream& stream) {
  TextOut out(stream);
  const std::size_t nodes = s.nodes.size(), lines = s.edges.size();
  begin_unstructured_grid(nodes, nodes + lines, out);
  out << "<PointData Scalars=\"level\">\n"
         "<DataArray type=\"Int32\" Name=\"level\" format=\"ascii\">\n";
  for (const int level : s.level) out << level << '\n';
  out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"wall_distance\" format=\"ascii\">\n";
  for (const double d : s.wall_distance) out << real_text(d) << '\n';
  out << "</DataArray>\n</PointData>\n";
  write_vtu_points<3>(s.nodes, out);
  out << "<Cells>\n"
         "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t n = 0; n < nodes; ++n) out << n << '\n';
  for (const auto& [a, b] : s.edges) out << a << ' ' << b << '\n';
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t c = 1; c <= nodes; ++c) out << c << '\n';
  for (std::size_t c = 1; c <= lines; ++c) out << nodes + 2 * c << '\n';
  // VTK_VERTEX is 1, VTK_LINE 3.
  out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t n = 0; n < nodes; ++n) out << "1\n";
  for (std::size_t e = 0; e < lines; ++e) out << "3\n";
  out << "</DataArray>\n</Cells>\n";
  end_unstructured_grid(out);
}

}  // namespace cdf
