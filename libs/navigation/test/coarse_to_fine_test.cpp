// Coarse-to-fine goal fields (cost_field.h CoarseToFineParams), forced on for small random maps,
// against the exact full-grid planner in the same test: same outcomes (status, relaxed rules),
// lengths within the stated tolerance, and paths checked independently of the planner (brute-force
// clearance at the robot radius, no crossing of a passage narrower than d3 unless C.3 was relaxed).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "manava/core/random.h"
#include "manava/navigation/social_planner.h"

namespace manava::navigation {
namespace {

/// Rooms of a random office: outer walls, random inner walls with doors of 0.5-1.6 m (some below
/// d3, so C.3 decides), and random boxes.
OccupancyGrid randomOffice(Rng& rng) {
  OccupancyGrid g = walledArea(rng.uniform(9.0, 14.0), rng.uniform(7.0, 10.0), 0.05);
  const double W = g.width() * 0.05, H = g.height() * 0.05;
  for (int i = 0; i < 3; ++i) {
    const bool vertical = rng.bernoulli(0.5);
    const double at = vertical ? rng.uniform(2.0, W - 2.0) : rng.uniform(2.0, H - 2.0);
    const double door = rng.uniform(0.5, 1.6);
    const double door_at = rng.uniform(0.5, (vertical ? H : W) - door - 0.5);
    if (vertical) {
      g.fillRect({at, 0}, {at + 0.15, H}, CellState::kOccupied);
      g.fillRect({at, door_at}, {at + 0.15, door_at + door}, CellState::kFree);
    } else {
      g.fillRect({0, at}, {W, at + 0.15}, CellState::kOccupied);
      g.fillRect({door_at, at}, {door_at + door, at + 0.15}, CellState::kFree);
    }
  }
  for (int i = 0; i < 4; ++i) {
    const Vec2 a(rng.uniform(0.5, W - 1.0), rng.uniform(0.5, H - 1.0));
    g.fillRect(a, a + Vec2(rng.uniform(0.2, 0.8), rng.uniform(0.2, 0.8)), CellState::kOccupied);
  }
  return g;
}

std::vector<Vec2> blockedCentres(const OccupancyGrid& g) {
  std::vector<Vec2> out;
  for (int i = 0; i < static_cast<int>(g.size()); ++i)
    if (g.at(i) != CellState::kFree) out.push_back(g.centre(g.cellOf(i)));
  return out;
}

double bruteClearance(const std::vector<Vec2>& blocked, const Vec2& p) {
  double best = 1e9;
  for (const Vec2& b : blocked) best = std::min(best, (b - p).squaredNorm());
  return std::sqrt(best);
}

bool segmentsCross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  auto cross = [](const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

CoarseToFineParams forced(bool on) {
  CoarseToFineParams p;
  p.enabled = on;
  p.min_cells = 0;
  return p;
}

/// The stated tolerance of coarse-to-fine plans against the exact full-grid plan (docs/navigation.md).
constexpr double kMaxLengthRatio = 1.15;
constexpr double kMedianLengthRatio = 1.02;

TEST(CoarseToFine, PlansAreValidAndWithinToleranceOfTheExactSearchOnRandomMaps) {
  Rng rng(1604);
  const RuleSet R;
  std::vector<double> ratios;
  int pairs = 0, corridor_builds = 0;
  for (int m = 0; m < 5; ++m) {
    const OccupancyGrid g = randomOffice(rng);
    const Structure s = buildStructure(g);
    const std::vector<Vec2> blocked = blockedCentres(g);
    std::vector<int> free;
    for (int i = 0; i < static_cast<int>(g.size()); ++i)
      if (s.field.dist_m[static_cast<std::size_t>(i)] >= 0.45f) free.push_back(i);
    ASSERT_GT(free.size(), 100u);
    SocialPlanner c2f(g, s, R), exact(g, s, R);
    c2f.setCoarseToFine(forced(true));
    exact.setCoarseToFine(forced(false));
    for (int k = 0; k < 8; ++k) {
      PlanRequest req;
      req.start_M = g.centre(g.cellOf(free[static_cast<std::size_t>(rng.uniformInt(0, int(free.size()) - 1))]));
      req.goal_M = g.centre(g.cellOf(free[static_cast<std::size_t>(rng.uniformInt(0, int(free.size()) - 1))]));
      c2f.invalidateCaches();
      const PlanResult a = c2f.plan(req, Deadline::never());
      const PlanResult b = exact.plan(req, Deadline::never());
      ++pairs;
      const std::string where = "map " + std::to_string(m) + " pair " + std::to_string(k);
      ASSERT_EQ(a.status, b.status) << where;
      ASSERT_EQ(a.relaxed_rules, b.relaxed_rules) << where;
      if (!a.ok()) continue;
      ASSERT_GT(b.length_m, 0.0) << where;
      ratios.push_back(a.length_m / b.length_m);
      EXPECT_LE(a.length_m / b.length_m, kMaxLengthRatio) << where;
      // Independent checks of the coarse-to-fine path.
      EXPECT_LT((a.path_M.front() - req.start_M).norm(), 1e-6) << where;
      EXPECT_LT((a.path_M.back() - req.goal_M).norm(), 1e-6) << where;
      const bool c3_relaxed = std::find(a.relaxed_rules.begin(), a.relaxed_rules.end(), "C3") != a.relaxed_rules.end();
      // Clearance: the exact planner's smoothing may dip below the radius by a little near narrow
      // doors (it keeps min(radius, milestone polyline clearance)); the coarse-to-fine path may
      // not dip further than the exact one, and never more than two cells.
      auto minClearance = [&](const std::vector<Vec2>& path) {
        double c = 1e9;
        for (const Vec2& q : path)
          if ((q - req.start_M).norm() > 0.6 && (q - req.goal_M).norm() > 0.6)
            c = std::min(c, bruteClearance(blocked, q));
        return c;
      };
      const double need = std::min(R.robot.radius_m, minClearance(b.path_M)) - 0.75 * g.resolution();
      const double got = minClearance(a.path_M);
      EXPECT_GE(got, need) << where;
      EXPECT_GE(got, R.robot.radius_m - 2.0 * g.resolution()) << where;
      for (std::size_t i = 0; i < a.path_M.size(); ++i) {
        const Vec2& p = a.path_M[i];
        if (i == 0 || c3_relaxed) continue;
        for (const Ibl& l : s.ibls) {
          if (l.length_m < R.d3()) {
            ASSERT_FALSE(segmentsCross(a.path_M[i - 1], p, l.p1_M, l.p2_M)) << where << ": crosses a C.3 passage";
          }
        }
      }
    }
    corridor_builds += c2f.costFieldStats().corridor_builds;
  }
  ASSERT_GE(ratios.size(), 20u) << "too few feasible pairs to measure";
  std::sort(ratios.begin(), ratios.end());
  EXPECT_LE(ratios[ratios.size() / 2], kMedianLengthRatio);
  // Many pairs are joined by a straight line (no field needed); some must have used the corridor.
  EXPECT_GE(corridor_builds, 5) << "the corridor was used in too few of " << pairs << " plans";
}

TEST(CoarseToFine, IsDeterministic) {
  Rng rng(7);
  const OccupancyGrid g = randomOffice(rng);
  const Structure s = buildStructure(g);
  PlanRequest req;
  req.start_M = {0.8, 0.8};
  req.goal_M = {g.width() * 0.05 - 0.8, g.height() * 0.05 - 0.8};
  std::vector<Vec2> first;
  for (int run = 0; run < 2; ++run) {
    SocialPlanner p(g, s, RuleSet{});
    p.setCoarseToFine(forced(true));
    const PlanResult r = p.plan(req, Deadline::never());
    if (run == 0) {
      first = r.path_M;
    } else {
      EXPECT_EQ(first, r.path_M);
    }
  }
}

TEST(CoarseToFine, OnlyLargeGridsUseItByDefault) {
  const OccupancyGrid small = walledArea(10.0, 6.0, 0.05);
  const Structure s = buildStructure(small);
  SocialPlanner p(small, s, RuleSet{});
  ASSERT_TRUE(p.plan({.start_M = {1, 1}, .goal_M = {9, 5}}, Deadline::never()).ok());
  EXPECT_EQ(p.costFieldStats().corridor_builds, 0);
  EXPECT_LT(small.size(), CoarseToFineParams{}.min_cells);
}

}  // namespace
}  // namespace manava::navigation
