// Root-down builds, single thread: voronoi fields of 1k to 1M uniform random sites in the unit
// square or cube (leaf a quarter of the mean spacing in 2D, half in 3D), and levels fields of 1k
// to 1M points on a circle or sphere of radius 1 (leaf the spacing s in 2D, 2s in 3D; levels 5s,
// 10s, 20s, so that the lists, which grow as sqrt(level / leaf), keep their length); and
// surface-out against root-down on the same voronoi tree.
// Counters: ns_per_leaf, leaves_per_s, node_bytes_per_leaf (every node, internal ones
// included, divided by the leaves) and candidates_per_leaf (4 bytes each).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "core/random_points.h"
#include "core/refine.h"
#include "core/surface_out.h"
#include "dim2/generators.h"
#include "dim3/generators.h"

namespace cdf {
namespace {

template <int D>
PointSet<D> surface(int n) {
  if constexpr (D == 2)
    return circle_points(Vec<2>(0, 0), 1, n);
  else
    return sphere_points(Vec<3>(0, 0, 0), 1, n);
}

/// Mean spacing of n points on the unit circle or sphere.
template <int D>
double surface_spacing(int n) {
  return D == 2 ? 2 * std::numbers::pi / n : std::sqrt(4 * std::numbers::pi / n);
}

enum class Kind { voronoi, levels };

template <int D>
PointSet<D> input(Kind kind, int n) {
  return kind == Kind::voronoi ? uniform_points<D>(n, 42) : surface<D>(n);
}

template <int D>
Field<D> build(const PointSet<D>& pts, Kind kind, int n, int subsamples) {
  RefineOptions o;
  o.subsamples = subsamples;
  if (kind == Kind::voronoi) {
    o.min_leaf = std::pow(double(n), -1.0 / D) / (D == 2 ? 4 : 2);
    return refine_root_down(pts, {Vec<D>::Constant(-0.05), 1.1}, o, SeveralLocations<D>(pts));
  }
  const double s = surface_spacing<D>(n);
  o.min_leaf = s * (D == 2 ? 1 : 2);
  const std::vector<double> levels{0, 5 * s, 10 * s, 20 * s};
  return refine_root_down(pts, {Vec<D>::Constant(-1.5), 3.0}, o, CrossesLevel(levels));
}

template <int D>
void report(benchmark::State& state, const Field<D>& f) {
  const double leaves = double(f.tree().leaf_count());
  const double cands = double(f.candidate_count());
  state.counters["leaves"] = leaves;
  state.counters["leaves_per_s"] =
      benchmark::Counter(leaves, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["ns_per_leaf"] = benchmark::Counter(
      leaves * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["node_bytes_per_leaf"] = (double(f.bytes()) - 4 * cands) / leaves;
  state.counters["candidates_per_leaf"] = cands / leaves;
}

template <int D, Kind K>
void BM_RootDown(benchmark::State& state) {
  const int n = int(state.range(0));
  const PointSet<D> pts = input<D>(K, n);
  for (auto _ : state) {
    try {
      Field<D> f = build(pts, K, n, int(state.range(1)));
      benchmark::DoNotOptimize(f.candidate_count());
      state.PauseTiming();
      report(state, f);
      state.ResumeTiming();
    } catch (const LimitError& e) {
      state.SkipWithError(e.what());
      break;
    }
  }
}

template <int D>
void BM_SurfaceOut(benchmark::State& state) {
  const int n = int(state.range(0));
  const PointSet<D> pts = input<D>(Kind::voronoi, n);
  const Field<D> down = build(pts, Kind::voronoi, n, 2);
  for (auto _ : state) {
    Field<D> f = compute_surface_out(pts, Tree<D>(down.tree()), down.subsamples());
    benchmark::DoNotOptimize(f.candidate_count());
  }
  report(state, down);
}

/// Point counts, and subsamples 1 (the loose bound) and 2.
void sizes(benchmark::internal::Benchmark* b) {
  b->ArgsProduct({{1000, 10000, 100000, 1000000}, {1, 2}})->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_RootDown<2, Kind::voronoi>)->Apply(sizes);
BENCHMARK(BM_RootDown<2, Kind::levels>)->Apply(sizes);
BENCHMARK(BM_RootDown<3, Kind::voronoi>)->Apply(sizes);
BENCHMARK(BM_RootDown<3, Kind::levels>)->Apply(sizes);
// Surface-out is the thesis's reference method; it is timed on the root-down tree.
BENCHMARK(BM_SurfaceOut<2>)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SurfaceOut<3>)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cdf

BENCHMARK_MAIN();
