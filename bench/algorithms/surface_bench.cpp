/// Each thesis surface case end to end in one process (thesis Chapter 5 reports 12-22 s per
/// case), with the seconds of every phase as counters averaged over the iterations; two hostile
/// images, thousands of components nested in one another, whose planar repair was once
/// quadratic; and one level far from a small surface, whose long fans of correspondences once
/// took minutes in the crossing test.
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <map>
#include <random>

#include "algorithms/cases.h"
#include "dim2/generators.h"
#include "dim2/image_surface.h"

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

/// A thick checkerboard (every black pixel its own component) or random pixels.
cdf::GrayImage hostile_image(bool checkerboard, int side) {
  cdf::GrayImage image;
  image.width = image.height = side;
  std::minstd_rand rng(1);
  for (int row = 0; row < side; ++row)
    for (int column = 0; column < side; ++column)
      image.gray.push_back((checkerboard ? (row + column) % 2 : (rng() >> 16) & 1) ? 255 : 0);
  return image;
}

void hostile_image_case(benchmark::State& state, bool checkerboard) {
  const auto side = static_cast<int>(state.range(0));
  const cdf::Surface surface = cdf::image_surface(
      hostile_image(checkerboard, side), {127, checkerboard}, checkerboard ? "board" : "noise");
  cdf::SurfaceJob job;
  job.levels = checkerboard ? std::vector<double>{1, 2, 3} : std::vector<double>{1, 2, 4};
  job.min_leaf = 0.5;
  std::size_t islands = 0;
  double polygons_seconds = 0;
  for (auto _ : state) {
    const cdf::SurfaceMesh r = cdf::mesh_surface(surface, job);
    for (const auto& [phase, seconds] : r.seconds)
      if (phase == "polygons") polygons_seconds += seconds;
    islands = r.mesh.repairs.island;
    benchmark::DoNotOptimize(r.mesh.polygon_nodes.data());
  }
  state.counters["polygons_ms"] = benchmark::Counter(1e3 * polygons_seconds / state.iterations());
  state.counters["islands_removed"] = double(islands);
}

/// 200 points on a circle of radius 1 and one level state.range(0) away, leaf .01.
void far_level_case(benchmark::State& state) {
  cdf::SurfaceJob job;
  job.levels = {0, double(state.range(0))};
  job.min_leaf = 0.01;
  const cdf::Surface surface{cdf::circle_points(cdf::Vec<2>(0, 0), 1, 200), {}};
  double polygons_seconds = 0;
  std::size_t nodes = 0;
  for (auto _ : state) {
    const cdf::SurfaceMesh r = cdf::mesh_surface(surface, job);
    for (const auto& [phase, seconds] : r.seconds)
      if (phase == "polygons") polygons_seconds += seconds;
    nodes = r.mesh.nodes.size();
    benchmark::DoNotOptimize(r.mesh.polygon_nodes.data());
  }
  state.counters["polygons_ms"] = benchmark::Counter(1e3 * polygons_seconds / state.iterations());
  state.counters["nodes"] = double(nodes);
}

const bool registered = [] {
  benchmark::RegisterBenchmark("BM_FarLevel", far_level_case)
      ->Arg(10)
      ->Arg(100)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("BM_HostileImage/checkerboard-thick", hostile_image_case, true)
      ->Arg(64)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("BM_HostileImage/noise", hostile_image_case, false)
      ->Arg(128)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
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
