/// Each thesis surface case end to end in one process (thesis Chapter 5 reports 12-22 s per
/// case), with the seconds of every phase as counters averaged over the iterations.
#include <benchmark/benchmark.h>
#include <malloc.h>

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

// Each iteration frees what the last one allocated. glibc's mmap threshold moves with the sizes
// freed, so whether a case's arrays come back from the heap or as fresh pages to fault in (6 us
// each here; 10 ms of the NACA0012 case's polygons when it ran alone) depended on the cases run
// before it. Fixed thresholds keep freed memory in the heap for every case alike.
int main(int argc, char** argv) {
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
