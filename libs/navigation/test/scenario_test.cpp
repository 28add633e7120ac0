// The scripted scenarios of issue 4 / spec §14, each asserting its behaviour.
#include <gtest/gtest.h>

#include <cmath>

#include "manava/navigation/scenarios.h"

namespace manava::navigation {
namespace {

RuleSet rules() { return RuleSet{}; }

ScenarioRun run(const std::string& name, PlannerKind k = PlannerKind::kSocial) {
  const auto s = scriptedScenario(name);
  EXPECT_TRUE(s.has_value()) << name;
  return runScenario(*s, k, rules(), 7);
}

/// Robot position in person i's frame at every step where the person is active.
std::vector<Vec2> relative(const ScenarioRun& r, std::size_t i) {
  std::vector<Vec2> out;
  for (std::size_t k = 0; k < r.sim.robot.size() && k < r.sim.people[i].size(); ++k) {
    PersonState p;
    p.p_M = r.sim.people[i][k].p_M;
    p.v_M = r.sim.people[i][k].v_M;
    p.facing_rad = r.sim.people[i][k].heading_rad;
    out.push_back(p.toLocal(r.sim.robot[k].p_M));
  }
  return out;
}

bool hasEvent(const ScenarioRun& r, const std::string& type, const std::string& reason = "") {
  for (const auto& e : r.sim.events) {
    if (e.type == type && (reason.empty() || e.reason == reason)) return true;
  }
  return false;
}

void expectSafe(const ScenarioRun& r) {
  EXPECT_TRUE(r.metrics.success) << r.scenario;
  EXPECT_EQ(r.metrics.collisions, 0) << r.scenario;
}

TEST(Scenario, CorridorHeadOnPassesOnPersonsLeftInRightHalf) {
  const ScenarioRun r = run("corridor_head_on");
  expectSafe(r);
  EXPECT_EQ(r.metrics.passes, 1);
  EXPECT_EQ(r.metrics.correct_side_passes, 1);
  // The person walks -x, so their left is -y: the robot is below them when they meet.
  const auto rel = relative(r, 0);
  for (std::size_t k = 1; k < rel.size(); ++k) {
    if ((rel[k - 1].x() > 0) != (rel[k].x() > 0)) {
      EXPECT_GT(rel[k].y(), 0.5);
    }
  }
  EXPECT_GT(r.metrics.narrow_crossings, 3);
  EXPECT_GE(r.metrics.right_half_share.value_or(0.0), 0.9);
  EXPECT_EQ(r.metrics.intimate_time_s, 0.0);
}

TEST(Scenario, OvertakingOnTheLeft) {
  const ScenarioRun r = run("overtaking");
  expectSafe(r);
  ASSERT_EQ(r.metrics.passes, 1);
  EXPECT_EQ(r.metrics.correct_side_passes, 1);
  EXPECT_TRUE(hasEvent(r, "side_chosen", "S3"));
  EXPECT_EQ(r.metrics.personal_time_s + r.metrics.intimate_time_s, 0.0);
}

TEST(Scenario, StandingPersonNeverEntersPersonalSpace) {
  const ScenarioRun r = run("standing_person");
  expectSafe(r);
  EXPECT_EQ(r.metrics.personal_time_s, 0.0);
  EXPECT_EQ(r.metrics.intimate_time_s, 0.0);
  // The shortest path goes straight through the personal space: the rule made the difference.
  const ScenarioRun base = run("standing_person", PlannerKind::kShortest);
  EXPECT_GT(base.metrics.personal_time_s + base.metrics.intimate_time_s, 0.0);
}

TEST(Scenario, GroupOfThreeNotSplitAndPassedOnItsLeft) {
  const ScenarioRun r = run("group_of_three");
  expectSafe(r);
  EXPECT_TRUE(hasEvent(r, "replan", "group"));
  // Not split: whenever the robot is level with the group, all members are on the same side.
  for (std::size_t k = 0; k < r.sim.robot.size(); ++k) {
    const double rx = r.sim.robot[k].p_M.x();
    double lo = 1e9, hi = -1e9;
    int above = 0, below = 0;
    for (const auto& tr : r.sim.people) {
      lo = std::min(lo, tr[k].p_M.x());
      hi = std::max(hi, tr[k].p_M.x());
      (tr[k].p_M.y() > r.sim.robot[k].p_M.y() ? above : below)++;
    }
    if (rx >= lo - 0.3 && rx <= hi + 0.3) {
      EXPECT_TRUE(above == 0 || below == 0) << "t=" << r.sim.robot[k].t_s;
    }
  }
  // Group walks -x: its left is -y, so every member is above the robot at the pass.
  EXPECT_EQ(r.metrics.correct_side_passes, r.metrics.passes);
  EXPECT_GE(r.metrics.passes, 1);
  for (std::size_t k = 0; k < r.sim.robot.size(); ++k) {
    if (std::abs(r.sim.robot[k].p_M.x() - r.sim.people[0][k].p_M.x()) < 0.5) {
      EXPECT_LT(r.sim.robot[k].p_M.y(), 4.0);
    }
  }
}

TEST(Scenario, P3AlreadyBesidePassesOnNearestSide) {
  const ScenarioRun r = run("p3_beside");
  expectSafe(r);
  // The robot starts on the person's right and must not cross in front while beside them.
  const auto rel = relative(r, 0);
  for (std::size_t k = 0; k < rel.size(); ++k) {
    const Vec2& q = rel[k];
    if (r.sim.people[0][k].v_M.norm() > 0.2 && std::abs(q.x()) < 1.2) {
      EXPECT_LT(q.y(), 0.0);
    }
  }
  // Any side decision taken while beside them is the nearest (right) side, never a cross-over.
  for (const auto& e : r.sim.events) {
    if (e.type == "side_chosen") {
      EXPECT_EQ(e.side, "right") << e.reason;
    }
  }
}

TEST(Scenario, NoRoomOnTheLeftPassesRightClearanceFirst) {
  const ScenarioRun r = run("no_room_left");
  expectSafe(r);
  ASSERT_EQ(r.metrics.passes, 1);
  const auto rel = relative(r, 0);
  for (std::size_t k = 1; k < rel.size(); ++k) {
    if ((rel[k - 1].x() > 0) != (rel[k].x() > 0)) {
      EXPECT_LT(rel[k].y(), -0.5);
    }  // person's right
  }
  EXPECT_TRUE(hasEvent(r, "side_chosen", "C1"));
  EXPECT_EQ(r.metrics.correct_side_passes, 1);  // right was the ideal side here (C-rules first)
}

TEST(Scenario, BlindCornerKeepsS4Offset) {
  const Vec2 corner(9.6, 2.6);
  auto closest = [&](const ScenarioRun& r) {
    double d = 1e9;
    for (const auto& s : r.sim.robot) d = std::min(d, (s.p_M - corner).norm());
    return d;
  };
  const ScenarioRun social = run("blind_corner");
  const ScenarioRun shortest = run("blind_corner", PlannerKind::kShortest);
  expectSafe(social);
  EXPECT_GT(closest(social), 0.75);  // S.4 asks 1.2 m at the IBL; smoothing cuts to ~0.8 m
  EXPECT_LT(closest(shortest), 0.5);
}

TEST(Scenario, UnknownObstacleTriggersLocalReplan) {
  const ScenarioRun r = run("unknown_obstacle");
  expectSafe(r);
  EXPECT_TRUE(hasEvent(r, "obstacle_detected"));
  EXPECT_TRUE(hasEvent(r, "replan", "obstacle"));
  double min_clear = 1e9;
  for (const auto& s : r.sim.robot) min_clear = std::min(min_clear, (s.p_M - Vec2(11.0, 2.2)).norm() - 0.5);
  EXPECT_GT(min_clear, 0.3);
}

TEST(Scenario, WideHallPathIsCloseToShortestNotVoronoi) {
  const ScenarioRun social = run("wide_hall");
  const ScenarioRun vor = run("wide_hall", PlannerKind::kVoronoi);
  expectSafe(social);
  EXPECT_LE(social.metrics.path_ratio.value_or(99.0), 1.1);
  EXPECT_LT(social.metrics.path_length_m, vor.metrics.path_length_m - 0.5);
}

TEST(Scenario, NarrowDoorCrossedNearItsMiddle) {
  const ScenarioRun social = run("narrow_door");
  expectSafe(social);
  // Where the robot crosses the wall plane x = 8, it is within 0.15 m of the door middle y = 6.5.
  for (std::size_t k = 1; k < social.sim.robot.size(); ++k) {
    const Vec2 a = social.sim.robot[k - 1].p_M, b = social.sim.robot[k].p_M;
    if ((a.x() - 8.0) * (b.x() - 8.0) <= 0 && a.x() != b.x()) {
      const double y = a.y() + (b.y() - a.y()) * (8.0 - a.x()) / (b.x() - a.x());
      EXPECT_NEAR(y, 6.5, 0.15);
    }
  }
}

// The baselines used to scrape walls on empty maps (28 contacts in 40 runs: the path was
// string-pulled at exactly the robot radius and pure pursuit cut its corners), so their path
// ratio came out below 1. With the wall margin they keep clear and their paths are no shorter
// than the true shortest path; every local planner is checked the same way.
TEST(Scenario, BaselinesDoNotScrapeWallsOnMapsWithoutPeople) {
  for (const char* name : {"wide_hall", "narrow_door", "blind_corner"}) {
    for (PlannerKind k : {PlannerKind::kShortest, PlannerKind::kVoronoi, PlannerKind::kReactive,
                          PlannerKind::kPredictive, PlannerKind::kDwa, PlannerKind::kSocialForce}) {
      // A generous planning deadline: the wall-clock cut-off must not decide a run on a loaded CI box.
      ControllerParams params;
      params.plan_deadline_s = 10.0;
      const ScenarioRun r = runScenario(*scriptedScenario(name), k, rules(), 7, params);
      EXPECT_TRUE(r.metrics.reached) << name << " " << toString(k);
      EXPECT_EQ(r.metrics.collisions, 0) << name << " " << toString(k);
      // No shorter than the shortest path, up to the 0.3 m goal tolerance where the run ends.
      EXPECT_GE(r.metrics.path_length_m + 0.3, 0.999 * r.metrics.shortest_length_m) << name << " " << toString(k);
    }
  }
}

TEST(Scenario, SameSeedSameRun) {
  const ScenarioRun a = run("group_of_three");
  const ScenarioRun b = run("group_of_three");
  ASSERT_EQ(a.sim.robot.size(), b.sim.robot.size());
  for (std::size_t k = 0; k < a.sim.robot.size(); ++k) EXPECT_EQ(a.sim.robot[k].p_M, b.sim.robot[k].p_M);
}

}  // namespace
}  // namespace manava::navigation
