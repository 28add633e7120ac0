// Re-engagement geometry: meeting-point prediction, intermediate goal, the region decision tree,
// the clamped B-spline and the activity classification (spec ch06 §11.5–§11.9).
#include "manava/guide/reengage.h"

#include <gtest/gtest.h>

#include <cmath>

#include "manava/navigation/simulator.h"
#include "manava/navigation/structure.h"

namespace manava::guide {
namespace {

using navigation::CellState;
using navigation::OccupancyGrid;
using navigation::PersonState;

struct World {
  OccupancyGrid grid;
  navigation::Structure structure;
  std::unique_ptr<navigation::GridSearch> search;
  explicit World(OccupancyGrid g) : grid(std::move(g)) {
    structure = navigation::buildStructure(grid);
    search = std::make_unique<navigation::GridSearch>(grid, structure);
  }
};

OccupancyGrid openField() {
  OccupancyGrid g(200, 200, 0.1, Vec2(-10, -10));
  return g;
}

GuideParams params() { return GuideParams{}; }

TEST(MeetingPoint, StandingPersonIsMetWhereItStands) {
  World w(openField());
  PersonState h;
  h.p_M = Vec2(5.0, 0.0);
  const MeetingPoint m = predictMeetingPoint(h, Vec2(0, 0), 1.0, *w.search, params(), 0.3);
  EXPECT_TRUE(m.intercept);
  EXPECT_NEAR((m.p_M - h.p_M).norm(), 0.0, 1e-12);
  // 5 m at 1 m/s: the first prediction step at or after 5 s.
  EXPECT_NEAR(m.t_s, 5.0, 0.25 + 1e-9);
}

TEST(MeetingPoint, PersonWalkingTowardTheRobotIsMetInBetween) {
  World w(openField());
  PersonState h;
  h.p_M = Vec2(6.0, 0.0);
  h.v_M = Vec2(-1.0, 0.0);
  const MeetingPoint m = predictMeetingPoint(h, Vec2(0, 0), 1.0, *w.search, params(), 0.3);
  ASSERT_TRUE(m.intercept);
  // Closing at 2 m/s: about 3 s, near x = 3 (step 0.25 s).
  EXPECT_NEAR(m.t_s, 3.0, 0.25 + 1e-9);
  EXPECT_NEAR(m.p_M.x(), 3.0, 0.3);
  EXPECT_NEAR(m.heading_rad, kPi, 1e-9);
}

TEST(MeetingPoint, PredictionStopsAtWalls) {
  OccupancyGrid g = openField();
  g.fillRect(Vec2(3.0, -10), Vec2(3.3, 10), CellState::kOccupied);
  World w(g);
  PersonState h;
  h.p_M = Vec2(0.0, 0.0);
  h.v_M = Vec2(1.0, 0.0);
  const auto pred = predictPerson(h, w.grid, w.structure, 8.0, 0.25);
  for (const Vec2& q : pred) EXPECT_LT(q.x(), 3.0);
}

TEST(IntermediateGoal, GoalWhenVisibleElseFarthestVisibleRoutePoint) {
  OccupancyGrid g = openField();
  World open(g);
  const std::vector<Vec2> route{{0, 0}, {4, 0}, {4, 4}};
  EXPECT_EQ(intermediateGoal(open.grid, Vec2(0, 0), route), Vec2(4, 4));
  // A wall at x ∈ [2, 3.5], y ∈ [0.5, 6] hides the route's second leg from the origin.
  g.fillRect(Vec2(2.0, 0.5), Vec2(3.5, 6.0), CellState::kOccupied);
  World walled(g);
  const Vec2 ig = intermediateGoal(walled.grid, Vec2(0, 0), route);
  EXPECT_TRUE(navigation::lineOfSight(walled.grid, Vec2(0, 0), ig));
  EXPECT_NEAR(ig.x(), 4.0, 1e-9);
  EXPECT_GT(ig.y(), 0.0);  // past the corner, still visible
  EXPECT_LT(ig.y(), 4.0);
}

TEST(Regions, SectorsAroundTheMeetingPoint) {
  const Vec2 o(1, 1);
  EXPECT_EQ(regionOf(o, 0.0, o + Vec2(2, 0.5)), Region::kFrontLeft);
  EXPECT_EQ(regionOf(o, 0.0, o + Vec2(0, 2)), Region::kLeft);
  EXPECT_EQ(regionOf(o, 0.0, o + Vec2(-2, 0.5)), Region::kBackLeft);
  EXPECT_EQ(regionOf(o, 0.0, o + Vec2(-2, -0.5)), Region::kBackRight);
  EXPECT_EQ(regionOf(o, 0.0, o + Vec2(0, -2)), Region::kRight);
  EXPECT_EQ(regionOf(o, 0.0, o + Vec2(2, -0.5)), Region::kFrontRight);
  // Heading +y turns "left" into −x.
  EXPECT_EQ(regionOf(o, kPi / 2, o + Vec2(-2, 0)), Region::kLeft);
}

TEST(DeviationTree, RobotOnTheOtherSidePassesOnTheGoalSide) {
  World w(openField());
  MeetingPoint m;
  m.p_M = Vec2(0, 0);
  m.heading_rad = 0.0;
  // Robot behind-right, P_IG to the front-left: pass through P1 (left) then exit P3 toward P_IG.
  const DeviationPlan plan = deviationPoints(Vec2(-3, -1.5), m, Vec2(4, 5), params(), *w.search, 0.3);
  EXPECT_EQ(plan.goal_side, 1);
  ASSERT_GE(plan.names.size(), 2u);
  EXPECT_EQ(plan.names[plan.names.size() - 2], "P1");
  EXPECT_EQ(plan.names.back(), "P3");
  for (std::size_t i = 0; i < plan.points_M.size(); ++i) {
    if (plan.names[i] == "P1" || plan.names[i] == "P3") EXPECT_GT(plan.points_M[i].y(), 0.5) << plan.names[i];
  }
}

TEST(DeviationTree, BothBehindOnOppositeSidesGoesAroundTheFront) {
  World w(openField());
  MeetingPoint m;
  m.p_M = Vec2(0, 0);
  m.heading_rad = 0.0;
  // Robot behind-left, P_IG behind-right (thesis example B): P1, P0, P2, then the exit.
  const DeviationPlan plan = deviationPoints(Vec2(-3, 1.5), m, Vec2(-5, -4), params(), *w.search, 0.3);
  ASSERT_EQ(plan.names.size(), 4u);
  EXPECT_EQ(plan.names[0], "P1");
  EXPECT_EQ(plan.names[1], "P0");
  EXPECT_EQ(plan.names[2], "P2");
  EXPECT_EQ(plan.names[3], "P3");
  EXPECT_GT(plan.points_M[1].x(), 1.0);  // P0 is in front of the person
}

TEST(DeviationTree, PointsInsideWallsArePulledInOrDropped) {
  OccupancyGrid g = openField();
  g.fillRect(Vec2(-10, 0.9), Vec2(10, 10), CellState::kOccupied);  // a wall 0.9 m to the left
  World w(g);
  MeetingPoint m;
  m.p_M = Vec2(0, 0);
  const DeviationPlan plan = deviationPoints(Vec2(-3, -0.5), m, Vec2(6, 0.3), params(), *w.search, 0.3);
  for (const Vec2& p : plan.points_M) EXPECT_TRUE(w.search->lineFree(p, p, 0.3)) << p.transpose();
}

TEST(ClampedBSpline, InterpolatesAndHonoursBothEndDirections) {
  const std::vector<Vec2> pts{{0, 0}, {2, 1}, {4, 0}, {5, 2}};
  const Vec2 d0(1, -1);
  const Vec2 dn(0, 1);
  const ClampedBSpline s(pts, d0, dn);
  // Chord-length parameters.
  std::vector<double> u{0.0};
  for (std::size_t i = 1; i < pts.size(); ++i) u.push_back(u.back() + (pts[i] - pts[i - 1]).norm());
  for (std::size_t i = 0; i < pts.size(); ++i)
    EXPECT_NEAR((s.position(u[i] / u.back()) - pts[i]).norm(), 0.0, 1e-9) << i;
  const Vec2 t0 = s.derivative(0.0);
  const Vec2 t1 = s.derivative(1.0);
  EXPECT_NEAR(t0.normalized().dot(d0.normalized()), 1.0, 1e-9);
  EXPECT_NEAR(t1.normalized().dot(dn.normalized()), 1.0, 1e-9);
  EXPECT_NEAR(t0.norm(), u.back(), 1e-9);  // scaled by the chord length
  // C¹ at an interior knot: left and right derivatives agree.
  const double k = u[1] / u.back();
  EXPECT_NEAR((s.derivative(k - 1e-7) - s.derivative(k + 1e-7)).norm(), 0.0, 1e-4);
}

TEST(ClampedBSpline, TwoPointsAreACubicBezier) {
  const ClampedBSpline s({{0, 0}, {3, 0}}, Vec2(0, 1), Vec2(0, -1));
  EXPECT_NEAR((s.position(0.0) - Vec2(0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((s.position(1.0) - Vec2(3, 0)).norm(), 0.0, 1e-12);
  EXPECT_GT(s.position(0.5).y(), 0.0);  // bulges toward the start direction
  EXPECT_THROW(ClampedBSpline({{0, 0}}, Vec2(1, 0), Vec2(1, 0)), std::invalid_argument);
  EXPECT_THROW(ClampedBSpline({{0, 0}, {0, 0}}, Vec2(1, 0), Vec2(1, 0)), std::invalid_argument);
}

TEST(Activity, TheThreeCases) {
  const GuideParams p;
  ActivityInput in;
  // Case III: passing the other way within the lateral limit; supportive inside 55 %.
  in.person_moving = true;
  in.heading_diff_rad = kPi;
  in.lateral_m = 1.0;
  in.d_passing = 3.0;
  EXPECT_EQ(classifyActivity(in, p).which, ActivityCase::kPassing);
  EXPECT_EQ(classifyActivity(in, p).activity, Activity::kSupportive);
  in.d_passing = 4.0;
  EXPECT_EQ(classifyActivity(in, p).activity, Activity::kSuspending);
  // Case II: robot in view, supportive while D decreases.
  in.heading_diff_rad = 0.0;
  in.robot_angle_rad = 0.3;
  in.d_context = 6.0;
  in.d_context_before = 6.5;
  EXPECT_EQ(classifyActivity(in, p).which, ActivityCase::kInView);
  EXPECT_EQ(classifyActivity(in, p).activity, Activity::kSupportive);
  in.d_context_before = 5.5;
  EXPECT_EQ(classifyActivity(in, p).activity, Activity::kSuspending);
  // Case I: robot behind; supportive while P(P_meet) stays inside 30 % and does not grow.
  in.robot_angle_rad = 2.8;
  in.d_meeting = 1.0;
  in.d_meeting_before = 1.2;
  EXPECT_EQ(classifyActivity(in, p).which, ActivityCase::kBehind);
  EXPECT_EQ(classifyActivity(in, p).activity, Activity::kSupportive);
  in.d_meeting = 1.6;  // beyond χ²₃(0.30) = 1.424
  EXPECT_EQ(classifyActivity(in, p).activity, Activity::kSuspending);
}

TEST(MeetingDistance, ThreeDimensionalAroundThePredictedHeading) {
  MeetingPoint m;
  m.p_M = Vec2(1, 1);
  m.heading_rad = kPi / 2;
  const VarianceSet v{3.5, 1.75, 2 * kPi / 3, 1.0};
  // 1 m ahead along +y: 1/3.5, angle 0.
  EXPECT_NEAR(meetingDistance(m, Vec2(1, 2), v), 1.0 / 3.5, 1e-12);
  // 1 m to the left (−x): 1/1.75 + (π/2)²/(2π/3).
  EXPECT_NEAR(meetingDistance(m, Vec2(0, 1), v), 1.0 / 1.75 + 3 * kPi / 8, 1e-12);
}

}  // namespace
}  // namespace manava::guide
