// 3D point generation (thesis 6.1), single thread: the field refined about one offset level at
// four finest leaves from the surface, and the offset surfaces' nodes, for 10k to 1M points on
// a sphere and a torus of diameter 1 at finest leaf D/256 and D/512 (subsamples 2). One
// iteration each: the largest take minutes. Counters: leaves, nodes, the seconds of the
// refinement and of everything after it (neighbours, nodes, joins, wall distances), ns per leaf
// of the refinement, and the field's bytes per leaf (nodes and candidate lists).
#include <benchmark/benchmark.h>

#include "core/errors.h"
#include "dim3/generators.h"
#include "dim3/offset_surfaces.h"

namespace cdf {
namespace {

PointSet<3> shape(bool torus, int n) {
  // Both of diameter 1 about the centre of the unit cube.
  if (torus) return torus_points(Vec<3>::Constant(0.5), 0.35, 0.15, n);
  return sphere_points(Vec<3>::Constant(0.5), 0.5, n);
}

void BM_OffsetSurfaces(benchmark::State& state, bool torus) {
  const PointSet<3> points = shape(torus, int(state.range(0)));
  const double h = 1.0 / double(state.range(1));
  OffsetSurfaceJob job;
  job.levels = {4 * h};
  job.min_leaf = h;
  job.subsamples = 2;
  job.root = Cube<3>{Vec<3>::Constant(-0.05), 1.1};
  for (auto _ : state) {
    try {
      const OffsetSurfaces s = offset_surfaces(points, job);
      const double leaves = double(s.field.tree().leaf_count());
      state.counters["points"] = double(points.size());
      state.counters["leaves"] = leaves;
      state.counters["nodes"] = double(s.nodes.size());
      state.counters["refine_s"] = s.seconds[0].second;
      double after = 0;
      for (std::size_t k = 1; k < s.seconds.size(); ++k) after += s.seconds[k].second;
      state.counters["nodes_s"] = after;
      state.counters["ns_per_leaf"] = s.seconds[0].second * 1e9 / leaves;
      state.counters["bytes_per_leaf"] = double(s.field.bytes()) / leaves;
    } catch (const LimitError& e) {
      state.SkipWithError(e.what());
      break;
    }
  }
}

void sizes(benchmark::internal::Benchmark* b) {
  b->Args({10000, 256})->Args({100000, 256})->Args({1000000, 256});
  b->Args({10000, 512})->Args({100000, 512})->Args({1000000, 512});
  b->Iterations(1)->Unit(benchmark::kSecond);
}

BENCHMARK_CAPTURE(BM_OffsetSurfaces, sphere, false)->Apply(sizes);
BENCHMARK_CAPTURE(BM_OffsetSurfaces, torus, true)->Apply(sizes);

}  // namespace
}  // namespace cdf

BENCHMARK_MAIN();
