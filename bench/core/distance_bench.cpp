// The unsigned distance to a point set in a band of half-width w, at the same finest resolution
// h, answered by (a) a dense grid stamped exactly over the band, (b) a dense exact EDT of the
// points' occupancy grid, (c) OpenVDB's sparse narrow band on 1 and 2 threads (2D as a one-voxel
// slab), (d) the CDF refined to the band at leaf h, and (e) the CDF refined in the band until no
// leaf has more than 8 candidates, with no h at all, and (e') the same with narrowed lists. Each
// row: build time, bytes, cells, and the error at 10,000 random positions in the band against an
// independent bucket-grid search (max and RMS, in units of h; grids interpolate between cell
// centres), and the time per query.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <random>
#include <string>

#include "algorithms/cases.h"
#include "bench/baselines/bucket_grid.h"
#include "bench/baselines/dense_grid.h"
#include "bench/baselines/openvdb_band.h"
#include "core/query.h"
#include "core/refine.h"
#include "dim2/generators.h"
#include "dim3/generators.h"

namespace cdf::bench {
namespace {

/// Positions within the band: a random point moved by a random offset of length below w.
template <int D>
std::vector<Vec<D>> band_queries(const PointSet<D>& pts, double w, int count) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, pts.size() - 1);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec<D>> out;
  while (int(out.size()) < count) {
    Vec<D> dir;
    for (int i = 0; i < D; ++i) dir[i] = g(rng);
    const Vec<D> x = pts[PointId(pick(rng))] + w * u(rng) * dir.normalized();
    if ((x.array() > 0).all() && (x.array() < 1).all()) out.push_back(x);
  }
  return out;
}

struct Accuracy {
  double max_err_h = 0, rms_err_h = 0, query_ns = 0;
};

/// Errors of `answer` (a distance) against the exact distance, in units of h.
template <int D, class Answer>
Accuracy measure(const std::vector<Vec<D>>& xs, const std::vector<double>& exact, double h,
                 Answer&& answer) {
  Accuracy a;
  std::vector<double> got(xs.size());
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < xs.size(); ++k) got[k] = answer(xs[k]);
  const auto t1 = std::chrono::steady_clock::now();
  a.query_ns = std::chrono::duration<double, std::nano>(t1 - t0).count() / double(xs.size());
  double sum = 0;
  for (std::size_t k = 0; k < xs.size(); ++k) {
    const double e = std::abs(got[k] - exact[k]) / h;
    a.max_err_h = std::max(a.max_err_h, e);
    sum += e * e;
  }
  a.rms_err_h = std::sqrt(sum / double(xs.size()));
  return a;
}

/// (e') is (e) with narrowed lists (RefineOptions::narrow: only the points that can be nearest
/// in a leaf, not every point within its bound), so that it stops at 8 of those.
enum class Method { stamped, edt, vdb1, vdb2, cdf_band, cdf_short, cdf_short_narrowed };

template <int D>
struct Case {
  std::string name;
  std::function<PointSet<D>()> points;  ///< inside the unit square or cube
  int cells;                            ///< 1 / h
  int band_cells;                       ///< w / h
};

