// The social robot's safety layer against people who do not react: a walker stepping out from
// behind an occluder across the path, and a walker heading at a robot that first turns in place.
#include <gtest/gtest.h>

#include "manava/navigation/scenarios.h"

namespace manava::navigation {
namespace {

Scenario openArea() {
  Scenario s;
  s.name = "safety";
  s.map = walledArea(20.0, 10.0);
  s.max_time_s = 30.0;
  return s;
}

PersonSpec scripted(int id, Vec2 from, Vec2 to, double speed, double start_s) {
  PersonSpec p;
  p.initial.id = id;
  p.initial.p_M = from;
  p.initial.facing_rad = std::atan2(to.y() - from.y(), to.x() - from.x());
  p.waypoints_M = {from, to};
  p.speed_mps = speed;
  p.start_s = start_s;
  return p;
}

ControllerParams withSafety(bool on) {
  ControllerParams c;
  c.safety.enabled = on;
  return c;
}

TEST(Safety, WalkerStepsOutFromBehindAnOccluderAcrossThePath) {
  // The robot drives +x along y = 5; a block (x 9–10, y 5.6–9) hides a walker at (10.5, 7.5)
  // who starts at t = 8.6 s and crosses y = 5 at x = 10.5 about when the robot gets there. The
  // planner sees them too late to replan around them; the safety layer has to brake or swerve.
  Scenario s = openArea();
  s.map.fillRect({9.0, 5.6}, {10.0, 9.0}, CellState::kOccupied);
  s.start.p_M = {3.0, 5.0};
  s.goal_M = {17.0, 5.0};
  s.people.push_back(scripted(1, {10.5, 7.5}, {10.5, 1.0}, 1.3, 8.6));
  const RuleSet R;
  const ScenarioRun on = runScenario(s, PlannerKind::kSocial, R, 1, withSafety(true));
  EXPECT_EQ(on.metrics.collisions, 0);
  EXPECT_TRUE(on.metrics.success);
  const ScenarioRun off = runScenario(s, PlannerKind::kSocial, R, 1, withSafety(false));
  EXPECT_GE(off.metrics.collisions, 1) << "the scenario no longer needs the safety layer";
  EXPECT_GT(on.metrics.min_person_distance_m.value_or(0.0), 0.3 + 0.25 + 0.1);
}

TEST(Safety, WalkerHeadingAtTheRobotWhileItTurnsIsAvoided) {
  // The robot starts facing away from its goal (it must turn in place first) and a walker comes
  // straight at it from the goal side.
  Scenario s = openArea();
  s.start.p_M = {6.0, 5.0};
  s.start.theta_rad = kPi;
  s.goal_M = {16.0, 5.0};
  s.people.push_back(scripted(1, {9.0, 5.0}, {1.0, 5.0}, 1.3, 0.0));
  const RuleSet R;
  const ScenarioRun on = runScenario(s, PlannerKind::kSocial, R, 1, withSafety(true));
  EXPECT_EQ(on.metrics.collisions, 0);
  EXPECT_TRUE(on.metrics.success);
}

TEST(Crowd, APlatoonAndACrossingFlowArePassedWithoutContact) {
  // Nine walkers in three rows of three (1.1 m apart) come head-on at 1.2 m/s while three more
  // cross the robot's line at 1 m/s; none reacts. Four or more people within 4 m switch the
  // social robot to the space-time crowd planner.
  Scenario s = openArea();
  s.start.p_M = {2.0, 5.0};
  s.goal_M = {18.0, 5.0};
  int id = 1;
  for (double x : {11.0, 12.4, 13.8}) {
    for (double y : {3.9, 5.0, 6.1}) s.people.push_back(scripted(id++, {x, y}, {x - 11.0, y + 0.3}, 1.2, 0.0));
  }
  for (double x : {7.0, 8.2, 9.4}) s.people.push_back(scripted(id++, {x, 0.8}, {x + 1.0, 9.5}, 1.0, 0.0));
  const RuleSet R;
  const ScenarioRun on = runScenario(s, PlannerKind::kSocial, R, 1);
  RuleSet no_crowd = R;
  no_crowd.crowd.enabled = false;
  const ScenarioRun off = runScenario(s, PlannerKind::kSocial, no_crowd, 1);
  const ScenarioRun prr = runScenario(s, PlannerKind::kReactive, R, 1);
  int entered = 0;
  for (const SimEvent& e : on.sim.events) entered += e.type == "crowd" && e.reason == "enter";
  EXPECT_GE(entered, 1);
  EXPECT_TRUE(on.metrics.success);
  EXPECT_EQ(on.metrics.collisions, 0);
  EXPECT_EQ(on.metrics.intimate_time_s, 0.0);
  // The scene is hard enough to matter: the purely reactive robot touches people in it.
  EXPECT_GE(prr.metrics.collisions, 1);
  EXPECT_LT(on.metrics.weighted_discomfort, prr.metrics.weighted_discomfort);
  // With the crowd mode off, the thesis planner's group handling also copes with this scripted
  // scene (both score 0 today); the crowd mode must not do worse.
  EXPECT_LE(on.metrics.weighted_discomfort, off.metrics.weighted_discomfort);
}

}  // namespace
}  // namespace manava::navigation
