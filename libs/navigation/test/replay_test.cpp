// Real-data replays (UCY tracks on open space and on the LAAS map, shared data): the social robot
// never drives into anyone and beats the purely reactive robot on the thesis's weighted score.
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

TEST(Replay, SocialRobotCausesNoCollisionAndBeatsTheReactiveRobot) {
  const std::vector<Scenario> suite = replays();
  if (suite.empty())
    GTEST_SKIP() << "shared data (MANAVA_SHARED or ../shared/data) with pedestrians/ and maps/laas/ is absent";
  const RuleSet rules = defaultRuleSet();
  double social = 0.0, reactive = 0.0;
  int person_caused = 0, reasoned = 0;
  for (const Scenario& s : suite) {
    const ScenarioRun r = runScenario(s, PlannerKind::kSocial, rules, 1);
    EXPECT_EQ(r.metrics.collisions_robot_caused, 0) << s.name;
    person_caused += r.metrics.collisions_person_caused;
    if (s.name.find("students03") == std::string::npos) EXPECT_TRUE(r.metrics.success) << s.name;
    for (const SimEvent& e : r.sim.events) reasoned += e.type == "side_chosen" && e.person >= 0;
    social += r.metrics.weighted_discomfort;
    reactive += runScenario(s, PlannerKind::kReactive, rules, 1).metrics.weighted_discomfort;
  }
  // Replayed people do not react: one walking into the stopped or retreating robot is counted
  // apart; more than two such contacts over the suite would be a regression (today: 1).
  EXPECT_LE(person_caused, 2);
  EXPECT_GT(reasoned, 0) << "the planner never chose a side for a replayed person";
  // A regression guard, not the bar (>= 85 % lower is not met on the replays, see
  // bench/RESULTS.md): the students03 crowd makes the score swing with small changes.
  EXPECT_LT(social, reactive) << "social " << social << " vs reactive " << reactive;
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
