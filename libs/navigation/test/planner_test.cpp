// Goal cost field (equal to A*, reuse, local invalidation) and planner conformance: blocked or
// outside start/goal, expired deadlines, unreachable goals — all reported as data.
#include <gtest/gtest.h>

#include <cmath>

#include "manava/core/file_io.h"
#include "manava/navigation/cost_field.h"
#include "manava/navigation/social_planner.h"

namespace manava::navigation {
namespace {

/// 10 m × 6 m room, walls 1 cell, a wall at x = 5 with a 1.2 m gap at the top (y 4.4–5.6).
OccupancyGrid roomWithGap() {
  OccupancyGrid g(200, 120, 0.05);
  g.fillRect({0, 0}, {10, 0.05}, CellState::kOccupied);
  g.fillRect({0, 5.95}, {10, 6}, CellState::kOccupied);
  g.fillRect({0, 0}, {0.05, 6}, CellState::kOccupied);
  g.fillRect({9.95, 0}, {10, 6}, CellState::kOccupied);
  g.fillRect({4.9, 0}, {5.1, 4.4}, CellState::kOccupied);
  return g;
}

TEST(CostField, PathLengthEqualsGridAStar) {
  const OccupancyGrid g = roomWithGap();
  const Structure s = buildStructure(g);
  GridSearch astar(g, s);
  GoalCostField field(g, s);
  for (const Vec2& start : {Vec2(1.0, 1.0), Vec2(2.0, 3.0), Vec2(4.0, 5.0), Vec2(8.0, 1.0)}) {
    const SearchRequest req{.start_M = start, .goal_M = {9.0, 1.0}, .inflation_m = 0.3};
    const SearchResult a = astar.search(req);
    const SearchResult f = field.search(req, astar);
    ASSERT_EQ(a.status, SearchStatus::kFound);
    ASSERT_EQ(f.status, SearchStatus::kFound);
    // Same 8-connected graph; the field's diagonal cost 99/70 differs from √2 by 5e-5 per step.
    EXPECT_NEAR(f.length_m, a.length_m, 1e-3 * a.length_m + 1e-6) << start.transpose();
    EXPECT_EQ(f.path_M.front(), start);
    EXPECT_EQ(f.path_M.back(), Vec2(9.0, 1.0));
    for (const Vec2& p : f.path_M) EXPECT_GE(s.clearance(g, p), 0.3 - 1e-6);
  }
  EXPECT_EQ(field.stats().builds, 1);  // one Dijkstra for four queries to the same goal
  EXPECT_EQ(field.stats().reuses, 3);
}

TEST(CostField, ObstacleOffThePathKeepsTheFieldOnThePathRebuildsIt) {
  OccupancyGrid g = roomWithGap();
  Structure s = buildStructure(g);
  GridSearch astar(g, s);
  GoalCostField field(g, s);
  const SearchRequest req{.start_M = {1.0, 1.0}, .goal_M = {9.0, 1.0}, .inflation_m = 0.3};
  const SearchResult before = field.search(req, astar);
  ASSERT_EQ(before.status, SearchStatus::kFound);
  // A box in the lower-left corner, far from the path over the gap: the cached path stays valid.
  std::vector<Cell> added;
  for (int y = 70; y < 80; ++y) {
    for (int x = 150; x < 160; ++x) {
      g.set({x, y}, CellState::kOccupied);
      added.push_back({x, y});
    }
  }
  updateStructureLocal(s, g, added);
  const SearchResult off = field.search(req, astar);
  ASSERT_EQ(off.status, SearchStatus::kFound);
  EXPECT_EQ(field.stats().builds, 1);
  EXPECT_EQ(field.stats().rejected, 0);
  EXPECT_NEAR(off.length_m, astar.search(req).length_m, 1e-3 * off.length_m);
  // Now block the gap itself partly: the path must change, the field is rebuilt once.
  added.clear();
  for (int y = 88; y < 112; ++y) {
    for (int x = 98; x < 102; ++x) {
      g.set({x, y}, CellState::kOccupied);
      added.push_back({x, y});
    }
  }
  updateStructureLocal(s, g, added);
  const SearchResult on = field.search(req, astar);
  const SearchResult ref = astar.search(req);
  ASSERT_EQ(ref.status, on.status);
  EXPECT_EQ(field.stats().rejected, 1);
  EXPECT_EQ(field.stats().builds, 2);
  if (ref.status == SearchStatus::kFound) {
    EXPECT_NEAR(on.length_m, ref.length_m, 1e-3 * ref.length_m);
  }
}

TEST(Planner, StartOrGoalBlockedOrOutsideSaysWhichEndAndWhy) {
  const OccupancyGrid g = roomWithGap();
  const Structure s = buildStructure(g);
  SocialPlanner p(g, s, RuleSet{});
  ShortestPlanner shortest(g, s, RuleSet{}.robot.radius_m);
  VoronoiPlanner voronoi(g, s, RuleSet{}.robot.radius_m);
  const Vec2 free_a(1.0, 1.0), free_b(9.0, 1.0);
  const Vec2 in_wall(5.0, 2.0), outside(-3.0, 2.0);
  struct Case {
    Vec2 a, b;
    Status want;
    const char* why;
  };
  for (const Case& c : {Case{in_wall, free_b, Status::kInvalidStart, "occupied"},
                        Case{free_a, in_wall, Status::kInvalidGoal, "occupied"},
                        Case{outside, free_b, Status::kInvalidStart, "off the map"},
                        Case{free_a, outside, Status::kInvalidGoal, "off the map"}}) {
    for (GlobalPlanner* planner : std::initializer_list<GlobalPlanner*>{&p, &shortest, &voronoi}) {
      const PlanResult r = planner->plan({.start_M = c.a, .goal_M = c.b}, Deadline::never());
      EXPECT_EQ(r.status, c.want) << planner->name() << " " << c.a.transpose() << " -> " << c.b.transpose();
      EXPECT_TRUE(r.path_M.empty());
      ASSERT_FALSE(r.failures.empty()) << planner->name();
      EXPECT_NE(r.failures.front().message.find(c.why), std::string::npos) << r.failures.front().message;
    }
  }
  GridSearch search(g, s);
  EXPECT_EQ(search.search({.start_M = in_wall, .goal_M = free_b}).status, SearchStatus::kStartBlocked);
  EXPECT_EQ(search.search({.start_M = free_a, .goal_M = in_wall}).status, SearchStatus::kGoalBlocked);
  EXPECT_EQ(search.search({.start_M = outside, .goal_M = free_b}).status, SearchStatus::kStartBlocked);
}

TEST(Planner, GoalInAnotherRegionIsInvalidGoal) {
  OccupancyGrid g = roomWithGap();
  g.fillRect({4.9, 4.4}, {5.1, 6}, CellState::kOccupied);  // close the gap
  const Structure s = buildStructure(g);
  SocialPlanner p(g, s, RuleSet{});
  ShortestPlanner shortest(g, s, RuleSet{}.robot.radius_m);
  for (GlobalPlanner* planner : std::initializer_list<GlobalPlanner*>{&p, &shortest}) {
    const PlanResult r = planner->plan({.start_M = {1, 1}, .goal_M = {9, 1}}, Deadline::never());
    EXPECT_EQ(r.status, Status::kInvalidGoal) << planner->name();
    ASSERT_FALSE(r.failures.empty());
    EXPECT_NE(r.failures.front().message.find("another connected free region"), std::string::npos)
        << r.failures.front().message;
  }
  // A gap narrower than the robot (0.4 m < 2 x 0.3 m): same region, but infeasible for the body.
  OccupancyGrid narrow = roomWithGap();
  narrow.fillRect({4.9, 4.8}, {5.1, 6}, CellState::kOccupied);
  const Structure sn = buildStructure(narrow);
  ShortestPlanner tight(narrow, sn, RuleSet{}.robot.radius_m);
  const PlanResult r = tight.plan({.start_M = {1, 1}, .goal_M = {9, 1}}, Deadline::never());
  EXPECT_EQ(r.status, Status::kInfeasible);
  ASSERT_FALSE(r.failures.empty());
  EXPECT_EQ(r.failures.front().constraint, "robot_radius");
}

/// The room with the wall at x = 5 and one gap of `gap_m` at the top (from y = 4.4).
OccupancyGrid roomWithGapOf(double gap_m) {
  OccupancyGrid g = roomWithGap();
  g.fillRect({4.9, 4.4 + gap_m}, {5.1, 6}, CellState::kOccupied);
  return g;
}

// Rule C.3 (no passage narrower than d3 = 0.8 m) used to make a plan fail outright when every
// way to the goal crosses such a passage (9 of 17 far-apart pairs on the real maps). Now the plan
// is made with C.3 relaxed and says so; where a wide enough way exists C.3 is kept.
TEST(Planner, C3IsRelaxedAndReportedOnlyWhenNoPathKeepsIt) {
  const RuleSet rules;
  ASSERT_GT(rules.d3(), 0.7);
  ASSERT_LT(2.0 * rules.robot.radius_m, 0.7);
  const OccupancyGrid g = roomWithGapOf(0.7);  // the robot fits, C.3 forbids it
  const Structure s = buildStructure(g);
  SocialPlanner p(g, s, rules);
  const PlanResult r = p.plan({.start_M = {1, 1}, .goal_M = {9, 1}}, Deadline::never());
  ASSERT_EQ(r.status, Status::kApproximate);
  ASSERT_EQ(r.relaxed_rules, std::vector<std::string>{"C3"});
  ASSERT_FALSE(r.failures.empty());
  EXPECT_EQ(r.failures.front().constraint, "C3");
  EXPECT_NE(r.failures.front().message.find("relaxed"), std::string::npos) << r.failures.front().message;
  ASSERT_GE(r.path_M.size(), 2u);
  EXPECT_LT((r.path_M.back() - Vec2(9, 1)).norm(), 0.1);
  // The path goes through the gap (the only way), checked on the grid, not by the planner.
  bool through_gap = false;
  for (const Vec2& q : r.path_M) through_gap = through_gap || (std::abs(q.x() - 5.0) < 0.1 && q.y() > 4.4);
  EXPECT_TRUE(through_gap);
  bool event = false;
  for (const PlanEvent& e : r.events) event = event || e.type == "c3_relaxed";
  EXPECT_TRUE(event);
  // With C.3 switched off in the rules the same path is exact (nothing relaxed).
  RuleSet off = rules;
  off.enabled.c3 = false;
  SocialPlanner q(g, s, off);
  const PlanResult plain = q.plan({.start_M = {1, 1}, .goal_M = {9, 1}}, Deadline::never());
  EXPECT_EQ(plain.status, Status::kExact);
  EXPECT_TRUE(plain.relaxed_rules.empty());
  // A 1.2 m gap keeps C.3: exact, nothing relaxed.
  const OccupancyGrid wide = roomWithGap();
  const Structure sw = buildStructure(wide);
  SocialPlanner w(wide, sw, rules);
  const PlanResult ok = w.plan({.start_M = {1, 1}, .goal_M = {9, 1}}, Deadline::never());
  EXPECT_EQ(ok.status, Status::kExact);
  EXPECT_TRUE(ok.relaxed_rules.empty());
}

TEST(Planner, ExpiredDeadlineIsTimeout) {
  const OccupancyGrid g = roomWithGap();
  const Structure s = buildStructure(g);
  SocialPlanner p(g, s, RuleSet{});
  const Deadline past = Deadline::in(-1.0);
  const PlanResult r = p.plan({.start_M = {1, 1}, .goal_M = {9, 1}}, past);
  EXPECT_EQ(r.status, Status::kTimeout);
  EXPECT_TRUE(r.path_M.empty());
  // The field and A* notice the deadline within their first 4096 / 1024 cells.
  GridSearch search(g, s);
  GoalCostField field(g, s);
  const SearchRequest req{.start_M = {1, 1}, .goal_M = {9, 1}, .deadline = past};
  EXPECT_EQ(search.search(req).status, SearchStatus::kTimeout);
  EXPECT_EQ(field.search(req, search).status, SearchStatus::kTimeout);
  // A cancelled deadline counts as expired.
  const Deadline cancelled = Deadline::never();
  cancelled.cancel();
  EXPECT_EQ(p.plan({.start_M = {1, 1}, .goal_M = {9, 1}}, cancelled).status, Status::kTimeout);
}

TEST(Planner, SameRequestSamePlan) {
  const OccupancyGrid g = roomWithGap();
  const Structure s = buildStructure(g);
  SocialPlanner p1(g, s, RuleSet{});
  SocialPlanner p2(g, s, RuleSet{});
  PersonState h;
  h.id = 3;
  h.p_M = {7.0, 1.2};
  h.v_M = {-0.8, 0.0};
  const PlanRequest req{.start_M = {1, 1}, .goal_M = {9, 1}, .people = {h}};
  const PlanResult a = p1.plan(req, Deadline::never());
  const PlanResult b = p2.plan(req, Deadline::never());
  const PlanResult c = p1.plan(req, Deadline::never());  // warm field: the same path as the cold one
  ASSERT_EQ(a.status, Status::kExact);
  ASSERT_EQ(a.path_M.size(), b.path_M.size());
  ASSERT_EQ(a.path_M.size(), c.path_M.size());
  for (std::size_t i = 0; i < a.path_M.size(); ++i) {
    EXPECT_EQ(a.path_M[i], b.path_M[i]);
    EXPECT_EQ(a.path_M[i], c.path_M[i]);
  }
}

}  // namespace
}  // namespace manava::navigation

