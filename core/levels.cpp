#include "core/levels.h"

#include <cmath>

#include "core/errors.h"
#include "core/text_fields.h"

namespace cdf {

std::vector<double> parse_levels(const std::string& spec) {
  std::vector<double> levels;
  if (spec.rfind("geom:", 0) == 0) {
    const auto v = parse_real_list(std::string_view(spec).substr(5), "--levels");
    if (v.size() != 3) throw InputError("--levels: geom: takes FIRST,GROWTH,COUNT");
    const double first = v[0], growth = v[1];
    if (!(first > 0) || !(growth > 0))
      throw InputError("--levels: geom: FIRST and GROWTH must be positive");
    if (v[2] != std::floor(v[2]) || v[2] < 1 || v[2] > 100000)
      throw InputError("--levels: geom: COUNT must be a whole number from 1 to 100000");
    double d = first, step = first;
    for (int k = 0; k < int(v[2]); ++k) {
      levels.push_back(d);
      step *= growth;
      d += step;
    }
    if (!std::isfinite(levels.back())) throw InputError("--levels: geom: the levels overflow");
  } else {
    levels = parse_real_list(spec, "--levels");
  }
  for (std::size_t k = 0; k < levels.size(); ++k) {
    // The values, not their positions: "level 1" would read as the distance 1.
    const std::string value = format_real(levels[k], 6);
    if (levels[k] < 0) throw InputError("--levels: " + value + " is negative");
    if (k > 0 && !(levels[k] > levels[k - 1]))
      throw InputError("--levels: must be increasing, and " + value + " follows " +
                       format_real(levels[k - 1], 6));
  }
  if (levels.front() != 0) levels.insert(levels.begin(), 0.0);
  return levels;
}

std::vector<double> with_surface_level(std::vector<double> levels) {
  if (levels.empty() || levels.front() != 0) levels.insert(levels.begin(), 0.0);
  for (std::size_t k = 0; k < levels.size(); ++k) {
    if (!std::isfinite(levels[k]) || levels[k] < 0)
      throw InputError("levels: level " + std::to_string(k) + " is negative or not finite");
    if (k > 0 && levels[k] <= levels[k - 1])
      throw InputError("levels: level " + std::to_string(k) + " is not above the one before");
  }
  return levels;
}

}  // namespace cdf
