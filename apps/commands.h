/// @file
/// The subcommands of `cdfmesh`. Each takes its arguments after the subcommand name, returns
/// the exit status, and throws InputError or LimitError for bad input.
#pragma once

#include <string>
#include <vector>

namespace cdf::app {

int run_field(const std::vector<std::string>& args);
int run_query(const std::vector<std::string>& args);
int run_surface(const std::vector<std::string>& args);
int run_voronoi(const std::vector<std::string>& args);
int run_case(const std::vector<std::string>& args);

}  // namespace cdf::app