namespace manava::navigation {
namespace {

TEST(BundledMap, SocialPlanThroughCorridorAndDoorKeepsRightAndClear) {
  // data/maps/corridor_door_hall: hall (x < 12.9), corridor y 6.8–9.2 (x 12.9–23.1), a 1.0 m
  // door at x 23.1–23.3, y 7.5–8.5, then a room.
  const OccupancyGrid g = loadRosMap(dataDir() / "maps" / "corridor_door_hall.yaml");
  const Structure s = buildStructure(g);
  SocialPlanner p(g, s, RuleSet{});
  const PlanResult r = p.plan({.start_M = {2.0, 2.0}, .goal_M = {28.0, 10.0}}, Deadline::never());
  ASSERT_EQ(r.status, Status::kExact);
  bool through_door = false;
  int corridor = 0, right_half = 0;
  for (const Vec2& q : r.path_M) {
    EXPECT_GE(s.clearance(g, q), RuleSet{}.robot.radius_m - 0.05) << q.transpose();
    if (q.x() > 23.1 && q.x() < 23.3) through_door = through_door || (q.y() > 7.5 && q.y() < 8.5);
    if (q.x() > 15.0 && q.x() < 21.0) {
      ++corridor;
      right_half += q.y() < 8.0;  // travelling +x, the right half is the lower one (S.1)
    }
  }
  EXPECT_TRUE(through_door);
  ASSERT_GT(corridor, 50);
  EXPECT_GE(right_half, 0.9 * corridor);
  ShortestPlanner plain(g, s, RuleSet{}.robot.radius_m, ShortestParams{.wall_margin_m = 0.0});
  const PlanResult shortest = plain.plan({.start_M = {2.0, 2.0}, .goal_M = {28.0, 10.0}}, Deadline::never());
  ASSERT_EQ(shortest.status, Status::kExact);
  EXPECT_LE(r.length_m, 1.15 * shortest.length_m);
}

}  // namespace
}  // namespace manava::navigation
