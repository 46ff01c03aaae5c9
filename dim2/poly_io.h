/// @file
/// Triangle's `.poly` files: vertices, oriented boundary segments and hole points, the input of
/// both meshing algorithms when a domain is given by its boundary (thesis 4.1.1, 4.2.1).
#pragma once

#include <array>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "core/point_set.h"
#include "dim2/surface.h"

namespace cdf {

struct PolyFile {
  std::vector<Vec<2>> vertices;                        ///< renumbered from 0 in file order
  std::vector<std::array<std::uint32_t, 2>> segments;  ///< vertex indices; the domain lies left
  std::vector<Vec<2>> holes;                           ///< one point inside each hole
};

/// Reads the .poly format: `#` comments; a header `N 2 ATTRIBUTES MARKERS`, N vertex lines
/// `i x y [attributes] [marker]`; `M MARKERS`, M segment lines `j a b [marker]`; `H`, H hole
/// lines `k x y`; anything after (regional attributes) is ignored. Vertex numbers may start at
/// 0 or 1, as in Triangle.
/// @param name the file name for error messages
/// @throw InputError naming the file and line: a missing or unparsable count or number, a
///        dimension other than 2, a vertex list in a separate .node file (N = 0), a vertex out
///        of order, a segment to a missing vertex or of zero length, NaN or infinity
PolyFile read_poly(std::istream& in, const std::string& name);
/// @throw InputError also when the file cannot be opened
PolyFile read_poly_file(const std::string& path);

/// Writes the .poly format read_poly reads: vertices and segments numbered from 1, no
/// attributes or markers, reals with 17 significant digits so they read back exactly.
void write_poly(const PolyFile& poly, std::ostream& out);

/// Surface points from the segments (thesis 4.1.1): `per_segment` points evenly along each
/// segment, from its start and leaving out its end (so one point per segment gives the
/// segments' starting vertices); every point's object is the connected boundary curve it
/// belongs to.
/// @pre per_segment >= 1
PointSet<2> sample_segments(const PolyFile& poly, int per_segment);

/// The sampled segments as a surface: sample_segments's points, linked in order along each
/// segment, and each segment's last sample to the sample at its end vertex (the first sample of
/// the segments that start there), so the links follow the boundary curves (thesis 5.1.5).
Surface poly_surface(const PolyFile& poly, int per_segment);

}  // namespace cdf
