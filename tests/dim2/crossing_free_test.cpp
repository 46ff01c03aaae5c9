#include "dim2/crossing_free.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <tuple>
#include <vector>

namespace cdf {
namespace {

TEST(SegmentsConflict, DecidesCrossingsTouchesAndOverlapsExactly) {
  EXPECT_TRUE(segments_conflict({0, 0}, {1, 1}, {0, 1}, {1, 0}));
  EXPECT_FALSE(segments_conflict({0, 0}, {1, 0}, {0, 1}, {1, 1}));
  EXPECT_TRUE(segments_conflict({0, 0}, {2, 0}, {1, 0}, {1, 1}));   // an end on the interior
  EXPECT_FALSE(segments_conflict({0, 0}, {1, 0}, {1, 0}, {1, 1}));  // shared end only
  EXPECT_TRUE(segments_conflict({0, 0}, {2, 0}, {0, 0}, {1, 0}));   // collinear overlap
  EXPECT_FALSE(segments_conflict({0, 0}, {1, 0}, {0, 0}, {-1, 0}));
  // Nearly parallel segments a rounding away from touching.
  const double e = std::ldexp(1.0, -50);
  EXPECT_FALSE(segments_conflict({0, 0}, {1, 1}, {e, 0}, {1 + e, 1}));
  EXPECT_TRUE(segments_conflict({0, 0}, {1, 1}, {0.5, 0.5}, {1, 0}));
}

/// Segments from points, one node per distinct point, as the planar repair numbers them.
class Segments {
 public:
  void add(const Vec<2>& a, const Vec<2>& b) {
    if (a == b) return;
    segments_.push_back({a, b, node(a), node(b)});
  }
  const std::vector<Segment>& all() const { return segments_; }

 private:
  std::uint32_t node(const Vec<2>& p) {
    return nodes_.try_emplace({p.x(), p.y()}, static_cast<std::uint32_t>(nodes_.size()))
        .first->second;
  }
  std::map<std::pair<double, double>, std::uint32_t> nodes_;
  std::vector<Segment> segments_;
};

/// Ends on a small lattice: shared ends, collinear overlaps, vertical segments, ends on other
/// segments' interiors and crossings at lattice points, all common.
std::vector<Segment> lattice_segments(std::mt19937& rng, int count, int side) {
  std::uniform_int_distribution<int> coordinate(0, side);
  Segments s;
  for (int i = 0; i < count; ++i)
    s.add({coordinate(rng), coordinate(rng)}, {coordinate(rng), coordinate(rng)});
  return s.all();
}

/// Fans of long segments from a few hubs to many far points: the grid's worst case.
std::vector<Segment> crowded_fans(std::mt19937& rng, int hubs, int per_hub) {
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  Segments s;
  for (int h = 0; h < hubs; ++h) {
    const double a = 2 * std::numbers::pi * h / hubs;
    const Vec<2> hub(std::cos(a), std::sin(a));
    for (int k = 0; k < per_hub; ++k) {
      const double b = a + 2 * std::numbers::pi * (k + 0.5 * jitter(rng)) / (hubs * per_hub);
      s.add(hub, Vec<2>(std::cos(b), std::sin(b)) * (50 + 10 * jitter(rng)));
    }
  }
  // A few that cross fans of other hubs.
  for (int k = 0; k < hubs; ++k) s.add({jitter(rng) * 100, 20}, {jitter(rng) * 100, -20});
  return s.all();
}

std::vector<char> conflicting_by_brute_force(const std::vector<Segment>& s) {
  std::vector<char> conflicting(s.size(), 0);
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j)
      if (segments_conflict(s[i].a, s[i].b, s[j].a, s[j].b)) conflicting[i] = conflicting[j] = 1;
  return conflicting;
}

std::vector<char> greedy_by_brute_force(const std::vector<Segment>& s) {
  std::vector<char> kept(s.size(), 0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    kept[i] = 1;
    for (std::size_t j = 0; j < i && kept[i]; ++j)
      if (kept[j] && segments_conflict(s[i].a, s[i].b, s[j].a, s[j].b)) kept[i] = 0;
  }
  return kept;
}

TEST(ConflictScreen, DecidesAsSegmentConflictsAndScreensOutMostPairs) {
  std::mt19937 rng(29);
  std::size_t pairs = 0, passed = 0, conflicts = 0;
  for (int run = 0; run < 20; ++run) {
    std::vector<Segment> s = lattice_segments(rng, 60, 4 + run % 5);
    // Reversed copies: segments sharing both ends, each starting where the other ends.
    for (int k = 0; k < 5; ++k) s.push_back({s[k].b, s[k].a, s[k].v, s[k].u});
    const ConflictScreen screen(s);
    for (std::uint32_t i = 0; i < s.size(); ++i) {
      for (std::uint32_t j = 0; j < s.size(); ++j) {
        if (i == j) continue;
        const bool conflict = s[i].conflicts(s[j]);
        ASSERT_EQ(conflict, segments_conflict(s[i].a, s[i].b, s[j].a, s[j].b));
        ASSERT_EQ(screen.conflicts(screen.probe(i), j), conflict)
            << "run " << run << ": " << i << ", " << j;
        ASSERT_TRUE(!conflict || screen.may_conflict(screen.probe(i), j));
        ++pairs;
        passed += screen.may_conflict(screen.probe(i), j);
        conflicts += conflict;
      }
    }
  }
  EXPECT_GT(conflicts, 1000u);
  // Dense lattices: most pairs share an end or a box, yet the screen still rejects many.
  EXPECT_LT(passed, pairs * 3 / 4);
}

TEST(ConflictingSegments, MatchesBruteForceOnDegenerateLattices) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 400; ++trial) {
    const auto s = lattice_segments(rng, 2 + trial % 40, 2 + trial % 7);
    ASSERT_EQ(conflicting_segments(s), conflicting_by_brute_force(s)) << "trial " << trial;
  }
}

