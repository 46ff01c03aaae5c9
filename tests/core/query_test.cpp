#include "core/query.h"

#include <gtest/gtest.h>

#include <random>

#include "core/errors.h"
#include "core/refine.h"
#include "tests/point_sets.h"

namespace cdf::test {
namespace {

template <class T>
class QueryTest : public ::testing::Test {};
TYPED_TEST_SUITE(QueryTest, BothDims);

template <int D>
void expect_brute_force_answers(const PointSet<D>& pts, const Field<D>& f, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.25, 1.25);
  std::vector<Vec<D>> probes = coords(pts);
  for (int s = 0; s < 400; ++s) {
    Vec<D> x;
    for (int i = 0; i < D; ++i) x[i] = u(rng);
    probes.push_back(x);
  }
  for (const Vec<D>& x : probes) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& p : pts.coords()) best = std::min(best, dist2(p, x));
    std::vector<PointId> ties;
    for (std::size_t k = 0; k < pts.size(); ++k)
      if (dist2(pts[PointId(k)], x) == best) ties.push_back(PointId(k));
    const Closest c = closest(f, x);
    ASSERT_EQ(c.dist2, best);
    ASSERT_EQ(nearest_dist2(f, x), best);
    ASSERT_EQ(c.points, ties);
  }
}

TYPED_TEST(QueryTest, AnswersEqualBruteForce) {
  constexpr int D = TypeParam::value;
  RefineOptions o;
  // The inside of a sphere needs fine leaves everywhere before lists get short: stop earlier in 3D.
  o.min_leaf = D == 2 ? 0.001 : 0.05;
  o.subsamples = 2;
  for (const PointSet<D>& pts : {uniform<D>(300, 1), clustered<D>(300, 2), duplicated<D>(200, 3),
                                 lattice<D>(D == 2 ? 9 : 4), on_sphere<D>(D == 2 ? 200 : 100, 5)}) {
    const Field<D> f =
        refine_root_down(pts, {Vec<D>::Constant(-0.25), 1.5}, o, ManyCandidates<D>(pts, 8));
    expect_brute_force_answers(pts, f, 7);
  }
}

TYPED_TEST(QueryTest, LatticeTiesAreAllReported) {
  constexpr int D = TypeParam::value;
  const PointSet<D> pts = lattice<D>(4);
  RefineOptions o;
  o.min_leaf = 0.01;
  const Field<D> f = refine_root_down(pts, {Vec<D>::Zero(), 1}, o, ManyCandidates<D>(pts, 4));
  // The centre of the lattice is equidistant from the 2^D middle points.
  EXPECT_EQ(closest(f, Vec<D>::Constant(0.5)).points.size(), std::size_t(Dim<D>::children));
}

TYPED_TEST(QueryTest, RejectsPositionsOutsideTheRootOrNotFinite) {
  constexpr int D = TypeParam::value;
  const PointSet<D> pts = uniform<D>(10, 1);
  RefineOptions o;
  o.min_leaf = 0.1;
  const Field<D> f = refine_root_down(pts, {Vec<D>::Zero(), 1}, o, SeveralLocations<D>(pts));
  EXPECT_THROW(closest(f, Vec<D>::Constant(2.0)), InputError);
  EXPECT_THROW(closest(f, Vec<D>::Constant(std::nan(""))), InputError);
}

}  // namespace
}  // namespace cdf::test
