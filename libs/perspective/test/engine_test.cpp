// Engine properties: ordered occluders and obstructors, monotonicity in effort, removing an
// occluder never hides anything, incremental update equals a full recompute after random edits.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "manava/core/random.h"
#include "manava/perspective/perspective_engine.h"
#include "test_util.h"

namespace manava::perspective {
namespace {

int seeIndex(const AgentPerspective& ap, const std::string& code) {
  for (std::size_t k = 0; k < ap.see_states.size(); ++k)
    if (ap.states[static_cast<std::size_t>(ap.see_states[k])].spec->code == code) return static_cast<int>(k);
  return -1;
}
int reachIndex(const AgentPerspective& ap, const std::string& code) {
  for (std::size_t k = 0; k < ap.reach_states.size(); ++k)
    if (ap.states[static_cast<std::size_t>(ap.reach_states[k])].spec->code == code) return static_cast<int>(k);
  return -1;
}

TEST(Occluders, OrderedFromTheEye) {
  const world::Scene s = test::sceneFromText(R"(
name: walls
workspace: {min: [-1.5, -1.5, 0.0], max: [1.5, 1.5, 2.5], cell: 0.05}
objects:
  - {id: far_wall, type: object, shape: {box: [0.05, 2.0, 1.6]}, pose: {xyz: [0.3, 0, 1.6]}}
  - {id: near_wall, type: object, shape: {box: [0.05, 0.6, 0.6]}, pose: {xyz: [-0.4, 0, 1.6]}}
  - {id: target, type: object, shape: {box: [0.1, 0.1, 0.1]}, pose: {xyz: [0.9, 0, 1.6]}}
agents:
  - {id: h, type: human, posture: standing, height: 1.75, pose: {xyz: [-1.0, 0, 0]}}
)");
  PerspectiveEngine e(s);
  e.computeAll();
  const AgentPerspective& ap = e.agent(AgentId(0));
  const int c = seeIndex(ap, "C");
  ASSERT_GE(c, 0);
  const ObjectSee& t = ap.see[static_cast<std::size_t>(c)].objects[s.findEntity("target")->value()];
  EXPECT_EQ(t.status, SeeStatus::kOccluded);
  ASSERT_EQ(t.occluders.size(), 2u);
  EXPECT_EQ(t.occluders[0], *s.findEntity("near_wall"));
  EXPECT_EQ(t.occluders[1], *s.findEntity("far_wall"));
  // The near wall is visible, the far wall partly (it is larger than the near one).
  EXPECT_EQ(ap.see[static_cast<std::size_t>(c)].objects[s.findEntity("near_wall")->value()].status,
            SeeStatus::kVisible);
  EXPECT_EQ(ap.see[static_cast<std::size_t>(c)].objects[s.findEntity("far_wall")->value()].status, SeeStatus::kVisible);
  EXPECT_LT(ap.see[static_cast<std::size_t>(c)].objects[s.findEntity("far_wall")->value()].score, 1.0);
}

TEST(Obstructors, OrderedFromTheShoulder) {
  // Standing human facing +x; right shoulder at about y = -0.227, z = 1.43 (1.75 m stature).
  const world::Scene s = test::sceneFromText(R"(
name: reach-walls
workspace: {min: [-1.5, -1.5, 0.0], max: [1.5, 1.5, 2.5], cell: 0.05}
objects:
  - {id: far_plate, type: object, shape: {box: [0.05, 0.6, 0.6]}, pose: {xyz: [0.33, -0.23, 1.43]}}
  - {id: near_plate, type: object, shape: {box: [0.05, 0.4, 0.4]}, pose: {xyz: [0.18, -0.23, 1.43]}}
  - {id: target, type: object, shape: {box: [0.06, 0.06, 0.06]}, pose: {xyz: [0.5, -0.23, 1.43]}}
agents:
  - {id: h, type: human, posture: standing, height: 1.75, pose: {xyz: [0, 0, 0]}}
)");
  PerspectiveEngine e(s);
  e.computeAll();
  const AgentPerspective& ap = e.agent(AgentId(0));
  const int c = reachIndex(ap, "C");
  ASSERT_GE(c, 0);
  const auto& right = ap.reach[static_cast<std::size_t>(c)].objects[0];  // arm 0 = right
  const ObjectReach& t = right[s.findEntity("target")->value()];
  EXPECT_EQ(t.status, ReachStatus::kObstructed);
  ASSERT_GE(t.obstructors.size(), 2u);
  EXPECT_EQ(t.obstructors[0], *s.findEntity("near_plate"));
  EXPECT_EQ(t.obstructors[1], *s.findEntity("far_plate"));
  EXPECT_EQ(right[s.findEntity("near_plate")->value()].status, ReachStatus::kReachable);
}

std::string randomScene(Rng& rng) {
  std::string s =
      "name: random\nworkspace: {min: [-1.5, -1.5, 0.0], max: [1.5, 1.5, 2.5], cell: 0.05}\nobjects:\n"
      "  - {id: table, type: furniture, shape: {box: [1.2, 0.8, 0.73]}, pose: {xyz: [0, 0, 0.365]}}\n";
  for (int i = 0; i < 4; ++i)
    s += fmt::format(
        "  - {{id: o{}, type: object, shape: {{box: [{:.3f}, {:.3f}, {:.3f}]}}, pose: {{xyz: [{:.3f}, {:.3f}, "
        "{:.3f}]}}}}\n",
        i, rng.uniform(0.04, 0.3), rng.uniform(0.04, 0.3), rng.uniform(0.04, 0.3), rng.uniform(-0.5, 0.5),
        rng.uniform(-0.3, 0.3), 0.73 + 0.16);
  s += "agents:\n";
  s += fmt::format(
      "  - {{id: a, type: human, posture: sitting, height: {:.2f}, pose: {{xyz: [{:.3f}, {:.3f}, 0], rpy: [0, 0, "
      "180]}}}}\n",
      rng.uniform(1.5, 1.9), rng.uniform(0.85, 1.1), rng.uniform(-0.3, 0.3));
  s += fmt::format(
      "  - {{id: b, type: human, posture: sitting, height: {:.2f}, pose: {{xyz: [{:.3f}, {:.3f}, 0], rpy: [0, 0, "
      "-90]}}}}\n",
      rng.uniform(1.5, 1.9), rng.uniform(-0.4, 0.4), rng.uniform(0.75, 1.0));
  s += "  - {id: r, type: robot, model: pr2, pose: {xyz: [-1.0, 0, 0]}}\n";
  return s;
}

TEST(Monotonicity, MoreEffortNeverSeesOrReachesLessOnRandomScenes) {
  Rng rng(7);
  for (int trial = 0; trial < 3; ++trial) {
    const world::Scene s = test::sceneFromText(randomScene(rng));
    PerspectiveEngine e(s);
    e.computeAll();
    for (const AgentPerspective& ap : e.agents()) {
      for (int L = 0; L + 1 < kMapLevels; ++L) {
        EXPECT_TRUE(
            e.map(ap.agent, Ability::kSee, Effort(L)).isSubsetOf(e.map(ap.agent, Ability::kSee, Effort(L + 1))));
        EXPECT_TRUE(
            e.map(ap.agent, Ability::kReach, Effort(L)).isSubsetOf(e.map(ap.agent, Ability::kReach, Effort(L + 1))));
      }
      // Each state map lies inside the map of its level, and head effort adds cells for a human.
      for (std::size_t k = 0; k < ap.see_states.size(); ++k)
        EXPECT_TRUE(ap.see[k].visible.isSubsetOf(
            ap.see_maps[static_cast<std::size_t>(ap.states[static_cast<std::size_t>(ap.see_states[k])].spec->level)]));
      if (s.agent(ap.agent).isHuman()) {
        EXPECT_GT(e.map(ap.agent, Ability::kSee, Effort::kLimb).count(),
                  e.map(ap.agent, Ability::kSee, Effort::kNone).count());
        EXPECT_GT(e.map(ap.agent, Ability::kReach, Effort::kLimbTorso).count(),
                  e.map(ap.agent, Ability::kReach, Effort::kLimb).count());
      }
      // Least efforts agree with the per-state verdicts (object verdicts come from rays aimed at
      // the object, maps from rays per place, so a small far object may be seen where no place ray
      // lands on its cells): seen at level L means seen in a state of level L and in none below.
      for (EntityId o : e.objects()) {
        const LeastEffort& le = e.leastEffort(ap.agent, o, Ability::kSee);
        Effort first = Effort::kNoPossibleKnown;
        for (std::size_t k = 0; k < ap.see_states.size(); ++k)
          if (ap.see[k].objects[o.value()].status == SeeStatus::kVisible)
            first = std::min(first, ap.states[static_cast<std::size_t>(ap.see_states[k])].spec->level);
        EXPECT_EQ(le.effort, first) << s.entity(o).name;
      }
    }
  }
}

TEST(Monotonicity, RemovingAnOccluderNeverHidesAPlace) {
  Rng rng(11);
  world::Scene s = test::sceneFromText(randomScene(rng));
  PerspectiveEngine before(s);
  before.computeAll();
  const EntityId o = before.objects().front();
  const Bitset old_cells = before.grid().cellsOf(o);
  std::vector<Bitset> vis;
  for (const AgentPerspective& ap : before.agents()) vis.push_back(ap.see[0].visible);
  s.setEntityPose(o, makePose(Vec3(0, 0, -10)));  // out of the workspace
  PerspectiveEngine after(s);
  after.computeAll();
  for (std::size_t a = 0; a < vis.size(); ++a) {
    Bitset expect = vis[a];
    expect.subtract(old_cells);
    // Rays are identical (same eye, no collision change for the C state); only hidden cells can appear.
    EXPECT_TRUE(expect.isSubsetOf(after.agents()[a].see[0].visible)) << "agent " << a;
  }
}

void expectSame(const PerspectiveEngine& a, const PerspectiveEngine& b) {
  ASSERT_EQ(a.grid().owners(), b.grid().owners());
  ASSERT_EQ(a.agents().size(), b.agents().size());
  for (std::size_t i = 0; i < a.agents().size(); ++i) {
    const AgentPerspective& x = a.agents()[i];
    const AgentPerspective& y = b.agents()[i];
    ASSERT_EQ(x.states.size(), y.states.size());
    for (std::size_t k = 0; k < x.see.size(); ++k) {
      EXPECT_TRUE(x.see[k].visible == y.see[k].visible) << "agent " << i << " see " << k;
      EXPECT_TRUE(x.see[k].occluded == y.see[k].occluded);
      for (std::size_t e = 0; e < x.see[k].objects.size(); ++e) {
        EXPECT_EQ(x.see[k].objects[e].status, y.see[k].objects[e].status);
        EXPECT_EQ(x.see[k].objects[e].occluders, y.see[k].objects[e].occluders);
        EXPECT_EQ(x.see[k].objects[e].visible_cells, y.see[k].objects[e].visible_cells);
        EXPECT_EQ(x.see[k].objects[e].score, y.see[k].objects[e].score);
        EXPECT_EQ(x.see[k].objects[e].fov_fraction, y.see[k].objects[e].fov_fraction);
      }
    }
    for (std::size_t k = 0; k < x.reach.size(); ++k)
      for (std::size_t h = 0; h < x.reach[k].reachable.size(); ++h) {
        EXPECT_TRUE(x.reach[k].reachable[h] == y.reach[k].reachable[h]) << "agent " << i << " reach " << k;
        EXPECT_TRUE(x.reach[k].obstructed[h] == y.reach[k].obstructed[h]);
        for (std::size_t e = 0; e < x.reach[k].objects[h].size(); ++e) {
          EXPECT_EQ(x.reach[k].objects[h][e].obstructors, y.reach[k].objects[h][e].obstructors);
          EXPECT_EQ(x.reach[k].objects[h][e].status, y.reach[k].objects[h][e].status);
          EXPECT_EQ(x.reach[k].objects[h][e].reachable_cells, y.reach[k].objects[h][e].reachable_cells);
        }
      }
    for (int L = 0; L < kMapLevels; ++L) {
      EXPECT_TRUE(x.see_maps[static_cast<std::size_t>(L)] == y.see_maps[static_cast<std::size_t>(L)]);
      EXPECT_TRUE(x.reach_maps[static_cast<std::size_t>(L)] == y.reach_maps[static_cast<std::size_t>(L)]);
    }
    for (std::size_t e = 0; e < x.least.size(); ++e)
      for (int ab = 0; ab < 2; ++ab) {
        EXPECT_EQ(x.least[e][static_cast<std::size_t>(ab)].effort, y.least[e][static_cast<std::size_t>(ab)].effort);
        EXPECT_EQ(x.least[e][static_cast<std::size_t>(ab)].state, y.least[e][static_cast<std::size_t>(ab)].state);
        EXPECT_EQ(x.least[e][static_cast<std::size_t>(ab)].blockers, y.least[e][static_cast<std::size_t>(ab)].blockers);
      }
  }
}

TEST(Incremental, EqualsFullRecomputeAfterRandomEdits) {
  Rng rng(3);
  world::Scene s = test::sceneFromText(randomScene(rng));
  PerspectiveEngine inc(s);
  inc.computeAll();
  const auto objs = inc.objects();
  for (int edit = 0; edit < 6; ++edit) {
    SceneChange ch;
    const int kind = edit % 3;
    if (kind == 0) {
      const EntityId o = objs[static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(objs.size()) - 1))];
      Pose X = s.entity(o).X_WE;
      X.translation() += Vec3(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), 0);
      s.setEntityPose(o, X);
      ch.moved_entities.push_back(o);
    } else if (kind == 1) {
      const AgentId a(static_cast<std::uint32_t>(rng.uniformInt(0, 1)));
      ASSERT_TRUE(s.setAgentJoint(a, "neck_pan", rng.uniform(-0.5, 0.5)));
      ch.head_turned.push_back(a);
    } else {
      const AgentId a(1);
      Pose X = s.agent(a).X_WB;
      X.translation() += Vec3(rng.uniform(-0.1, 0.1), rng.uniform(0.0, 0.1), 0);
      s.setAgentBase(a, X);
      ch.moved_agents.push_back(a);
    }
    inc.update(ch);
    PerspectiveEngine full(s);
    full.computeAll();
    SCOPED_TRACE(testing::Message() << "edit " << edit << " kind " << kind);
    expectSame(inc, full);
    if (HasFailure()) return;
  }
}

