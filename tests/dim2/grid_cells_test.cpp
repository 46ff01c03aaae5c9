#include "dim2/grid_cells.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "core/robust_predicates.h"

namespace cdf {
namespace {

std::set<std::size_t> cells_of_triangle(const GridCells& cells, const Vec<2>& a, const Vec<2>& b,
                                        const Vec<2>& c) {
  std::set<std::size_t> seen;
  cells.visit_triangle(a, b, c, [&](std::size_t cell) {
    seen.insert(cell);
    return false;
  });
  return seen;
}

/// Every point in a triangle, or on its edges, lies in a cell the walk visits: on a lattice,
/// where points fall on edges and cell borders, and off it.
TEST(GridCells, VisitTriangleReachesTheCellOfEveryPointInIt) {
  std::mt19937 rng(3);
  for (const bool lattice : {true, false}) {
    std::uniform_int_distribution<int> coordinate(0, 12);
    std::uniform_real_distribution<double> jitter(0, 1);
    const auto point = [&] {
      Vec<2> p(coordinate(rng), coordinate(rng));
      if (!lattice) p += Vec<2>(jitter(rng), jitter(rng));
      return p;
    };
    const GridCells cells({Vec<2>(0, 0), Vec<2>(13, 13)}, lattice ? 1.0 : 0.7);
    for (int trial = 0; trial < 300; ++trial) {
      Vec<2> a = point(), b = point(), c = point();
      if (orient(a, b, c) == 0) continue;  // ears turn left; a flat one holds its whole line
      if (orient(a, b, c) < 0) std::swap(b, c);
      const std::set<std::size_t> seen = cells_of_triangle(cells, a, b, c);
      for (int k = 0; k < 200; ++k) {
        // Points on the edges as well as inside: the lattice ones and midpoints of edges.
        const Vec<2> p = k % 4 == 0 ? 0.5 * (a + (k % 8 == 0 ? b : c)) : point();
        if (orient(a, b, p) >= 0 && orient(b, c, p) >= 0 && orient(c, a, p) >= 0) {
          ASSERT_EQ(seen.count(cells.index(p)), 1u) << "trial " << trial;
        }
      }
    }
  }
}

/// A long thin triangle visits about as many cells as its length crosses, not its box's.
TEST(GridCells, VisitTriangleSkipsTheBoxOfALongThinTriangle) {
  const GridCells cells({Vec<2>(0, 0), Vec<2>(100, 100)}, 1.0);
  const auto seen = cells_of_triangle(cells, {0, 0}, {100, 99}, {99, 100});
  EXPECT_LT(seen.size(), 400u);
}

}  // namespace
}  // namespace cdf
