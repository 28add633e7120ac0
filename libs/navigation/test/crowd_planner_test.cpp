// The space–time crowd planner against hand-made worlds: the empty-world plan (straight, top
// speed, step lengths), a head-on walker (no contact, passing side per the traffic rule), a walker
// crossing just ahead (no contact, also between plan points), a wall block (clearance), equal
// plans for equal inputs (fresh planner vs. reused scratch), expired deadlines and a tiny
// expansion budget, and a standing person (their personal space is left free).
#include "manava/navigation/crowd_planner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "manava/core/deadline.h"
#include "manava/navigation/grid_map.h"
#include "manava/navigation/structure.h"

namespace manava::navigation {
namespace {

/// Open 20 m × 10 m box, as in metrics_test and safety_test.
OccupancyGrid openBox() { return walledArea(20.0, 10.0); }

/// The planner borrows grid and structure, so both live here.
struct World {
  explicit World(OccupancyGrid g) : grid(std::move(g)), structure(buildStructure(grid)) {}
  OccupancyGrid grid;
  Structure structure;
};

CrowdPlanner::DistanceToGo toward(const Vec2& goal) {
  return [goal](const Vec2& p) { return (goal - p).norm(); };
}

PersonState walker(int id, const Vec2& p, const Vec2& v) {
  PersonState h;
  h.id = id;
  h.p_M = p;
  h.v_M = v;
  h.facing_rad = std::atan2(v.y(), v.x());
  return h;
}

/// Robot position at time t, linear between plan points (the robot holds the last point).
Vec2 positionAt(const CrowdPlan& plan, double t) {
  for (std::size_t k = 1; k < plan.p_M.size(); ++k) {
    if (t <= plan.t_s[k]) {
      const double a = (t - plan.t_s[k - 1]) / (plan.t_s[k] - plan.t_s[k - 1]);
      return plan.p_M[k - 1] + a * (plan.p_M[k] - plan.p_M[k - 1]);
    }
  }
  return plan.p_M.back();
}

double gap(const PersonState& h, const Vec2& robot, double t, const RuleSet& R) {
  return (robot - h.predict(t)).norm() - h.radius_m - R.robot.radius_m;
}

/// Shape every plan must have: starts at the start at t = 0, t_s = k step_s, steps feasible.
void expectWellFormed(const CrowdPlan& plan, const Vec2& start, const CrowdPlannerParams& P, const RuleSet& R) {
  ASSERT_FALSE(plan.p_M.empty());
  ASSERT_EQ(plan.p_M.size(), plan.t_s.size());
  EXPECT_DOUBLE_EQ(plan.p_M.front().x(), start.x());
  EXPECT_DOUBLE_EQ(plan.p_M.front().y(), start.y());
  for (std::size_t k = 0; k < plan.t_s.size(); ++k) EXPECT_NEAR(plan.t_s[k], k * P.step_s, 1e-9) << k;
  for (std::size_t k = 1; k < plan.p_M.size(); ++k) {
    EXPECT_LE((plan.p_M[k] - plan.p_M[k - 1]).norm(), R.robot.max_speed_mps * P.step_s + 1e-9) << k;
  }
}

/// Checks the gap at every plan point (>= the planner's contact margin) and on a fine
/// interpolation between them (> 0: the bodies never touch); returns the smallest point gap.
double expectNoContact(const CrowdPlan& plan, const PersonState& h, const CrowdPlannerParams& P, const RuleSet& R) {
  double smallest = 1e9;
  for (std::size_t k = 0; k < plan.p_M.size(); ++k) {
    const double g = gap(h, plan.p_M[k], plan.t_s[k], R);
    smallest = std::min(smallest, g);
    EXPECT_GE(g, P.contact_gap_m) << "plan point " << k << " at t = " << plan.t_s[k];
  }
  for (double t = 0.0; t <= plan.t_s.back(); t += P.step_s / 20.0) {
    EXPECT_GT(gap(h, positionAt(plan, t), t, R), 0.0) << "contact at t = " << t;
  }
  return smallest;
}

TEST(CrowdPlanner, EmptyWorldGoesStraightAtTopSpeed) {
  const World w(openBox());
  const RuleSet R;
  CrowdPlanner planner(w.grid, w.structure, R);
  const Vec2 start(5, 5), goal(10, 5);
  const CrowdPlan plan = planner.plan(start, 0.0, 0.0, {}, toward(goal), Deadline::never());
  const CrowdPlannerParams& P = planner.params();
  expectWellFormed(plan, start, P, R);
  EXPECT_EQ(plan.status, Status::kExact);
  // Time is the only cost here, so the first step is the top speed straight at the goal.
  const Vec2 v = plan.firstVelocity();
  EXPECT_NEAR(v.x(), R.robot.max_speed_mps, 1e-9);
  EXPECT_NEAR(v.y(), 0.0, 1e-9);
  // 5 m at 1 m/s fit the 6 s horizon: the plan ends at the goal after 5 s of pure travel time.
  EXPECT_LT((plan.p_M.back() - goal).norm(), 0.3);
  EXPECT_NEAR(plan.t_s.back(), 5.0, 1e-9);
  EXPECT_NEAR(plan.cost, 5.0, 1e-9);
  for (const Vec2& p : plan.p_M) EXPECT_NEAR(p.y(), 5.0, 1e-9);
}

/// Robot y at the moment it passes a walker moving along x (their x order flips), NAN if never.
double passingY(const CrowdPlan& plan, const PersonState& h, double step_s) {
  const bool ahead = plan.p_M.front().x() > h.p_M.x();
  for (double t = 0.0; t <= plan.t_s.back(); t += step_s / 20.0) {
    const Vec2 p = positionAt(plan, t);
    if ((p.x() > h.predict(t).x()) != ahead) return p.y();
  }
  ADD_FAILURE() << "the plan never passes the walker";
  return NAN;
}

/// Head-on along y = 5 in the open box, walker moving `dir` (±1 along x) at 1.2 m/s, robot
/// coming the other way at 1 m/s 5 m off; expects no contact and the pass on the side `want_y`
/// (the sign of the robot's y - 5 when passing).
void expectHeadOnPass(const RuleSet& R, const CrowdPlannerParams& P, double dir, double want_y) {
  SCOPED_TRACE(dir > 0 ? "walker heading +x" : "walker heading -x");
  const World w(openBox());
  CrowdPlanner planner(w.grid, w.structure, R, P);
  const Vec2 start(10 + 5 * dir, 5), goal(10 - 5 * dir, 5);  // the robot walks towards -dir
  const PersonState h = walker(1, {10, 5}, {1.2 * dir, 0});
  const CrowdPlan plan = planner.plan(start, dir > 0 ? kPi : 0.0, 1.0, {h}, toward(goal), Deadline::never());
  expectWellFormed(plan, start, P, R);
  EXPECT_EQ(plan.status, Status::kExact);
  expectNoContact(plan, h, P, R);
  EXPECT_GT(want_y * (passingY(plan, h, P.step_s) - 5.0), 0.0) << "passed on the wrong side";
}

// Once fixed bug: the personal region grows with the prediction time (0.7 + 0.3 * 2.7 ≈ 1.5 m at
// the side when passing), so the cost-free pass lay outside the ungrown social region the
// wrong-side cost was gated on, and grid tie-breaking picked the side (always y < 5). The side
// test now uses the grown social region.
TEST(CrowdPlanner, HeadOnWalkerIsPassedOnTheirLeft) {
  const RuleSet R;                      // traffic keeps right: pass a walker on their left
  expectHeadOnPass(R, {}, -1.0, -1.0);  // a walker heading -x has their left at -y
  expectHeadOnPass(R, {}, +1.0, +1.0);
}

TEST(CrowdPlanner, HeadOnPassSideFollowsTheTrafficSide) {
  // The world is mirror-symmetric about y = 5, so only the wrong-side cost can pick the side.
  RuleSet R;
  R.traffic = TrafficSide::kLeft;  // pass a walker on their right
  expectHeadOnPass(R, {}, -1.0, +1.0);
  expectHeadOnPass(R, {}, +1.0, -1.0);
}

TEST(CrowdPlanner, HeadOnPassSideWithoutPredictionGrowth) {
  // Without region growth the wrong-side cost decides the side in all four cases too.
  const CrowdPlannerParams P;
  RuleSet right, left;
  right.crowd.prediction_growth_mps = left.crowd.prediction_growth_mps = 0.0;
  left.traffic = TrafficSide::kLeft;
  expectHeadOnPass(right, P, -1.0, -1.0);
  expectHeadOnPass(right, P, +1.0, +1.0);
  expectHeadOnPass(left, P, -1.0, +1.0);
  expectHeadOnPass(left, P, +1.0, -1.0);
}

TEST(CrowdPlanner, CrossingWalkerIsAvoidedByWaitingOrDeviating) {
  const World w(openBox());
  const RuleSet R;
  CrowdPlanner planner(w.grid, w.structure, R);
  const Vec2 start(5, 5);
  // Walker crosses y = 5 at x = 7 at t = 2 s, exactly where the straight top-speed robot is then.
  const PersonState h = walker(1, {7, 2.6}, {0, 1.2});
  {
    CrowdPlan straight;
    for (int k = 0; k <= 6; ++k) {
      straight.p_M.push_back(start + Vec2(0.5 * k, 0));
      straight.t_s.push_back(0.5 * k);
    }
    EXPECT_LT(gap(h, positionAt(straight, 2.0), 2.0, R), 0.0) << "the scenario no longer needs avoiding";
  }
  const CrowdPlan plan = planner.plan(start, 0.0, 1.0, {h}, toward({15, 5}), Deadline::never());
  expectWellFormed(plan, start, planner.params(), R);
  EXPECT_EQ(plan.status, Status::kExact);
  expectNoContact(plan, h, planner.params(), R);
  // It still makes progress once the walker is gone.
  EXPECT_GT(plan.p_M.back().x(), start.x() + 1.0);
}

TEST(CrowdPlanner, WallBlockIsGoneAroundWithClearance) {
  // A block across the straight line (x 8.5–9.5, y 3.5–6.5) with room on both sides.
  OccupancyGrid g = openBox();
  g.fillRect({8.5, 3.5}, {9.5, 6.5}, CellState::kOccupied);
  const World w(std::move(g));
  const RuleSet R;
  CrowdPlanner planner(w.grid, w.structure, R);
  const Vec2 start(5, 5), goal(15, 5);
  const CrowdPlan plan = planner.plan(start, 0.0, 1.0, {}, toward(goal), Deadline::never());
  const CrowdPlannerParams& P = planner.params();
  expectWellFormed(plan, start, P, R);
  EXPECT_EQ(plan.status, Status::kExact);
  for (std::size_t k = 0; k < plan.p_M.size(); ++k) {
    EXPECT_GE(w.structure.clearance(w.grid, plan.p_M[k]), R.robot.radius_m) << "plan point " << k;
  }
  // Between plan points too (the footprint sweeps the segment), up to one grid cell.
  for (double t = 0.0; t <= plan.t_s.back(); t += P.step_s / 20.0) {
    EXPECT_GE(w.structure.clearance(w.grid, positionAt(plan, t)), R.robot.radius_m - 0.05) << "t = " << t;
  }
  EXPECT_LT((plan.p_M.back() - goal).norm(), (start - goal).norm() - 1.0);
}

TEST(CrowdPlanner, EqualInputsGiveEqualPlansAlsoWithReusedScratch) {
  const World w(openBox());
  const RuleSet R;
  const Vec2 start(5, 5);
  const std::vector<PersonState> people{walker(1, {10, 5}, {-1.2, 0}), walker(2, {7, 2.6}, {0, 1.2})};
  CrowdPlanner a(w.grid, w.structure, R), b(w.grid, w.structure, R);
  const CrowdPlan first = a.plan(start, 0.0, 1.0, people, toward({15, 5}), Deadline::never());
  const CrowdPlan fresh = b.plan(start, 0.0, 1.0, people, toward({15, 5}), Deadline::never());
  ASSERT_FALSE(first.p_M.empty());
  EXPECT_TRUE(first.p_M == fresh.p_M);
  EXPECT_EQ(first.cost, fresh.cost);
  // A different call in between (other start, fewer people) leaves scratch behind that the next
  // call must not see.
  a.plan({12, 3}, 1.0, 0.5, {people[1]}, toward({2, 8}), Deadline::never());
  const CrowdPlan again = a.plan(start, 0.0, 1.0, people, toward({15, 5}), Deadline::never());
  EXPECT_TRUE(again.p_M == fresh.p_M);
  EXPECT_EQ(again.cost, fresh.cost);
  EXPECT_EQ(again.expansions, fresh.expansions);
}

TEST(CrowdPlanner, ExpiredDeadlineReturnsQuicklyFromTheStart) {
  const World w(openBox());
  const RuleSet R;
  CrowdPlanner planner(w.grid, w.structure, R);
  const Vec2 start(5, 5);
  const std::vector<PersonState> people{walker(1, {10, 5}, {-1.2, 0})};
  const Deadline cancelled = Deadline::never();
  cancelled.cancel();
  for (const Deadline& d : {Deadline::in(0.0), Deadline::in(-1.0), cancelled}) {
    const CrowdPlan plan = planner.plan(start, 0.0, 1.0, people, toward({15, 5}), d);
    expectWellFormed(plan, start, planner.params(), R);
    EXPECT_LT(plan.plan_ms, 50.0);
  }
}

TEST(CrowdPlanner, TinyExpansionBudgetStillGivesAValidPlan) {
  const World w(openBox());
  const RuleSet R;
  CrowdPlannerParams P;
  P.max_expansions = 5;
  CrowdPlanner planner(w.grid, w.structure, R, P);
  const Vec2 start(5, 5);
  const CrowdPlan plan = planner.plan(start, 0.0, 1.0, {}, toward({15, 5}), Deadline::never());
  expectWellFormed(plan, start, P, R);
  // The best partial path found still heads at the goal.
  EXPECT_EQ(plan.status, Status::kApproximate) << "a plan stopped by its budget is approximate, not exact";
  ASSERT_FALSE(plan.failures.empty());
  EXPECT_EQ(plan.failures.front().constraint, "max_expansions");
  ASSERT_GE(plan.p_M.size(), 2u);
  EXPECT_GT(plan.firstVelocity().x(), 0.0);
}

// Once fixed bug: on an early stop `expansions` counted the node at which the search stopped,
// which was not expanded (6 for a budget of 5; 1 for an expired deadline).
TEST(CrowdPlanner, ReportedExpansionsRespectTheBudget) {
  const World w(openBox());
  const RuleSet R;
  CrowdPlannerParams P;
  P.max_expansions = 5;
  CrowdPlanner planner(w.grid, w.structure, R, P);
  const Vec2 start(5, 5);
  EXPECT_LE(planner.plan(start, 0.0, 1.0, {}, toward({15, 5}), Deadline::never()).expansions, P.max_expansions);
  EXPECT_EQ(planner.plan(start, 0.0, 1.0, {}, toward({15, 5}), Deadline::in(-1.0)).expansions, 0);
}

TEST(CrowdPlanner, StandingPersonsPersonalSpaceIsLeftFree) {
  const World w(openBox());
  const RuleSet R;
  CrowdPlanner planner(w.grid, w.structure, R);
  const Vec2 start(5, 5), goal(11, 5);
  PersonState h = walker(1, {8, 5}, {0, 0});
  h.facing_rad = kPi;  // facing the robot: their 1.2 m front region lies across the straight line
  const CrowdPlan plan = planner.plan(start, 0.0, 1.0, {h}, toward(goal), Deadline::never());
  expectWellFormed(plan, start, planner.params(), R);
  EXPECT_EQ(plan.status, Status::kExact);
  for (std::size_t k = 0; k < plan.p_M.size(); ++k) {
    EXPECT_FALSE(R.proximity.personal.contains(h.toLocal(plan.p_M[k]))) << "plan point " << k;
  }
  expectNoContact(plan, h, planner.params(), R);
  // It goes around rather than stopping in front of them.
  EXPECT_GT(plan.p_M.back().x(), h.p_M.x());
}

}  // namespace
}  // namespace manava::navigation