template <int D>
void run(benchmark::State& state, const Case<D>& c, Method method) {
  const PointSet<D> pts = c.points();
  const double h = 1.0 / c.cells, w = c.band_cells * h;
  const auto xs = band_queries(pts, w, 10000);
  const BucketGrid<D> truth(pts);
  std::vector<double> exact(xs.size());
  for (std::size_t k = 0; k < xs.size(); ++k) exact[k] = std::sqrt(truth.nearest2(xs[k]));
  const double dense_cells = std::pow(double(c.cells), D);
  if ((method == Method::stamped || method == Method::edt) && dense_cells > double(1 << 28)) {
    state.SkipWithError("dense grid over 2^28 cells (1 GiB of floats): not run");
    return;
  }
  // Grids interpolate between cell centres, so stamp one cell diagonal beyond the band.
  const double margin = w + h * std::sqrt(double(D));
  double cells = 0, bytes = 0;
  Accuracy acc;
  for (auto _ : state) {
    if (method == Method::stamped || method == Method::edt) {
      const DenseGrid<D> g = method == Method::stamped
                                 ? stamped_grid<D>(pts, Vec<D>::Zero(), 1.0, c.cells, margin)
                                 : edt_grid<D>(pts, Vec<D>::Zero(), 1.0, c.cells);
      state.PauseTiming();
      cells = double(g.dist.size());
      bytes = double(g.bytes());
      acc = measure<D>(xs, exact, h, [&](const Vec<D>& x) { return g.at(x); });
      state.ResumeTiming();
    } else if (method == Method::vdb1 || method == Method::vdb2) {
      std::vector<Vec<3>> pts3;
      pts3.reserve(pts.size());
      for (const Vec<D>& p : pts.coords()) {
        Vec<3> q = Vec<3>::Zero();
        q.template head<D>() = p;
        pts3.push_back(q);
      }
      const OpenVdbBand g(pts3, h, margin / h, method == Method::vdb1 ? 1 : 2, D == 2);
      state.PauseTiming();
      cells = double(g.active_voxels());
      bytes = double(g.bytes());
      acc = measure<D>(xs, exact, h, [&](const Vec<D>& x) {
        Vec<3> q = Vec<3>::Zero();
        q.template head<D>() = x;
        return g.sample(q);
      });
      state.ResumeTiming();
    } else {
      RefineOptions o;
      o.max_leaves = std::size_t{1} << 25;
      o.narrow = method == Method::cdf_short_narrowed;
      const double reach2 = margin * margin;
      const ManyCandidates<D> many(pts, 8);
      std::optional<Field<D>> built;
      try {
        if (method == Method::cdf_band) {
          o.min_leaf = h;
          built = refine_root_down(pts, {Vec<D>::Zero(), 1.0}, o,
                                   [&](const CellView<D>& v) { return v.bounds.dmin2 <= reach2; });
        } else {
          o.min_leaf = std::ldexp(1.0, -Tree<D>::max_depth);
          built = refine_root_down(pts, {Vec<D>::Zero(), 1.0}, o, [&](const CellView<D>& v) {
            return v.bounds.dmin2 <= reach2 && many(v);
          });
        }
      } catch (const LimitError& e) {
        state.SkipWithError(e.what());
        return;
      }
      const Field<D>& f = *built;
      state.PauseTiming();
      cells = double(f.tree().leaf_count());
      bytes = double(f.bytes());
      acc =
          measure<D>(xs, exact, h, [&](const Vec<D>& x) { return std::sqrt(nearest_dist2(f, x)); });
      state.ResumeTiming();
    }
  }
  state.counters["cells"] = cells;
  state.counters["bytes"] = bytes;
  state.counters["bytes_per_cell"] = bytes / cells;
  state.counters["max_err_h"] = acc.max_err_h;
  state.counters["rms_err_h"] = acc.rms_err_h;
  state.counters["query_ns"] = acc.query_ns;
  state.counters["points"] = double(pts.size());
}

const char* name(Method m) {
  switch (m) {
    case Method::stamped:
      return "a_dense_stamped";
    case Method::edt:
      return "b_dense_edt";
    case Method::vdb1:
      return "c_openvdb_1thread";
    case Method::vdb2:
      return "c_openvdb_2threads";
    case Method::cdf_band:
      return "d_cdf_band";
    case Method::cdf_short:
      return "e_cdf_short";
    case Method::cdf_short_narrowed:
      return "e_cdf_short_narrowed";
  }
  return "";
}

template <int D>
void register_case(const Case<D>& c) {
  for (Method m : {Method::stamped, Method::edt, Method::vdb1, Method::vdb2, Method::cdf_band,
                   Method::cdf_short, Method::cdf_short_narrowed}) {
    const std::string label = "Distance/" + c.name + "/h=1:" + std::to_string(c.cells) +
                              "/w=" + std::to_string(c.band_cells) + "h/" + name(m);
    benchmark::RegisterBenchmark(label.c_str(), [c, m](benchmark::State& s) { run<D>(s, c, m); })
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
  }
}

