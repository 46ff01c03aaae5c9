#include "algorithms/cases.h"

#include <functional>

#include "core/errors.h"
#include "core/random_points.h"
#include "core/text_fields.h"
#include "dim2/generators.h"

namespace cdf {
namespace {

struct Entry {
  const char* name;
  std::function<FieldCase()> make;
};

FieldCase circle_levels() {
  FieldCase c{"field-circle",
              "thesis Fig. 3.5 / 4.3 input: 50 points on a circle of radius 1 at (4,4), refined "
              "about levels 0, .7, 2, 5 to leaf .2",
              circle_points(Vec<2>(4, 4), 1, 50),
              {}};
  c.job.refinement = Refinement::levels;
  c.job.levels = {0, 0.7, 2, 5};
  c.job.options.min_leaf = 0.2;
  c.job.options.subsamples = 5;
  return c;
}

FieldCase eight_points_voronoi() {
  FieldCase c{"field-voronoi",
              "thesis Fig. 3.6: eight points in the unit square, every cell with several "
              "candidates refined to leaf .01",
              uniform_points<2>(8, 8),
              {}};
  c.job.refinement = Refinement::voronoi;
  c.job.root = Cube<2>{Vec<2>(0, 0), 1};
  c.job.options.min_leaf = 0.01;
  c.job.options.subsamples = 2;
  return c;
}

const std::vector<Entry>& registry() {
  static const std::vector<Entry> entries = {
      {"field-circle", circle_levels},
      {"field-voronoi", eight_points_voronoi},
  };
  return entries;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> list_cases() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const Entry& e : registry()) out.emplace_back(e.name, e.make().description);
  for (auto& entry : list_surface_cases()) out.push_back(std::move(entry));
  for (auto& entry : list_voronoi_cases()) out.push_back(std::move(entry));
  for (auto& entry : list_offset_cases()) out.push_back(std::move(entry));
  return out;
}

FieldCase field_case(const std::string& name) {
  for (const Entry& e : registry())
    if (name == e.name) return e.make();
  throw InputError("case: no case named " + quote_input(name) +
                   " (cdfmesh case --list shows them)");
}

}  // namespace cdf
