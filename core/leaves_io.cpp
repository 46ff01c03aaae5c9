#include "core/leaves_io.h"

#include <string_view>
#include <vector>

#include "core/text_fields.h"
#include "core/text_out.h"

namespace cdf {

template <int D>
void write_leaves_csv(const Field<D>& field, std::ostream& stream) {
  const Tree<D>& tree = field.tree();
  TextOut out(stream);
  out << (D == 2 ? "level,x0,y0," : "level,x0,y0,z0,") << "side,dmin2,dmax2,ncand,candidates\n";
  for (NodeId leaf : tree.leaves()) {
    const Node<D>& n = tree.node(leaf);
    const Box<D> b = tree.box(n);
    out << n.level;
    for (int i = 0; i < D; ++i) out << ',' << real_text(b.lo[i]);
    out << ',' << real_text(tree.side(n.level)) << ',' << real_text(field.dmin2(leaf)) << ','
        << real_text(field.dmax2(leaf));
    const auto cands = field.candidates(leaf);
    out << ',' << cands.size() << ',';
    for (std::size_t k = 0; k < cands.size(); ++k) {
      if (k) out << ' ';
      out << index(cands[k]);
    }
    out << '\n';
  }
}

template <int D>
void write_leaves_vtu(const Field<D>& field, std::ostream& stream) {
  const Tree<D>& tree = field.tree();
  const std::vector<NodeId> leaves = tree.leaves();
  constexpr int corners = Dim<D>::children;
  // VTK_PIXEL (8) and VTK_VOXEL (11) number their corners with x fastest, as child indices do.
  constexpr std::string_view cell_type = D == 2 ? "8\n" : "11\n";
  TextOut out(stream);
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "<UnstructuredGrid>\n<Piece NumberOfPoints=\""
      << leaves.size() * corners << "\" NumberOfCells=\"" << leaves.size() << "\">\n";
  out << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (NodeId leaf : leaves) {
    const Box<D> b = tree.box(leaf);
    for (int k = 0; k < corners; ++k) {
      for (int i = 0; i < 3; ++i) {
        out << real_text(i < D ? ((k >> i & 1) ? b.hi[i] : b.lo[i]) : 0.0) << (i < 2 ? ' ' : '\n');
      }
    }
  }
  out << "</DataArray>\n</Points>\n<Cells>\n"
         "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < leaves.size() * corners; ++c)
    out << c << ((c + 1) % corners ? ' ' : '\n');
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t c = 1; c <= leaves.size(); ++c) out << c * corners << '\n';
  out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < leaves.size(); ++c) out << cell_type;
  out << "</DataArray>\n</Cells>\n<CellData Scalars=\"dmin2\">\n";
  const auto array = [&](std::string_view type, std::string_view name, auto value) {
    out << "<DataArray type=\"" << type << "\" Name=\"" << name << "\" format=\"ascii\">\n";
    for (NodeId leaf : leaves) out << value(leaf) << '\n';
    out << "</DataArray>\n";
  };
  array("Float64", "dmin2", [&](NodeId n) { return real_text(field.dmin2(n)); });
  array("Float64", "dmax2", [&](NodeId n) { return real_text(field.dmax2(n)); });
  array("Int32", "ncand", [&](NodeId n) { return field.candidates(n).size(); });
  array("Int32", "level", [&](NodeId n) { return tree.node(n).level; });
  out << "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

template void write_leaves_csv(const Field<2>&, std::ostream&);
template void write_leaves_csv(const Field<3>&, std::ostream&);
template void write_leaves_vtu(const Field<2>&, std::ostream&);
template void write_leaves_vtu(const Field<3>&, std::ostream&);

}  // namespace cdf
