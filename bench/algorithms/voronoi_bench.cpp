/// Voronoi-dual meshing against the two standard Delaunay codes, in one run: Boost.Polygon's
/// construct_voronoi (sweepline, exact for integer input) and, where CGAL is installed, its
/// Delaunay_triangulation_2 (incremental, exact predicates). Uniform and graded sites, 1k to 1M.
#include <benchmark/benchmark.h>

#include <map>

#include "algorithms/voronoi_mesh.h"
#include "dim2/generators.h"
#include "tests/dim2/boost_delaunay.h"

#ifdef CDF_HAVE_CGAL
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#endif

namespace {

const std::vector<cdf::Vec<2>>& sites(const std::string& kind, int n) {
  static std::map<std::pair<std::string, int>, std::vector<cdf::Vec<2>>> cache;
  auto it = cache.find({kind, n});
  if (it == cache.end())
    it = cache.emplace(std::pair{kind, n}, cdf::delaunay_sites(kind, n, 1)).first;
  return it->second;
}

void cdf_voronoi(benchmark::State& state, const std::string& kind) {
  const auto& s = sites(kind, int(state.range(0)));
  std::vector<std::array<std::uint32_t, 2>> edges;
  std::size_t leaves = 0, bytes = 0, triangulated = 0;
  for (auto _ : state) {
    const cdf::VoronoiMesh mesh = cdf::mesh_voronoi(s, {});
    leaves = mesh.tree.leaf_count();
    bytes = mesh.tree.bytes();
    triangulated = mesh.counts.triangulated_leaves;
    edges = mesh.edges;
  }
  state.counters["sites"] = double(s.size());
  state.counters["edges"] = double(edges.size());
  state.counters["leaves"] = double(leaves);
  state.counters["tree_MB"] = double(bytes) / 1e6;
  state.counters["triangulated_leaves"] = double(triangulated);
  // The same edges as the oracle (checked up to 100k sites; 1M would take the oracle minutes).
  if (s.size() <= 100000) {
    const auto oracle = cdf::test::boost_delaunay_edges(s);
    state.counters["same_as_boost"] =
        oracle.optional.empty() &&
        std::equal(edges.begin(), edges.end(), oracle.voronoi.begin(), oracle.voronoi.end());
  }
}

void boost_voronoi(benchmark::State& state, const std::string& kind) {
  const auto& s = sites(kind, int(state.range(0)));
  std::vector<boost::polygon::point_data<int>> points;
  points.reserve(s.size());
  for (const auto& p : s) points.emplace_back(int(p.x()), int(p.y()));
  std::size_t edges = 0;
  for (auto _ : state) {
    boost::polygon::voronoi_diagram<double> vd;
    boost::polygon::construct_voronoi(points.begin(), points.end(), &vd);
    edges = vd.num_edges() / 2;
  }
  state.counters["sites"] = double(s.size());
  state.counters["edges"] = double(edges);
}

#ifdef CDF_HAVE_CGAL
void cgal_delaunay(benchmark::State& state, const std::string& kind) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  const auto& s = sites(kind, int(state.range(0)));
  std::vector<Kernel::Point_2> points;
  points.reserve(s.size());
  for (const auto& p : s) points.emplace_back(p.x(), p.y());
  std::size_t edges = 0;
  for (auto _ : state) {
    CGAL::Delaunay_triangulation_2<Kernel> dt(points.begin(), points.end());
    edges = dt.number_of_vertices() > 0
                ? std::size_t(std::distance(dt.finite_edges_begin(), dt.finite_edges_end()))
                : 0;
  }
  state.counters["sites"] = double(s.size());
  state.counters["edges"] = double(edges);
}
#endif

const bool registered = [] {
  for (const std::string kind : {"uniform", "graded"}) {
    auto add = [&](const std::string& code, auto fn) {
      std::string name = "BM_Voronoi/";
      name.append(code).append("/").append(kind);
      benchmark::RegisterBenchmark(name.c_str(), fn, kind)
          ->RangeMultiplier(10)
          ->Range(1000, 1000000)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    };
    add("cdfmesh", cdf_voronoi);
    add("boost", boost_voronoi);
#ifdef CDF_HAVE_CGAL
    add("cgal", cgal_delaunay);
#endif
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
