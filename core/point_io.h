/// @file
/// Reading the points format: text, one point per line, fields separated by commas or white
/// space, `#` to the end of a line a comment, an optional first line naming the columns; D
/// coordinates, then an optional whole-number object id.
#pragma once

#include <istream>
#include <string>

#include "core/point_set.h"

namespace cdf {

/// @param name  the file name used in error messages
/// @throw InputError naming the file and line: an unparsable number, NaN or infinity, a wrong or
///        inconsistent column count, a bad object id, no points at all
template <int D>
PointSet<D> read_points(std::istream& in, const std::string& name);

/// Reads a points file from disk.
/// @throw InputError also when the file cannot be opened
template <int D>
PointSet<D> read_points_file(const std::string& path);

extern template PointSet<2> read_points(std::istream&, const std::string&);
extern template PointSet<3> read_points(std::istream&, const std::string&);
extern template PointSet<2> read_points_file(const std::string&);
extern template PointSet<3> read_points_file(const std::string&);

}  // namespace cdf
