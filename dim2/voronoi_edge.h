/// @file
/// The exact test behind the Voronoi-dual meshing (thesis 4.2, step 6c, made exact): whether two
/// sites share a Voronoi edge of positive length in a given part of the plane, decided over a
/// short list of other sites that holds every site nearest somewhere in that part.
#pragma once

#include <cstddef>
#include <span>

#include "core/box.h"
#include "core/types.h"

namespace cdf {

/// The most sites `others` may hold besides p and q: the test is quadratic in their number, and
/// longer lists are first cut to a triangulation's two apexes (see delaunay.h).
inline constexpr std::size_t max_voronoi_others = 30;

/// Whether some point x of the region (the closed `box`, or the open outside of it) is strictly
/// nearer to p and q than to every site of `others`, and as near to p as to q. Such an x lies on
/// a Voronoi edge of positive length between p and q of the diagram of {p, q} + others, and of
/// every larger site set whose sites nearest somewhere in the region are all in `others` + {p, q}.
///
/// All sites of `others` must differ from p and q in position; entries equal to p or q (by index)
/// are skipped; at most max_voronoi_others others remain. Exact: the few decisions double precision
/// cannot certify are redone in integers.
bool voronoi_edge_meets(std::span<const Vec<2>> sites, PointId p, PointId q,
                        std::span<const PointId> others, const Box<2>& box, Region region);

}  // namespace cdf
