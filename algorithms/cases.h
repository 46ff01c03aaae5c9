/// @file
/// The registry of named cases (`cdfmesh case NAME`): built-in inputs with the thesis's
/// parameters, so that a figure can be reproduced by name.
#pragma once

#include <string>
#include <vector>

#include "algorithms/field_job.h"
#include "core/point_set.h"

namespace cdf {

/// A 2D field case: points, the job, and where in the thesis it comes from.
struct FieldCase {
  std::string name;
  std::string description;
  PointSet<2> points;
  FieldJob<2> job;
};

/// Names and one-line descriptions of every case, in listing order.
std::vector<std::pair<std::string, std::string>> list_cases();

/// @throw InputError naming the unknown case
FieldCase field_case(const std::string& name);

}  // namespace cdf