TEST(ConflictingSegments, FindsTheFewConflictsAmongCrowdedFans) {
  std::mt19937 rng(11);
  const auto s = crowded_fans(rng, 20, 60);
  const auto conflicting = conflicting_segments(s);
  EXPECT_EQ(conflicting, conflicting_by_brute_force(s));
  EXPECT_GT(std::count(conflicting.begin(), conflicting.end(), 1), 0);
}

/// Many crossings: after the first sweep the dropped outnumber a sixteenth of the kept ones in no
/// conflict yet, so sweeps over both mark those that conflict with dropped ones, round after
/// round, before a grid takes the few dropped ones left.
TEST(ConflictingSegments, MatchesBruteForceWhereMostSegmentsCross) {
  std::mt19937 rng(13);
  for (int trial = 0; trial < 40; ++trial) {
    const auto s = lattice_segments(rng, 100 + 10 * trial, 6 + trial % 20);
    ASSERT_EQ(conflicting_segments(s), conflicting_by_brute_force(s)) << "trial " << trial;
  }
  for (int trial = 0; trial < 4; ++trial) {
    auto s = crowded_fans(rng, 8 + 4 * trial, 30);
    const auto crossers = lattice_segments(rng, 100 * (trial + 1), 60);
    // Off the lattice by a quarter, so that no end falls on a hub such as (1, 0): their nodes,
    // numbered apart, then never share a point with a fan's.
    for (Segment c : crossers) {
      c.a = c.a.array() - 30.25;
      c.b = c.b.array() - 30.25;
      c.u += 1000000;
      c.v += 1000000;
      s.push_back(c);
    }
    ASSERT_EQ(conflicting_segments(s), conflicting_by_brute_force(s)) << "fans " << trial;
  }
}

TEST(KeepCrossingFree, EverySearchKeepsWhatTheGreedyRuleKeeps) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 300; ++trial) {
    const auto s = lattice_segments(rng, 2 + trial % 50, 2 + trial % 9);
    const auto greedy = greedy_by_brute_force(s);
    for (const CrossingSearch search :
         {CrossingSearch::automatic, CrossingSearch::by_grid, CrossingSearch::by_sweep})
      ASSERT_EQ(keep_crossing_free(s, search), greedy) << "trial " << trial;
  }
  for (int trial = 0; trial < 3; ++trial) {
    const auto s = crowded_fans(rng, 10 + 10 * trial, 40);
    const auto greedy = greedy_by_brute_force(s);
    for (const CrossingSearch search :
         {CrossingSearch::automatic, CrossingSearch::by_grid, CrossingSearch::by_sweep})
      EXPECT_EQ(keep_crossing_free(s, search), greedy) << "fans " << trial;
  }
}

TEST(KeepCrossingFree, KeptSegmentsNeverConflict) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 100; ++trial) {
    const auto s = lattice_segments(rng, 60, 8);
    const auto kept = keep_crossing_free(s, CrossingSearch::by_sweep);
    for (std::size_t i = 0; i < s.size(); ++i) {
      for (std::size_t j = i + 1; j < s.size(); ++j) {
        if (kept[i] && kept[j]) {
          ASSERT_FALSE(segments_conflict(s[i].a, s[i].b, s[j].a, s[j].b));
        }
      }
    }
  }
}

}  // namespace
}  // namespace cdf
