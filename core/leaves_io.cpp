#include "core/leaves_io.h"

#include <string>

#include "core/text_fields.h"

namespace cdf {
namespace {

/// Appends a real that reads back exactly.
void put_real(std::string& s, double v) {
  s += real_text(v).view();
}

void put_uint(std::string& s, std::uint64_t v) {
  s += std::to_string(v);
}

}  // namespace

template <int D>
void write_leaves_csv(const Field<D>& field, std::ostream& out) {
  const Tree<D>& tree = field.tree();
  std::string s = D == 2 ? "level,x0,y0," : "level,x0,y0,z0,";
  s += "side,dmin2,dmax2,ncand,candidates\n";
  for (NodeId leaf : tree.leaves()) {
    const Node<D>& n = tree.node(leaf);
    const Box<D> b = tree.box(n);
    put_uint(s, n.level);
    for (int i = 0; i < D; ++i) {
      s += ',';
      put_real(s, b.lo[i]);
    }
    s += ',';
    put_real(s, tree.side(n.level));
    s += ',';
    put_real(s, field.dmin2(leaf));
    s += ',';
    put_real(s, field.dmax2(leaf));
    const auto cands = field.candidates(leaf);
    s += ',';
    put_uint(s, cands.size());
    s += ',';
    for (std::size_t k = 0; k < cands.size(); ++k) {
      if (k) s += ' ';
      put_uint(s, index(cands[k]));
    }
    s += '\n';
    if (s.size() > (1u << 20)) {
      out << s;
      s.clear();
    }
  }
  out << s;
}

template <int D>
void write_leaves_vtu(const Field<D>& field, std::ostream& out) {
  const Tree<D>& tree = field.tree();
  const std::vector<NodeId> leaves = tree.leaves();
  constexpr int corners = Dim<D>::children;
  // VTK_PIXEL and VTK_VOXEL number their corners with x fastest, as child indices do.
  constexpr int cell_type = D == 2 ? 8 : 11;
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << leaves.size() * corners
      << "\" NumberOfCells=\"" << leaves.size() << "\">\n";
  std::string s;
  s += "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (NodeId leaf : leaves) {
    const Box<D> b = tree.box(leaf);
    for (int k = 0; k < corners; ++k) {
      for (int i = 0; i < 3; ++i) {
        put_real(s, i < D ? ((k >> i & 1) ? b.hi[i] : b.lo[i]) : 0.0);
        s += i < 2 ? ' ' : '\n';
      }
    }
  }
  s += "</DataArray>\n</Points>\n<Cells>\n";
  s += "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < leaves.size() * corners; ++c) {
    put_uint(s, c);
    s += (c + 1) % corners ? ' ' : '\n';
  }
  s += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t c = 1; c <= leaves.size(); ++c) {
    put_uint(s, c * corners);
    s += '\n';
  }
  s += "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < leaves.size(); ++c) s += std::to_string(cell_type) + "\n";
  s += "</DataArray>\n</Cells>\n<CellData Scalars=\"dmin2\">\n";
  const auto array = [&](const char* type, const char* name, auto value) {
    s += std::string("<DataArray type=\"") + type + "\" Name=\"" + name + "\" format=\"ascii\">\n";
    for (NodeId leaf : leaves) {
      value(leaf);
      s += '\n';
    }
    s += "</DataArray>\n";
  };
  array("Float64", "dmin2", [&](NodeId n) { put_real(s, field.dmin2(n)); });
  array("Float64", "dmax2", [&](NodeId n) { put_real(s, field.dmax2(n)); });
  array("Int32", "ncand", [&](NodeId n) { put_uint(s, field.candidates(n).size()); });
  array("Int32", "level", [&](NodeId n) { put_uint(s, tree.node(n).level); });
  s += "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  out << s;
}

template void write_leaves_csv(const Field<2>&, std::ostream&);
template void write_leaves_csv(const Field<3>&, std::ostream&);
template void write_leaves_vtu(const Field<2>&, std::ostream&);
template void write_leaves_vtu(const Field<3>&, std::ostream&);

}  // namespace cdf
