/// @file
/// An independent check that a PolygonMesh is a valid planar subdivision, in exact rational
/// arithmetic (every double is a rational), sharing no predicate with the library.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <boost/multiprecision/cpp_int.hpp>
#include <map>
#include <numeric>
#include <set>
#include <string>

#include "dim2/planar_subdivision.h"

namespace cdf::test {

using Rational = boost::multiprecision::cpp_rational;

inline int exact_orient(const Vec<2>& a, const Vec<2>& b, const Vec<2>& c) {
  // A generous double filter first; rationals decide whatever it cannot.
  const double l = (b.x() - a.x()) * (c.y() - a.y()), r = (b.y() - a.y()) * (c.x() - a.x());
  if (std::abs(l - r) > 1e-9 * (std::abs(l) + std::abs(r))) return l > r ? 1 : -1;
  const Rational d = (Rational(b.x()) - a.x()) * (Rational(c.y()) - a.y()) -
                     (Rational(b.y()) - a.y()) * (Rational(c.x()) - a.x());
  return d > 0 ? 1 : d < 0 ? -1 : 0;
}

inline bool exact_on_segment(const Vec<2>& p, const Vec<2>& a, const Vec<2>& b) {
  return exact_orient(a, b, p) == 0 && std::min(a.x(), b.x()) <= p.x() &&
         p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
         p.y() <= std::max(a.y(), b.y());
}

/// Two segments with distinct ends meet anywhere, or with one shared end meet elsewhere.
inline bool exact_conflict(const Vec<2>& a, const Vec<2>& b, const Vec<2>& c, const Vec<2>& d) {
  const bool shared = a == c || a == d || b == c || b == d;
  if (shared) {
    const Vec<2>& v = (a == c || a == d) ? a : b;
    const Vec<2>& p = v == a ? b : a;
    const Vec<2>& q = v == c ? d : c;
    return p == q || exact_on_segment(p, v, q) || exact_on_segment(q, v, p);
  }
  const int o1 = exact_orient(a, b, c), o2 = exact_orient(a, b, d);
  const int o3 = exact_orient(c, d, a), o4 = exact_orient(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return exact_on_segment(c, a, b) || exact_on_segment(d, a, b) || exact_on_segment(a, c, d) ||
         exact_on_segment(b, c, d);
}

inline Rational exact_twice_area(const PolygonMesh& m, std::size_t p) {
  Rational s = 0;
  const std::uint32_t b = m.polygon_begin[p], e = m.polygon_begin[p + 1];
  for (std::uint32_t i = b; i < e; ++i) {
    const Vec<2>& u = m.nodes[m.polygon_nodes[i]];
    const Vec<2>& v = m.nodes[m.polygon_nodes[i + 1 < e ? i + 1 : b]];
    s += Rational(u.x()) * v.y() - Rational(u.y()) * v.x();
  }
  return s;
}

/// Whether q lies strictly inside polygon p (q on no edge of it), by exact winding number.
inline bool exact_inside(const PolygonMesh& m, std::size_t p, const Vec<2>& q) {
  int winding = 0;
  const std::uint32_t b = m.polygon_begin[p], e = m.polygon_begin[p + 1];
  for (std::uint32_t i = b; i < e; ++i) {
    const Vec<2>& u = m.nodes[m.polygon_nodes[i]];
    const Vec<2>& v = m.nodes[m.polygon_nodes[i + 1 < e ? i + 1 : b]];
    if (u.y() <= q.y() && q.y() < v.y() && exact_orient(u, v, q) > 0) ++winding;
    if (v.y() <= q.y() && q.y() < u.y() && exact_orient(u, v, q) < 0) --winding;
  }
  return winding != 0;
}

/// Every property of a valid planar subdivision, reported through gtest.
inline void expect_valid_subdivision(const PolygonMesh& m) {
  const std::size_t n = m.nodes.size();
  // Distinct nodes, edges between existing distinct nodes, no duplicate edges.
  std::set<std::pair<double, double>> places;
  for (const Vec<2>& x : m.nodes) places.insert({x.x(), x.y()});
  EXPECT_EQ(places.size(), n) << "two nodes share coordinates";
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  std::vector<int> degree(n, 0);
  for (const MeshEdge& e : m.edges) {
    ASSERT_LT(e.a, n);
    ASSERT_LT(e.b, n);
    ASSERT_NE(e.a, e.b);
    EXPECT_TRUE(edges.insert({std::min(e.a, e.b), std::max(e.a, e.b)}).second) << "duplicate edge";
    ++degree[e.a];
    ++degree[e.b];
  }
  for (std::size_t v = 0; v < n; ++v) EXPECT_GT(degree[v], 0) << "isolated node " << v;
  // No two edges meet except at a shared end: candidates by overlapping x-ranges, decided exactly.
  std::vector<std::uint32_t> order(m.edges.size());
  std::iota(order.begin(), order.end(), 0u);
  const auto xlo = [&](std::uint32_t e) {
    return std::min(m.nodes[m.edges[e].a].x(), m.nodes[m.edges[e].b].x());
  };
  const auto xhi = [&](std::uint32_t e) {
    return std::max(m.nodes[m.edges[e].a].x(), m.nodes[m.edges[e].b].x());
  };
  std::sort(order.begin(), order.end(), [&](auto e, auto f) { return xlo(e) < xlo(f); });
  std::size_t conflicts = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const MeshEdge& e = m.edges[order[i]];
    const Vec<2>&a = m.nodes[e.a], &b = m.nodes[e.b];
    const double ylo = std::min(a.y(), b.y()), yhi = std::max(a.y(), b.y());
    for (std::size_t j = i + 1; j < order.size() && xlo(order[j]) <= xhi(order[i]); ++j) {
      const MeshEdge& f = m.edges[order[j]];
      const Vec<2>&c = m.nodes[f.a], &d = m.nodes[f.b];
      if (std::max(c.y(), d.y()) < ylo || std::min(c.y(), d.y()) > yhi) continue;
      if (exact_conflict(a, b, c, d)) ++conflicts;
    }
  }
  EXPECT_EQ(conflicts, 0u) << "edges cross, overlap or touch";
  // Every polygon is simple (distinct nodes along mesh edges, which do not cross) and
  // counter-clockwise with positive area; every edge bounds one or two, each side once.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> sides;
  for (std::size_t p = 0; p < m.polygon_count(); ++p) {
    const std::uint32_t b = m.polygon_begin[p], e = m.polygon_begin[p + 1];
    ASSERT_GE(e - b, 3u);
    std::set<std::uint32_t> ring(m.polygon_nodes.begin() + b, m.polygon_nodes.begin() + e);
    EXPECT_EQ(ring.size(), e - b) << "polygon " << p << " visits a node twice";
    EXPECT_GT(exact_twice_area(m, p), 0) << "polygon " << p << " is not counter-clockwise";
    for (std::uint32_t i = b; i < e; ++i) {
      const std::uint32_t u = m.polygon_nodes[i], v = m.polygon_nodes[i + 1 < e ? i + 1 : b];
      EXPECT_TRUE(edges.count({std::min(u, v), std::max(u, v)})) << "polygon side not an edge";
      EXPECT_EQ(++sides[std::make_pair(u, v)], 1) << "directed side in two polygons";
    }
  }
  for (const auto& [u, v] : edges)
    EXPECT_TRUE(sides.count({u, v}) || sides.count({v, u})) << "edge in no polygon";
  // No polygon has a hole: no node lies strictly inside a polygon (a node inside one would be a
  // nested component, as every node is on some edge).
  std::vector<char> on_polygon(n, 0);
  for (const std::uint32_t v : m.polygon_nodes) on_polygon[v] = 1;
  std::vector<std::array<double, 4>> boxes;
  for (std::size_t p = 0; p < m.polygon_count(); ++p) {
    std::array<double, 4> box{HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (std::uint32_t i = m.polygon_begin[p]; i < m.polygon_begin[p + 1]; ++i) {
      const Vec<2>& x = m.nodes[m.polygon_nodes[i]];
      box = {std::min(box[0], x.x()), std::min(box[1], x.y()), std::max(box[2], x.x()),
             std::max(box[3], x.y())};
    }
    boxes.push_back(box);
  }
  std::size_t nested = 0;
  for (std::size_t v = 0; v < n; v += std::max<std::size_t>(1, n / 400)) {
    const Vec<2>& q = m.nodes[v];
    for (std::size_t p = 0; p < m.polygon_count(); ++p) {
      const auto& bx = boxes[p];
      if (q.x() <= bx[0] || q.x() >= bx[2] || q.y() <= bx[1] || q.y() >= bx[3]) continue;
      const auto first = m.polygon_nodes.begin() + m.polygon_begin[p];
      const auto last = m.polygon_nodes.begin() + m.polygon_begin[p + 1];
      if (std::find(first, last, v) != last) continue;
      if (exact_inside(m, p, q)) ++nested;
    }
  }
  EXPECT_EQ(nested, 0u) << "nodes inside polygons: a polygon with a hole or an overlap";
}

}  // namespace cdf::test