// A warm engine (count arrays and walks reused, cleared only where the last computation and the
// updates since touched them) must equal a fresh one after edits that move where its rays go.
TEST(Incremental, WarmComputeAllAfterUpdatesEqualsFresh) {
  Rng rng(5);
  world::Scene s = test::sceneFromText(randomScene(rng));
  PerspectiveEngine warm(s);
  warm.computeAll();
  const auto objs = warm.objects();
  for (int edit = 0; edit < 4; ++edit) {
    const EntityId o = objs[static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(objs.size()) - 1))];
    Pose X = s.entity(o).X_WE;
    X.translation() += Vec3(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), 0);
    s.setEntityPose(o, X);
    warm.update({{o}, {}, {}});
    const AgentId a(static_cast<std::uint32_t>(edit % 2));
    ASSERT_TRUE(s.setAgentJoint(a, "neck_pan", rng.uniform(-0.8, 0.8)));
    Pose B = s.agent(AgentId(1)).X_WB;
    B.translation() += Vec3(rng.uniform(-0.1, 0.1), rng.uniform(0.0, 0.1), 0);
    s.setAgentBase(AgentId(1), B);
    warm.update({{}, {AgentId(1)}, {a}});
    warm.computeAll();
    PerspectiveEngine full(s);
    full.computeAll();
    SCOPED_TRACE(testing::Message() << "edit " << edit);
    expectSame(warm, full);
    if (HasFailure()) return;
  }
}

