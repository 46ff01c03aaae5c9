/// @file
/// `cdfmesh`: parse, call the algorithms, write. Exit 0 on success, 2 with one line on stderr for
/// bad input or an exceeded limit, 1 for an internal error.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "apps/heap.h"
#include "core/errors.h"
#include "core/text_fields.h"

#ifndef CDFMESH_VERSION
#define CDFMESH_VERSION "unknown"
#endif

namespace {

constexpr const char* help =
    "cdfmesh " CDFMESH_VERSION
    " - meshing with an adaptive correspondence distance field\n\n"
    "usage: cdfmesh COMMAND [options]    (cdfmesh COMMAND --help for its options)\n\n"
    "commands:\n"
    "  field    build the field of a point set and write its leaves (CSV, VTU, SVG)\n"
    "  query    exact nearest squared distance and closest points at a position\n"
    "  surface  surface-oriented meshing of points, segments or an image (thesis 4.1)\n"
    "  voronoi  exact Delaunay edges of sites by the Voronoi-dual search (thesis 4.2)\n"
    "  case     run a built-in case by name (case --list)\n";

}  // namespace

int main(int argc, char** argv) {
  cdf::app::keep_heap_warm();
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    std::fputs(help, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  if (!std::strcmp(argv[1], "--version")) {
    std::puts("cdfmesh " CDFMESH_VERSION);
    return 0;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  try {
    if (command == "field") return cdf::app::run_field(args);
    if (command == "query") return cdf::app::run_query(args);
    if (command == "surface") return cdf::app::run_surface(args);
    if (command == "voronoi") return cdf::app::run_voronoi(args);
    if (command == "case") return cdf::app::run_case(args);
    std::fprintf(stderr, "cdfmesh: unknown command %s (cdfmesh --help lists them)\n",
                 cdf::quote_input(command).c_str());
    return 2;
  } catch (const cdf::InputError& e) {
    std::fprintf(stderr, "cdfmesh %s: %s\n", command.c_str(), e.what());
    return 2;
  } catch (const cdf::LimitError& e) {
    std::fprintf(stderr, "cdfmesh %s: %s\n", command.c_str(), e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "cdfmesh %s: out of memory\n", command.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cdfmesh %s: internal error: %s\n", command.c_str(), e.what());
    return 1;
  }
}