PointSet<2> circle() {
  return circle_points(Vec<2>(0.5, 0.5), 0.3, 10000);
}
PointSet<2> sine() {
  const PointSet<2> s = sine_points(0, 2 * std::numbers::pi, 1, 10000);
  std::vector<Vec<2>> pts;
  for (const auto& p : s.coords())
    pts.emplace_back(0.1 + 0.8 * p[0] / (2 * std::numbers::pi), 0.5 + 0.2 * p[1]);
  return PointSet<2>(std::move(pts));
}
PointSet<2> naca() {
  const PointSet<2> s = naca4_points("0012", 533);
  std::vector<Vec<2>> pts;
  for (const auto& p : s.coords()) pts.emplace_back(0.1 + 0.8 * p[0], 0.5 + 0.8 * p[1]);
  return PointSet<2>(std::move(pts));
}
/// A thesis case's surface points (in pixel units) scaled uniformly into [.1, .9]^2.
PointSet<2> thesis_case(const std::string& name) {
  const PointSet<2> s = surface_case(name).surface.points;
  const Box<2> b = s.bounds();
  const double scale = 0.8 / (b.hi - b.lo).maxCoeff();
  const Vec<2> centre = 0.5 * (b.lo + b.hi);
  std::vector<Vec<2>> pts;
  for (const auto& p : s.coords()) pts.push_back(Vec<2>::Constant(0.5) + scale * (p - centre));
  return PointSet<2>(std::move(pts));
}
// Diameter .5 in the unit cube, so that D/h = 128, 256, 512 at 1/h = 256, 512, 1024 and the
// CDF's leaves, halvings of the root, meet h exactly.
PointSet<3> sphere(int n) {
  return sphere_points(Vec<3>::Constant(0.5), 0.25, n);
}
PointSet<3> torus(int n) {
  return torus_points(Vec<3>::Constant(0.5), 0.175, 0.075, n);
}

void register_all() {
  for (int cells : {256, 1024, 4096, 16384, 65536}) {
    register_case<2>({"circle", circle, cells, 3});
    register_case<2>({"sine", sine, cells, 3});
    register_case<2>({"naca0012", naca, cells, 3});
  }
  // The thesis's image cases (Figs. 5.5 to 5.16), 1,240 to 1,896 points.
  for (const char* name : {"rectangle-diamond", "donut", "branch"}) {
    for (int cells : {256, 1024, 4096, 16384, 65536})
      register_case<2>({name, [name] { return thesis_case(name); }, cells, 3});
  }
  for (int n : {10000, 100000}) {
    for (int cells : {256, 512, 1024}) {
      register_case<3>({"sphere" + std::to_string(n), [n] { return sphere(n); }, cells, 3});
      register_case<3>({"torus" + std::to_string(n), [n] { return torus(n); }, cells, 3});
    }
  }
  // The wide band, and a million points. Not run: 100k points in the wide band at D/h = 256 and
  // 512, and 1M points at D/h = 512 or in the wide band, where one repetition of (a) or (c)
  // would take minutes (over 30 s each for 100k points in the wide band at D/h = 128).
  for (int cells : {256, 512}) {
    register_case<3>({"sphere10000", [] { return sphere(10000); }, cells, 20});
    register_case<3>({"torus10000", [] { return torus(10000); }, cells, 20});
  }
  register_case<3>({"sphere100000", [] { return sphere(100000); }, 256, 20});
  register_case<3>({"torus100000", [] { return torus(100000); }, 256, 20});
  for (int cells : {256, 512}) {
    register_case<3>({"sphere1000000", [] { return sphere(1000000); }, cells, 3});
    register_case<3>({"torus1000000", [] { return torus(1000000); }, cells, 3});
  }
}

}  // namespace
}  // namespace cdf::bench

int main(int argc, char** argv) {
  cdf::bench::register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