// Object moves on the default scene through occluded and obstructed regions: behind the box, onto
// the table edge in front of the humans, into an agent's upper-torso sweep (states change), off the
// table, and back. Every update must equal a fresh full computation.
TEST(Incremental, ObjectMovesAcrossOccludedRegionsEqualFullRecompute) {
  world::Scene s = test::dataScene("table-two-humans-pr2.yaml");
  PerspectiveEngine inc(s);
  inc.computeAll();
  const EntityId tape = *s.findEntity("tape"), box = *s.findEntity("box"), bottle = *s.findEntity("bottle");
  struct Move {
    EntityId e;
    Vec3 xyz;
  };
  const std::vector<Move> moves = {
      {tape, {0.1, 0.32, 0.745}},    // right behind the box for human2
      {tape, {0.25, 0.15, 0.745}},   // behind the box for human1
      {box, {-0.1, 0.0, 0.855}},     // the box uncovers the tape, covers the bottle
      {bottle, {0.55, 0.3, 0.855}},  // at the table edge in front of human1's lean
      {bottle, {0.75, 0.3, 1.0}},    // into human1's upper-torso sweep
      {tape, {-0.5, 0.3, 0.745}},    {box, {0.1, 0.15, 0.855}},
      {bottle, {-0.3, -0.1, 0.855}}, {tape, {0.2, 0.22, 0.745}},
  };
  Rng rng(11);
  for (std::size_t m = 0; m < moves.size() + 6; ++m) {
    Move mv = m < moves.size() ? moves[m] : Move{tape, Vec3(rng.uniform(-0.55, 0.55), rng.uniform(-0.35, 0.35), 0.745)};
    Pose X = s.entity(mv.e).X_WE;
    X.translation() = mv.xyz;
    s.setEntityPose(mv.e, X);
    inc.update({{mv.e}, {}, {}});
    PerspectiveEngine full(s);
    full.computeAll();
    SCOPED_TRACE(testing::Message() << "move " << m);
    expectSame(inc, full);
    if (HasFailure()) return;
  }
}

}  // namespace
}  // namespace manava::perspective
