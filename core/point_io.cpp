#include "core/point_io.h"

#include <fstream>

#include "core/errors.h"
#include "core/text_fields.h"

namespace cdf {

template <int D>
PointSet<D> read_points(std::istream& in, const std::string& name) {
  std::vector<Vec<D>> coords;
  std::vector<std::uint32_t> objects;
  std::string line;
  std::size_t line_no = 0, columns = 0;
  bool first_content = true;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string_view content = std::string_view(line).substr(0, line.find('#'));
    const auto fields = split_fields(content);
    if (fields.empty()) continue;
    const std::string where = name + ":" + std::to_string(line_no);
    // The first line with content may name the columns instead of holding a point.
    const bool header = first_content && !starts_number(fields[0]);
    first_content = false;
    if (header) continue;
    if (fields.size() != D && fields.size() != D + 1)
      throw InputError(where + ": " + std::to_string(fields.size()) + " fields; expected " +
                       std::to_string(D) + " coordinates and an optional object id");
    if (columns == 0) columns = fields.size();
    if (fields.size() != columns)
      throw InputError(where + ": " + std::to_string(fields.size()) +
                       " fields where earlier lines have " + std::to_string(columns));
    Vec<D> p;
    for (int i = 0; i < D; ++i) p[i] = parse_real(fields[i], where);
    coords.push_back(p);
    if (columns == D + 1) objects.push_back(parse_index(fields[D], where));
  }
  if (in.bad()) throw InputError(name + ": read error");
  if (coords.empty()) throw InputError(name + ": no points");
  return PointSet<D>(std::move(coords), std::move(objects));
}

template <int D>
PointSet<D> read_points_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open for reading");
  return read_points<D>(in, path);
}

template PointSet<2> read_points(std::istream&, const std::string&);
template PointSet<3> read_points(std::istream&, const std::string&);
template PointSet<2> read_points_file(const std::string&);
template PointSet<3> read_points_file(const std::string&);

}  // namespace cdf
