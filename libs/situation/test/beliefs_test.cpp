// Theory of mind: each agent's beliefs come from what it perceives (No_Effort sight, hand contact).
// Sally-Anne: while human2 looks away, human1 moves the tape from the table into the box.
#include <gtest/gtest.h>

#include "manava/perspective/perspective_engine.h"
#include "manava/situation/scenarios.h"
#include "test_util.h"

namespace manava::situation {
namespace {

TEST(Beliefs, SallyAnneHuman2StillBelievesTheTapeIsOnTheTable) {
  const Scenario s = sallyAnneScenario();
  const auto r = testing::replay(s.scene_yaml, s.stream_jsonl, true);
  const FactStore& st = r->sa->store();
  // The robot knows where the tape is.
  EXPECT_EQ(
      testing::factSet(st, {"isOn", "isIn", "isInHandOf", "isFloating"}).count("isIn(grey_tape, box)=lyingInside"), 1u);
  EXPECT_EQ(testing::valueOf(st, "grey_tape", "isOn", "box"), "true");
  // human2 saw it on the table before turning away; the belief is stale since then.
  const Fact* b = st.find(FactKey{"human2", "grey_tape", "isOn", "table", ""});
  ASSERT_NE(b, nullptr);
  EXPECT_TRUE(b->stale);
  EXPECT_LE(b->last_seen, s.marks.at("turn_end"));
  EXPECT_GE(b->last_seen, 0.0);
  // human1 did it and knows.
  EXPECT_EQ(testing::factSet(st, {"isOn", "isIn"}, "human1").count("isIn(grey_tape, box)=lyingInside"), 1u);
  // Exactly one divergence, naming that pair.
  const auto d = r->sa->divergences();
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].agent, "human2");
  EXPECT_EQ(d[0].subject, "grey_tape");
  EXPECT_EQ(d[0].fact, "isOn(grey_tape, table)");
  EXPECT_EQ(d[0].believed, (std::vector<std::string>{"isOn(grey_tape, table)"}));
  EXPECT_EQ(std::set<std::string>(d[0].actual.begin(), d[0].actual.end()),
            (std::set<std::string>{"isIn(grey_tape, box)=lyingInside", "isOn(grey_tape, box)"}));
  EXPECT_DOUBLE_EQ(d[0].last_seen, b->last_seen);
}

/// The same stream with human2 watching throughout: no false belief.
TEST(Beliefs, SallyAnneWithHuman2WatchingHasNoDivergence) {
  const Scenario s = sallyAnneScenario();
  world::Scene scene = testing::sceneFromText(s.scene_yaml);
  auto frames = world::parseWorldStream(s.stream_jsonl, "s.jsonl");
  SituationAssessor sa(scene);
  sa.start(0.0);
  for (auto& f : frames) {
    f.poses.erase("human2");
    sa.step(f, "s.jsonl");
  }
  EXPECT_TRUE(sa.divergences().empty()) << sa.divergences().front().agent << " " << sa.divergences().front().fact;
  EXPECT_EQ(testing::factSet(sa.store(), {"isIn"}, "human2").count("isIn(grey_tape, box)=lyingInside"), 1u);
}

TEST(Abilities, VisibleAndReachableFactsCarryTheEnginesLeastEffort) {
  world::Scene scene = world::loadScene(world::defaultScenePath());
  SituationAssessor sa(scene);
  sa.start(0.0);
  const auto& eng = *sa.engine();
  int checked = 0;
  for (EntityId o : eng.objects()) {
    for (std::size_t a = 0; a < scene.agents().size(); ++a) {
      const AgentId id(static_cast<AgentId::value_type>(a));
      const auto& ls = eng.leastEffort(id, o, perspective::Ability::kSee);
      const std::string v = testing::valueOf(sa.store(), scene.entity(o).name, "isVisibleBy", scene.agent(id).name);
      if (ls.effort <= perspective::Effort::kWholeBody) {
        EXPECT_EQ(v, eng.hierarchy().name(perspective::Ability::kSee, ls.effort));
        ++checked;
      } else {
        EXPECT_EQ(v, "");
      }
      const auto& lr = eng.leastEffort(id, o, perspective::Ability::kReach);
      if (lr.effort <= perspective::Effort::kWholeBody && lr.hand >= 0) {
        const std::string part = scene.agent(id).model->semantics.arms[lr.hand].side + "_hand";
        EXPECT_EQ(testing::valueOf(sa.store(), scene.entity(o).name, "isReachableBy", scene.agent(id).name, part),
                  eng.hierarchy().name(perspective::Ability::kReach, lr.effort));
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 4);
}

}  // namespace
}  // namespace manava::situation
