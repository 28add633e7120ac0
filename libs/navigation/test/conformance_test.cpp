// One conformance harness for every GlobalPlanner (social, shortest, Voronoi, crowd): an empty
// map, blocked and outside starts and goals, an expired deadline, determinism. The checks are
// independent of the planners: a returned path is walked on the grid and every sample's distance
// to the nearest blocked cell is found by brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include "manava/navigation/crowd_planner.h"
#include "manava/navigation/global_planner.h"
#include "manava/navigation/social_planner.h"

namespace manava::navigation {
namespace {

using Factory = std::function<std::unique_ptr<GlobalPlanner>(const OccupancyGrid&, const Structure&)>;

struct Entry {
  std::string name;
  Factory make;
  bool reaches_far_goal = true;  ///< false for the receding-horizon crowd planner (6 s ahead)
};

std::vector<Entry> planners() {
  const RuleSet R;
  return {
      {"social", [R](const OccupancyGrid& g, const Structure& s) { return std::make_unique<SocialPlanner>(g, s, R); }},
      {"social_coarse_to_fine",
       [R](const OccupancyGrid& g, const Structure& s) {
         auto p = std::make_unique<SocialPlanner>(g, s, R);
         p->setCoarseToFine({.enabled = true, .min_cells = 0});  // forced on (the default starts at 2 M cells)
         return p;
       }},
      {"shortest", [R](const OccupancyGrid& g,
                       const Structure& s) { return std::make_unique<ShortestPlanner>(g, s, R.robot.radius_m); }},
      {"voronoi", [R](const OccupancyGrid& g,
                      const Structure& s) { return std::make_unique<VoronoiPlanner>(g, s, R.robot.radius_m); }},
      {"crowd", [R](const OccupancyGrid& g, const Structure& s) { return std::make_unique<CrowdPlanner>(g, s, R); },
       false},
  };
}

/// Brute force: distance from p to the nearest blocked cell centre (or the map border).
double bruteClearance(const OccupancyGrid& g, const Vec2& p) {
  double best = 1e9;
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      if (g.at({x, y}) != CellState::kFree) best = std::min(best, (g.centre({x, y}) - p).norm());
    }
  }
  return best;
}

class Conformance : public ::testing::TestWithParam<int> {
 protected:
  Entry entry() const { return planners()[static_cast<std::size_t>(GetParam())]; }
  OccupancyGrid map = walledArea(12.0, 8.0, 0.1);
  Structure structure = buildStructure(map);
};

TEST_P(Conformance, EmptyMapGivesAnExactCollisionFreePathFromStartTowardsGoal) {
  const Entry e = entry();
  auto p = e.make(map, structure);
  const Vec2 start(1.5, 1.5), goal(e.reaches_far_goal ? 10.5 : 5.0, 6.5);
  const PlanResult r = p->plan({.start_M = start, .goal_M = goal}, Deadline::never());
  ASSERT_EQ(r.status, Status::kExact) << e.name;
  EXPECT_TRUE(r.failures.empty()) << e.name;
  ASSERT_GE(r.path_M.size(), 2u);
  EXPECT_LT((r.path_M.front() - start).norm(), 0.1) << e.name;
  if (e.reaches_far_goal) {
    EXPECT_LT((r.path_M.back() - goal).norm(), 0.1) << e.name;
  }
  EXPECT_LT((r.path_M.back() - goal).norm(), (start - goal).norm()) << e.name << " makes progress";
  for (std::size_t i = 0; i < r.path_M.size(); i += 7) {
    EXPECT_GE(bruteClearance(map, r.path_M[i]), RuleSet{}.robot.radius_m - 0.06) << e.name << " sample " << i;
  }
}

TEST_P(Conformance, BlockedOrOutsideStartAndGoalAreInvalidWithAReason) {
  const Entry e = entry();
  auto p = e.make(map, structure);
  OccupancyGrid with_unknown = map;
  with_unknown.fillRect({5.0, 3.0}, {6.0, 4.0}, CellState::kUnknown);
  const Structure su = buildStructure(with_unknown);
  auto pu = e.make(with_unknown, su);
  const Vec2 free_a(2, 2), free_b(4, 4), wall(0.02, 4.0), outside(-1.0, 4.0), unknown(5.5, 3.5);
  struct Case {
    GlobalPlanner* planner;
    Vec2 a, b;
    Status want;
  };
  for (const Case& c :
       {Case{p.get(), wall, free_b, Status::kInvalidStart}, Case{p.get(), outside, free_b, Status::kInvalidStart},
        Case{p.get(), free_a, wall, Status::kInvalidGoal}, Case{p.get(), free_a, outside, Status::kInvalidGoal},
        Case{pu.get(), unknown, free_b, Status::kInvalidStart},
        Case{pu.get(), free_a, unknown, Status::kInvalidGoal}}) {
    const PlanResult r = c.planner->plan({.start_M = c.a, .goal_M = c.b}, Deadline::never());
    EXPECT_EQ(r.status, c.want) << e.name << " " << c.a.transpose() << " -> " << c.b.transpose();
    EXPECT_TRUE(r.path_M.empty()) << e.name;
    ASSERT_FALSE(r.failures.empty()) << e.name;
    EXPECT_FALSE(r.failures.front().message.empty());
  }
}

TEST_P(Conformance, ExpiredDeadlineIsTimeoutWithoutAPath) {
  const Entry e = entry();
  auto p = e.make(map, structure);
  const Deadline cancelled = Deadline::never();
  cancelled.cancel();
  for (const Deadline& d : {Deadline::in(-1.0), cancelled}) {
    const PlanResult r = p->plan({.start_M = {1.5, 1.5}, .goal_M = {10.5, 6.5}}, d);
    EXPECT_EQ(r.status, Status::kTimeout) << e.name;
    EXPECT_TRUE(r.path_M.empty()) << e.name;
  }
}

TEST_P(Conformance, EqualRequestsGiveEqualPlansFreshOrReused) {
  const Entry e = entry();
  auto p1 = e.make(map, structure);
  auto p2 = e.make(map, structure);
  PersonState h;
  h.id = 1;
  h.p_M = {6.0, 4.2};
  h.v_M = {-0.8, 0.0};
  const PlanRequest req{.start_M = {1.5, 4.0}, .goal_M = {e.reaches_far_goal ? 10.5 : 5.0, 4.0}, .people = {h}};
  const PlanResult a = p1->plan(req, Deadline::never());
  p1->plan({.start_M = {2, 6}, .goal_M = {3, 2}}, Deadline::never());  // something else in between
  const PlanResult b = p1->plan(req, Deadline::never());
  const PlanResult c = p2->plan(req, Deadline::never());
  ASSERT_TRUE(a.ok()) << e.name;
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.status, c.status);
  ASSERT_EQ(a.path_M.size(), b.path_M.size()) << e.name;
  ASSERT_EQ(a.path_M.size(), c.path_M.size()) << e.name;
  for (std::size_t i = 0; i < a.path_M.size(); ++i) {
    EXPECT_EQ(a.path_M[i], b.path_M[i]) << e.name << " " << i;
    EXPECT_EQ(a.path_M[i], c.path_M[i]) << e.name << " " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryPlanner, Conformance, ::testing::Range(0, 5), [](const ::testing::TestParamInfo<int>& i) {
  return planners()[static_cast<std::size_t>(i.param)].name;
});

}  // namespace
}  // namespace manava::navigation
