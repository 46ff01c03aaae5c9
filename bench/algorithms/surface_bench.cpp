/// Each thesis surface case end to end in one process (thesis Chapter 5 reports 12-22 s per
/// case), with the seconds of every phase as counters averaged over the iterations.
#include <benchmark/benchmark.h>

#include <map>

#include "algorithms/cases.h"

namespace {

void surface_case(benchmark::State& state, const std::string& name) {
  const cdf::SurfaceCase c = cdf::surface_case(name);
  std::map<std::string, double> phases;
  std::size_t nodes = 0, polygons = 0;
  for (auto _ : state) {
    const cdf::SurfaceMesh r = cdf::mesh_surface(c.surface, c.job);
    for (const auto& [phase, seconds] : r.seconds) phases[phase] += seconds;
    nodes = r.mesh.nodes.size();
    polygons = r.mesh.polygon_count();
    benchmark::DoNotOptimize(r.mesh.polygon_nodes.data());
  }
  for (const auto& [phase, seconds] : phases)
    state.counters[phase + "_ms"] = benchmark::Counter(1e3 * seconds / state.iterations());
  state.counters["surface_points"] = double(c.surface.points.size());
  state.counters["nodes"] = double(nodes);
  state.counters["polygons"] = double(polygons);
}

const bool registered = [] {
  for (const auto& [name, description] : cdf::list_surface_cases())
    benchmark::RegisterBenchmark(("BM_SurfaceCase/" + name).c_str(), surface_case, name)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
