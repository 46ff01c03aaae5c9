/// @file
/// Distance levels: the offsets from the surface that the field is refined about.
#pragma once

#include <string>
#include <vector>

namespace cdf {

/// Parses a levels SPEC: `D1,D2,...` (distances, not squared, increasing) or
/// `geom:FIRST,GROWTH,COUNT` (COUNT offsets with d1 = FIRST, d(k+1) = d(k) + FIRST * GROWTH^k).
/// The surface, distance 0, is always level 0: it is prepended when not listed.
/// @throw InputError for a malformed spec, a negative or non-finite level, levels that are not
///        increasing, or a geometric spec with FIRST <= 0, GROWTH <= 0 or COUNT outside 1..100000
std::vector<double> parse_levels(const std::string& spec);

/// The levels of a job given in code: the surface prepended when missing, then checked.
/// @throw InputError for a negative or non-finite level, or levels that are not increasing
std::vector<double> with_surface_level(std::vector<double> levels);

}  // namespace cdf
