// Thesis scenarios rebuilt in data/scenes (spec ch04-05 §5): the results the thesis reports.
#include <gtest/gtest.h>

#include "manava/perspective/map_algebra.h"
#include "manava/perspective/perspective_engine.h"
#include "manava/world/collision.h"
#include "manava/world/kinematics.h"
#include "test_util.h"

namespace manava::perspective {
namespace {

AgentId agentNamed(const world::Scene& s, const std::string& n) { return *s.findAgent(n); }

// S1 (Fig. 4.8): face to face across the table, no common Arm-effort reach; leaning opens one.
TEST(ScenarioS1, NoCommonArmReachButCommonArmTorsoRegion) {
  const world::Scene s = test::dataScene("s1-fig4.2-human-hrp2-table.yaml");
  PerspectiveEngine e(s);
  e.computeAll();
  const AgentId h = agentNamed(s, "human"), r = agentNamed(s, "hrp2");
  const Bitset arm = e.map(h, Ability::kReach, Effort::kLimb) & e.map(r, Ability::kReach, Effort::kLimb);
  EXPECT_EQ(arm.count(), 0u);
  const Bitset torso = e.map(h, Ability::kReach, Effort::kLimbTorso) & e.map(r, Ability::kReach, Effort::kLimbTorso);
  EXPECT_GT(torso.count(), 0u);
  // Leaning reaches more table top (Fig. 4.8c).
  EXPECT_GT(onSupport(e.map(h, Ability::kReach, Effort::kLimbTorso), e.grid()).count(),
            onSupport(e.map(h, Ability::kReach, Effort::kLimb), e.grid()).count());
}

// S2 (Fig. 4.9): turning the head shows strictly more.
TEST(ScenarioS2, HeadEffortSeesStrictlyMore) {
  const world::Scene s = test::dataScene("s2-fig4.9-human-right.yaml");
  PerspectiveEngine e(s);
  e.computeAll();
  const AgentId h = agentNamed(s, "human");
  const Bitset& now = e.map(h, Ability::kSee, Effort::kNone);
  const Bitset& head = e.map(h, Ability::kSee, Effort::kLimb);
  EXPECT_TRUE(now.isSubsetOf(head));
  EXPECT_GT(head.count(), now.count());
}

// S6 (Fig. 4.11): closer to the edge, the lean stops earlier and reaches less of the table.
TEST(ScenarioS6, CloserHumanReachesLessTable) {
  const world::Scene s = test::dataScene("s6-fig4.11-near-far-humans.yaml");
  PerspectiveEngine e(s);
  e.computeAll();
  const EntityId table = *s.findEntity("table");
  const Bitset& top = e.grid().supportCellsOf(table);
  const AgentId close = agentNamed(s, "human_close"), far = agentNamed(s, "human_far");
  const auto leanOf = [&](AgentId a) {
    for (const VirtualState& vs : e.agent(a).states)
      if (vs.spec->code == "L_T" && vs.spec->ability == Ability::kReach) return vs.lean_rad;
    return 0.0;
  };
  EXPECT_LT(leanOf(close), leanOf(far));
  EXPECT_LT(top.countAnd(e.map(close, Ability::kReach, Effort::kLimbTorso)),
            top.countAnd(e.map(far, Ability::kReach, Effort::kLimbTorso)));
}

// S7 (Fig. 4.13/4.14): least efforts of the two humans for the two tapes.
TEST(ScenarioS7, LeastEffortsForTheTapes) {
  const world::Scene s = test::dataScene("s7-fig4.13-two-humans-pr2-tapes.yaml");
  PerspectiveEngine e(s);
  e.computeAll();
  const LeastEffort& see = e.leastEffort(agentNamed(s, "human_right"), *s.findEntity("small_tape"), Ability::kSee);
  EXPECT_EQ(see.effort, Effort::kWholeBody) << "state " << see.state;
  ASSERT_FALSE(see.actions.empty());
  EXPECT_EQ(see.actions.front(), "stand_up");
  // Behind the box: the box is what hides it at lower efforts.
  ASSERT_FALSE(see.blockers.empty());
  EXPECT_EQ(see.blockers.front(), *s.findEntity("box"));
  const LeastEffort& reach = e.leastEffort(agentNamed(s, "human_middle"), *s.findEntity("black_tape"), Ability::kReach);
  EXPECT_EQ(reach.effort, Effort::kLimbTorso) << "state " << reach.state;
  EXPECT_NE(std::find(reach.actions.begin(), reach.actions.end(), "lean_forward"), reach.actions.end());
}

// S8 (Fig. 4.15/4.16): from the sofa, only moving reaches the toy.
TEST(ScenarioS8, SofaHumanNeedsDisplacement) {
  const world::Scene s = test::dataScene("s8-fig4.15-sofa-displacement.yaml");
  PerspectiveEngine e(s);
  e.computeAll();
  const AgentId h = agentNamed(s, "human");
  const EntityId toy = *s.findEntity("toy");
  EXPECT_EQ(e.leastEffort(h, toy, Ability::kReach).effort, Effort::kNoPossibleKnown);
  const LeastEffort d = e.leastEffortWithDisplacement(h, toy, Ability::kReach);
  EXPECT_EQ(d.effort, Effort::kDisplacement);
  ASSERT_TRUE(d.displaced_base.has_value());
  const auto cands = e.displacement(h, toy, Ability::kReach);
  ASSERT_FALSE(cands.empty());
  for (std::size_t i = 1; i < cands.size(); ++i) EXPECT_LE(cands[i - 1].path_length, cands[i].path_length);
  // Every candidate is within arm + torso length of the toy.
  for (const auto& c : cands)
    EXPECT_LT((c.X_WB.translation().head<2>() - s.entityAabb(toy).center().head<2>()).norm(), 1.3);
}

// A mobile robot that cannot lean (the PR2 of the default scene): the box is out of its arm's reach
// from where it stands, so it must drive; displacement finds collision-free base poses, turning the
// base to bring a shoulder within arm length, with a floor path from where it is.
TEST(Displacement, MobileRobotThatCannotLeanDrivesToReach) {
  const world::Scene s = test::dataScene("table-two-humans-pr2.yaml");
  PerspectiveEngine e(s);
  e.computeAll();
  const AgentId pr2 = agentNamed(s, "pr2");
  const EntityId box = *s.findEntity("box");
  ASSERT_LT(s.agent(pr2).model->semantics.torso_lean, 0);
  EXPECT_EQ(e.leastEffort(pr2, box, Ability::kReach).effort, Effort::kNoPossibleKnown);
  const LeastEffort d = e.leastEffortWithDisplacement(pr2, box, Ability::kReach);
  EXPECT_EQ(d.effort, Effort::kDisplacement);
  EXPECT_EQ(d.actions, std::vector<std::string>{"move_to"});
  ASSERT_TRUE(d.displaced_base.has_value());
  const auto cands = e.displacement(pr2, box, Ability::kReach);
  ASSERT_FALSE(cands.empty());
  for (std::size_t i = 1; i < cands.size(); ++i) EXPECT_LE(cands[i - 1].path_length, cands[i].path_length);
  world::CollisionWorld cw(s);
  const world::Agent& a = s.agent(pr2);
  const Aabb b = s.entityAabb(box);
  for (const auto& c : cands) {
    EXPECT_EQ(c.lean_rad, 0.0);
    EXPECT_GT(c.path_length, 0.0);
    std::vector<Pose> X_WL;
    world::forwardKinematics(a.model->kinematics, c.X_WB, a.q, X_WL);
    EXPECT_FALSE(cw.agentCollides(s, pr2, X_WL));
    // Some shoulder is within arm length of the box.
    double best = 1e9;
    for (const world::Arm& arm : a.model->semantics.arms) {
      const Vec3 sh = X_WL[static_cast<std::size_t>(arm.shoulder_link)].translation();
      best = std::min(best, (sh.cwiseMax(b.min).cwiseMin(b.max) - sh).norm() - arm.reach_length);
    }
    EXPECT_LE(best, 1e-9);
  }
}

}  // namespace
}  // namespace manava::perspective
