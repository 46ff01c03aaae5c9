#include "algorithms/case_registry.h"
#include "algorithms/cases.h"
#include "dim3/generators.h"

namespace cdf {
namespace {

/// Three offsets from `first`, each 2.5 times the one before.
OffsetSurfaceJob job(double first, double min_leaf) {
  OffsetSurfaceJob j;
  j.levels = {first, first * 2.5, first * 2.5 * 2.5};
  j.min_leaf = min_leaf;
  j.subsamples = 3;
  return j;
}

OffsetCase sphere_offsets() {
  return {"sphere-offsets",
          "3D (thesis 6.1): offset surfaces of 20,000 points on a unit sphere, levels .08, .2, .5, "
          "leaf 1/32",
          sphere_points(Vec<3>::Zero(), 1, 20000), job(0.08, 1.0 / 32), std::nullopt};
}

OffsetCase torus_offsets() {
  return {"torus-offsets",
          "3D (thesis 6.1): offset surfaces of a torus (radii 1 and .35, 20,000 points), levels "
          ".08, .2, .5, leaf 1/32",
          torus_points(Vec<3>::Zero(), 1, 0.35, 20000), job(0.08, 1.0 / 32), std::nullopt};
}

OffsetCase wing_offsets() {
  // A NACA0012 wing of unit chord and span 2, sampled at 1/50 of the chord.
  TriangleMesh wing = naca_wing_mesh(0.12, 2, 100);
  PointSet<3> points = sample_surface(wing, 0.02);
  return {"wing-offsets",
          "3D (thesis 6.1): offset surfaces of a NACA0012 wing of span 2 sampled at .02 of the "
          "chord, levels .02, .05, .125, leaf 1/64",
          std::move(points), job(0.02, 1.0 / 64), std::move(wing)};
}

constexpr CaseEntry<OffsetCase> offset_entries[] = {
    {"sphere-offsets", sphere_offsets},
    {"torus-offsets", torus_offsets},
    {"wing-offsets", wing_offsets},
};

}  // namespace

bool is_offset_case(const std::string& name) {
  return has_case<OffsetCase>(offset_entries, name);
}

std::vector<std::pair<std::string, std::string>> list_offset_cases() {
  return describe_cases<OffsetCase>(offset_entries);
}

OffsetCase offset_case(const std::string& name) {
  return make_case<OffsetCase>(offset_entries, name);
}

}  // namespace cdf
