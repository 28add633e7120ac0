// Real-data replays (UCY tracks on open space and on the LAAS map, shared data): the social robot
// touches no one and scores at least 85 % lower than the purely reactive robot on the thesis's
// weighted discomfort (the bar).
#include <gtest/gtest.h>

#include "manava/core/file_io.h"
#include "manava/navigation/scenarios.h"

namespace manava::navigation {
namespace {

std::vector<Scenario> replays() {
  const auto dir = sharedDataDir();
  if (dir.empty()) return {};
  return replayScenarios(dir, 2);
}

TEST(Replay, SocialRobotHasNoCollisionAndCutsTheThesisScoreBy85Percent) {
  const std::vector<Scenario> suite = replays();
  if (suite.empty())
    GTEST_SKIP() << "shared data (MANAVA_SHARED or ../shared/data) with pedestrians/ and maps/laas/ is absent";
  const RuleSet rules = defaultRuleSet();
  double social = 0.0, reactive = 0.0;
  int reasoned = 0, crowd = 0;
  for (const Scenario& s : suite) {
    const ScenarioRun r = runScenario(s, PlannerKind::kSocial, rules, 1);
    EXPECT_EQ(r.metrics.collisions, 0) << s.name;
    if (s.name.find("students03") == std::string::npos) EXPECT_TRUE(r.metrics.reached) << s.name;
    for (const SimEvent& e : r.sim.events) {
      reasoned += e.type == "side_chosen" && e.person >= 0;
      crowd += e.type == "crowd" && e.reason == "enter";
    }
    social += r.metrics.weighted_discomfort;
    reactive += runScenario(s, PlannerKind::kReactive, rules, 1).metrics.weighted_discomfort;
  }
  EXPECT_GT(reasoned, 0) << "the planner never chose a side for a replayed person";
  EXPECT_GT(crowd, 0) << "the dense replays never switched to the crowd planner";
  // The bar (thesis: 170 -> 26, -84.7 %).
  EXPECT_LE(social, 0.15 * reactive) << "social " << social << " vs reactive " << reactive;
}

TEST(Replay, TracksArePlacedOffTheWallsOfTheLaasMap) {
  const std::vector<Scenario> suite = replays();
  if (suite.empty()) GTEST_SKIP() << "shared data is absent";
  for (const Scenario& s : suite) {
    if (s.name.rfind("laas_", 0) != 0) continue;
    const Structure st = buildStructure(s.map);
    ASSERT_FALSE(s.people.empty()) << s.name;
    for (const PersonSpec& p : s.people) {
      for (const Vec2& q : p.track.p) EXPECT_GE(st.clearance(s.map, q), 0.3) << s.name << " person " << p.initial.id;
    }
    EXPECT_GE(st.clearance(s.map, s.start.p_M), 0.5);
    EXPECT_GE(st.clearance(s.map, s.goal_M), 0.5);
  }
}

}  // namespace
}  // namespace manava::navigation
