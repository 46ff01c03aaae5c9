#include "algorithms/point_query.h"

#include <gtest/gtest.h>

#include <random>

#include "tests/point_sets.h"

namespace cdf::test {
namespace {

template <class T>
class PointQueryTest : public ::testing::Test {};
TYPED_TEST_SUITE(PointQueryTest, BothDims);

/// The query's answer at x is brute force's: the least squared distance and all its ties.
template <int D>
void expect_brute_force_answer(const PointSet<D>& pts, const Cube<D>& root, const Vec<D>& x) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : pts.coords()) best = std::min(best, dist2(p, x));
  std::vector<PointId> ties;
  for (std::size_t k = 0; k < pts.size(); ++k)
    if (dist2(pts[PointId(k)], x) == best) ties.push_back(PointId(k));
  const Closest c = query_point<D>(pts, root, x);
  ASSERT_EQ(c.dist2, best) << x.transpose();
  ASSERT_EQ(c.points, ties) << x.transpose();
}

TYPED_TEST(PointQueryTest, AnswersEqualBruteForceEvenOnDenseSpheres) {
  constexpr int D = TypeParam::value;
  // A dense sphere is where refining everywhere to short lists explodes; along one path it
  // stays cheap, and the answer is exact.
  for (const PointSet<D>& pts : {on_sphere<D>(20000, 1), lattice<D>(D == 2 ? 30 : 8)}) {
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> u(0, 1);
    for (int q = 0; q < 30; ++q) {
      Vec<D> x;
      for (int i = 0; i < D; ++i) x[i] = u(rng);
      if (q == 0) x = Vec<D>::Constant(0.5);  // the centre: every sphere point ties
      expect_brute_force_answer(pts, {Vec<D>::Constant(-0.25), 1.5}, x);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
}

/// Far from the origin the path stops where doubles stop resolving leaves; the answer, taken
/// from the candidates, is still exact.
TYPED_TEST(PointQueryTest, AnswersFarFromTheOriginAreExact) {
  constexpr int D = TypeParam::value;
  const Vec<D> far = Vec<D>::Constant(1e12);
  const PointSet<D> unit = lattice<D>(D == 2 ? 12 : 5);
  std::vector<Vec<D>> shifted;
  for (const Vec<D>& p : unit.coords()) shifted.push_back(p + far);
  const PointSet<D> pts(std::move(shifted));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (int q = 0; q < 20; ++q) {
    Vec<D> x = far;
    for (int i = 0; i < D; ++i) x[i] += u(rng);
    expect_brute_force_answer(pts, {far - Vec<D>::Constant(0.25), 1.5}, x);
    if (::testing::Test::HasFatalFailure()) return;
  }
}

}  // namespace
}  // namespace cdf::test
