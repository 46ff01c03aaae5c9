// Writing results as text, single thread, into a stream that only counts the bytes: the 17
// significant digits of a real (the writers' format, reading back exactly), and the leaves CSV
// and VTU of voronoi fields of 10k uniform random sites (2D: 241k leaves, 3D: 262k).
// Counters: ns_per_real or ns_per_leaf, and the bytes written per second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <ostream>
#include <random>
#include <streambuf>
#include <vector>

#include "core/leaves_io.h"
#include "core/random_points.h"
#include "core/refine.h"
#include "core/text_fields.h"

namespace cdf {
namespace {

/// Discards what is written and counts it.
class CountingBuffer : public std::streambuf {
 public:
  std::size_t bytes = 0;

 protected:
  std::streamsize xsputn(const char*, std::streamsize n) override {
    bytes += static_cast<std::size_t>(n);
    return n;
  }
  int_type overflow(int_type c) override {
    ++bytes;
    return traits_type::not_eof(c);
  }
};

void BM_RealText(benchmark::State& state) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> coordinate(-1, 1000);
  std::vector<double> reals(100000);
  for (double& v : reals) v = coordinate(rng);
  std::size_t chars = 0;
  for (auto _ : state) {
    for (const double v : reals) chars += real_text(v).view().size();
    benchmark::DoNotOptimize(chars);
  }
  state.counters["ns_per_real"] = benchmark::Counter(
      double(reals.size()) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetBytesProcessed(static_cast<std::int64_t>(chars));
}

template <int D>
Field<D> voronoi_field(const PointSet<D>& sites) {
  RefineOptions o;
  o.min_leaf = std::pow(double(sites.size()), -1.0 / D) / (D == 2 ? 4 : 2);
  return refine_root_down(sites, {Vec<D>::Constant(-0.05), 1.1}, o, SeveralLocations<D>(sites));
}

enum class Format { csv, vtu };

template <int D, Format F>
void BM_WriteLeaves(benchmark::State& state) {
  const PointSet<D> sites = uniform_points<D>(10000, 42);
  const Field<D> field = voronoi_field(sites);
  std::size_t bytes = 0;
  for (auto _ : state) {
    CountingBuffer buffer;
    std::ostream out(&buffer);
    if constexpr (F == Format::vtu)
      write_leaves_vtu(field, out);
    else
      write_leaves_csv(field, out);
    bytes += buffer.bytes;
  }
  state.counters["ns_per_leaf"] = benchmark::Counter(
      double(field.tree().leaf_count()) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}

BENCHMARK(BM_RealText)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteLeaves<2, Format::csv>)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteLeaves<2, Format::vtu>)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteLeaves<3, Format::csv>)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteLeaves<3, Format::vtu>)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cdf

BENCHMARK_MAIN();
