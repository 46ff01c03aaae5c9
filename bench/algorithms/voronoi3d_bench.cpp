/// 3D Voronoi-dual edges (thesis 6.2), from the octree and by incremental insertion, against
/// CGAL's Delaunay_triangulation_3 (incremental, exact predicates, spatial sort), in one run:
/// uniform and clustered sites in the unit cube, 1k to 1M, and points on one sphere (every
/// in-sphere test nearly degenerate), 1k and 10k. Where CGAL is not installed only cdfmesh runs.
#include <benchmark/benchmark.h>

#include <map>
#include <random>

#include "algorithms/voronoi_edges_3d.h"
#include "dim3/generators.h"

#ifdef CDF_HAVE_CGAL
#include "tests/dim3/cgal_delaunay.h"
#endif

namespace {

const std::vector<cdf::Vec<3>>& sites(const std::string& kind, int n) {
  static std::map<std::pair<std::string, int>, std::vector<cdf::Vec<3>>> cache;
  auto it = cache.find({kind, n});
  if (it != cache.end()) return it->second;
  std::vector<cdf::Vec<3>> s;
  if (kind == "sphere") {
    const cdf::PointSet<3> p = cdf::sphere_points(cdf::Vec<3>::Constant(0.5), 0.4, n);
    s.assign(p.coords().begin(), p.coords().end());
  } else if (kind == "clustered") {
    // Gaussian clusters of 1/100 of the cube about 20 random centres.
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> u(0.1, 0.9);
    std::normal_distribution<double> g(0, 0.01);
    std::vector<cdf::Vec<3>> centres(20);
    for (auto& c : centres) c = cdf::Vec<3>(u(rng), u(rng), u(rng));
    for (int k = 0; k < n; ++k) s.push_back(centres[k % 20] + cdf::Vec<3>(g(rng), g(rng), g(rng)));
  } else {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(0, 1);
    for (int k = 0; k < n; ++k) s.emplace_back(u(rng), u(rng), u(rng));
  }
  return cache.emplace(std::pair{kind, n}, std::move(s)).first->second;
}

void cdf_voronoi(benchmark::State& state, const std::string& kind, cdf::Voronoi3dMethod method) {
  const auto& s = sites(kind, int(state.range(0)));
  cdf::VoronoiJob3d job;
  job.method = method;
  cdf::VoronoiEdges3d mesh;
  for (auto _ : state) mesh = cdf::voronoi_edges_3d(s, job);
  const auto& edges = mesh.edges;
  state.counters["sites"] = double(s.size());
  state.counters["edges"] = double(edges.size());
  state.counters["leaves"] = double(mesh.leaves);
#ifdef CDF_HAVE_CGAL
  // The same edges as the oracle (up to 100k sites; beyond, the check doubles the run).
  if (s.size() <= 100000)
    state.counters["same_as_cgal"] = edges == cdf::test::cgal_delaunay_edges(s);
#endif
}

#ifdef CDF_HAVE_CGAL
void cgal_delaunay(benchmark::State& state, const std::string& kind) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  const auto& s = sites(kind, int(state.range(0)));
  std::vector<Kernel::Point_3> points;
  points.reserve(s.size());
  for (const auto& p : s) points.emplace_back(p[0], p[1], p[2]);
  std::size_t edges = 0;
  for (auto _ : state) {
    const CGAL::Delaunay_triangulation_3<Kernel> dt(points.begin(), points.end());
    edges = dt.number_of_finite_edges();
  }
  state.counters["sites"] = double(s.size());
  state.counters["edges"] = double(edges);
}
#endif

const bool registered = [] {
  for (const std::string kind : {"uniform", "clustered", "sphere"}) {
    auto add = [&](const std::string& code, auto fn, auto... method) {
      std::string name = "BM_Voronoi3d/";
      name.append(code).append("/").append(kind);
      benchmark::RegisterBenchmark(name.c_str(), fn, kind, method...)
          ->RangeMultiplier(10)
          ->Range(1000, kind == "sphere" ? 10000 : 1000000)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    };
    add("octree", cdf_voronoi, cdf::Voronoi3dMethod::octree);
    add("incremental", cdf_voronoi, cdf::Voronoi3dMethod::incremental);
#ifdef CDF_HAVE_CGAL
    add("cgal", cgal_delaunay);
#endif
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
