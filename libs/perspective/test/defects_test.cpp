// Issue 9: scenes whose answer follows from geometry alone, one per defect found in the engine.
// Every expectation is independent of the engine's own code path: object placement, line of
// sight in free space, the order of the shapes along a straight segment.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "manava/core/random.h"
#include "manava/perspective/perspective_engine.h"
#include "manava/world/kinematics.h"
#include "manava/world/shape.h"
#include "test_util.h"

namespace manava::perspective {
namespace {

EntityId id(const world::Scene& s, const char* name) { return *s.findEntity(name); }
bool contains(const std::vector<EntityId>& v, EntityId e) { return std::find(v.begin(), v.end(), e) != v.end(); }

constexpr const char* kStandingHuman =
    "  - {id: h, type: human, posture: standing, height: 1.75, pose: {xyz: [-0.55, 0, 0]}}\n";
constexpr const char* kHeader =
    "name: defect\nworkspace: {min: [-1.5, -1.5, 0.0], max: [1.5, 1.5, 2.5], cell: 0.05}\nobjects:\n";
constexpr const char* kTable =
    "  - {id: table, type: furniture, shape: {box: [0.8, 0.8, 0.7]}, pose: {xyz: [0, 0, 0.35]}}\n";
// Its top at 0.73 m lies inside a cell layer (the default scene's table): what stands on it shares
// that layer with it.
constexpr const char* kTable73 =
    "  - {id: table, type: furniture, shape: {box: [0.8, 0.8, 0.73]}, pose: {xyz: [0, 0, 0.365]}}\n";

// Defect 1: an enclosed or covered object is neither seen nor reached, its encloser named, whatever
// the order of the file.
TEST(Defect1, EnclosedAndCoveredObjectsAreNotSeenNorReachedInEitherOrder) {
  const std::string chest =
      "  - {id: chest, type: object, shape: {box: [0.3, 0.2, 0.2]}, pose: {xyz: [-0.1, 0, 0.8]}}\n";
  const std::string jewel =
      "  - {id: jewel, type: object, shape: {box: [0.04, 0.04, 0.04]}, pose: {xyz: [-0.1, 0, 0.8]}}\n";
  const std::string book =
      "  - {id: book, type: object, shape: {box: [0.3, 0.3, 0.04]}, pose: {xyz: [-0.1, 0.3, 0.72]}}\n";
  const std::string card =
      "  - {id: card, type: object, shape: {box: [0.1, 0.1, 0.01]}, pose: {xyz: [-0.1, 0.3, 0.705]}}\n";
  for (int order = 0; order < 2; ++order) {
    const std::string objs = order == 0 ? jewel + chest + card + book : chest + jewel + book + card;
    const world::Scene s = test::sceneFromText(std::string(kHeader) + kTable + objs + "agents:\n" + kStandingHuman);
    PerspectiveEngine e(s);
    e.computeAll();
    SCOPED_TRACE(order == 0 ? "inner object first" : "inner object last");
    const AgentId h(0);
    for (const auto& [inner, outer] : {std::pair{"jewel", "chest"}, std::pair{"card", "book"}}) {
      for (Ability ab : {Ability::kSee, Ability::kReach}) {
        const LeastEffort& le = e.leastEffort(h, id(s, inner), ab);
        EXPECT_EQ(le.effort, Effort::kNoPossibleKnown) << inner << " " << abilityName(ab) << " state " << le.state;
        ASSERT_FALSE(le.blockers.empty()) << inner << " " << abilityName(ab);
        EXPECT_EQ(le.blockers.front(), id(s, outer)) << inner << " " << abilityName(ab);
      }
      // The encloser itself is in view with a head turn and within a lean.
      EXPECT_LE(e.leastEffort(h, id(s, outer), Ability::kSee).effort, Effort::kLimb) << outer;
      EXPECT_LE(e.leastEffort(h, id(s, outer), Ability::kReach).effort, Effort::kLimbTorso) << outer;
    }
  }
}

/// Whether world point p lies inside the field of view of eye X_WE (shrunk by `margin` rad).
bool inFov(const world::AgentSemantics& sem, const Pose& X_WE, const Vec3& p, double margin) {
  const Vec3 v = X_WE.linear().transpose() * (p - X_WE.translation());
  if (v.x() <= 0) return false;
  const double az = std::atan2(v.y(), v.x()), el = std::atan2(v.z(), std::hypot(v.x(), v.y()));
  return std::abs(az) <= 0.5 * sem.fov_h - margin && std::abs(el) <= 0.5 * sem.fov_v - margin;
}

// Defect 2: small objects in plain view, nothing between them and the eye, are visible in every
// state whose field of view holds them (§4.3.1.2: inside the field of view never invisible).
TEST(Defect2, SmallCubesInPlainViewAreVisible) {
  // Rows 1.7, 2.1, 2.5 and 2.9 m ahead of the eye, each row at its own height and offset so no
  // cube hides another.
  std::string y = "name: cubes\nworkspace: {min: [-1.5, -1.5, 0.0], max: [2.0, 1.5, 2.5], cell: 0.05}\nobjects:\n";
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 5; ++j)
      y += fmt::format(
          "  - {{id: c{}{}, type: object, shape: {{box: [0.03, 0.03, 0.03]}}, pose: {{xyz: [{:.2f}, {:.2f}, "
          "{:.2f}]}}}}\n",
          i, j, -1.2 + 1.7 + 0.4 * i, -0.3 + 0.15 * j + 0.03 * i, 1.4 + 0.1 * i);
  y += "agents:\n  - {id: h, type: human, posture: standing, height: 1.75, pose: {xyz: [-1.2, 0, 0]}}\n";
  const world::Scene s = test::sceneFromText(y);
  PerspectiveEngine e(s);
  e.computeAll();
  const AgentPerspective& ap = e.agent(AgentId(0));
  const auto& sem = s.agent(AgentId(0)).model->semantics;
  int checked = 0;
  for (EntityId o : e.objects()) {
    const Vec3 c = s.entityAabb(o).center();
    Effort expect = Effort::kNoPossibleKnown;
    for (std::size_t k = 0; k < ap.see_states.size(); ++k) {
      const VirtualState& vs = ap.states[static_cast<std::size_t>(ap.see_states[k])];
      if (!inFov(sem, vs.X_WE, c, deg2rad(2))) continue;
      ++checked;
      EXPECT_EQ(ap.see[k].objects[o.value()].status, SeeStatus::kVisible)
          << s.entity(o).name << " in state " << vs.spec->code;
      expect = std::min(expect, vs.spec->level);
    }
    EXPECT_EQ(e.leastEffort(AgentId(0), o, Ability::kSee).effort, expect) << s.entity(o).name;
  }
  EXPECT_GT(checked, 20);
}

// Defect 3: the table an object stands on neither occludes nor obstructs it.
TEST(Defect3, SupportIsNeverAnOccluderOrObstructorOfWhatStandsOnIt) {
  const world::Scene s = test::dataScene("table-two-humans-pr2.yaml");
  PerspectiveEngine e(s);
  e.computeAll();
  const EntityId table = id(s, "table");
  for (const AgentPerspective& ap : e.agents())
    for (const char* name : {"box", "tape", "bottle"}) {
      const EntityId o = id(s, name);
      for (std::size_t k = 0; k < ap.see.size(); ++k)
        EXPECT_FALSE(contains(ap.see[k].objects[o.value()].occluders, table))
            << s.agent(ap.agent).name << " sees " << name << " in "
            << ap.states[static_cast<std::size_t>(ap.see_states[k])].spec->code;
      for (std::size_t k = 0; k < ap.reach.size(); ++k)
        for (const auto& hand : ap.reach[k].objects)
          EXPECT_FALSE(contains(hand[o.value()].obstructors, table))
              << s.agent(ap.agent).name << " reaches " << name << " in "
              << ap.states[static_cast<std::size_t>(ap.reach_states[k])].spec->code;
      for (int ab = 0; ab < 2; ++ab)
        EXPECT_FALSE(contains(ap.least[o.value()][static_cast<std::size_t>(ab)].blockers, table));
    }
}

// Defect 4: blockers in the order a straight line meets them. A key lies flat behind a tall box on
// the table: every straight line from the eye or a shoulder to it crosses the box (the segment
// passes x = 0 at z ≈ 0.8 m, inside the box's 0.7–1.1 m) and never the table.
TEST(Defect4, BlockersInTheOrderOfTheStraightLine) {
  const world::Scene s = test::sceneFromText(
      std::string(kHeader) + kTable73 +
      "  - {id: tall_box, type: object, shape: {box: [0.08, 0.4, 0.4]}, pose: {xyz: [0.0, -0.2, 0.93]}}\n"
      "  - {id: key, type: object, shape: {box: [0.04, 0.02, 0.01]}, pose: {xyz: [0.1, -0.2, 0.735]}}\n"
      "agents:\n" +
      kStandingHuman);
  PerspectiveEngine e(s);
  e.computeAll();
  const AgentPerspective& ap = e.agent(AgentId(0));
  const EntityId key = id(s, "key"), box = id(s, "tall_box"), table = id(s, "table");
  int blocked = 0;
  for (std::size_t k = 0; k < ap.reach.size(); ++k)
    for (const auto& hand : ap.reach[k].objects) {
      const ObjectReach& r = hand[key.value()];
      if (r.status != ReachStatus::kObstructed) continue;
      ++blocked;
      ASSERT_FALSE(r.obstructors.empty());
      EXPECT_EQ(r.obstructors.front(), box) << ap.states[static_cast<std::size_t>(ap.reach_states[k])].spec->code;
      EXPECT_FALSE(contains(r.obstructors, table));
    }
  EXPECT_GT(blocked, 0);
  const LeastEffort& see = e.leastEffort(AgentId(0), key, Ability::kSee);
  ASSERT_FALSE(see.blockers.empty());
  EXPECT_EQ(see.blockers.front(), box);
}

world::Scene seatedWithTable(double edge_x) {
  return test::sceneFromText(fmt::format(
      "name: lean\nworkspace: {{min: [-1.0, -1.5, 0.0], max: [2.0, 1.5, 2.5], cell: 0.05}}\nobjects:\n"
      "  - {{id: table, type: furniture, shape: {{box: [0.8, 1.2, 0.73]}}, pose: {{xyz: [{:.3f}, 0, 0.365]}}}}\n"
      "agents:\n  - {{id: h, type: human, posture: sitting, height: 1.75, pose: {{xyz: [0, 0, 0]}}}}\n",
      edge_x + 0.4));
}

// Defect 5: a seated human closer to the table leans less, and never leans into it (Fig. 4.11).
TEST(Defect5, LeanStopsAtTheTableWhateverTheGap) {
  // Front of the torso at rest (the torso link's bounds along x).
  const world::Scene probe = seatedWithTable(1.5);
  const world::Agent& a = probe.agent(AgentId(0));
  const int torso = a.model->kinematics.linkIndex("torso");
  double front = -1e9;
  for (const world::LinkGeometry& g : a.model->kinematics.links[static_cast<std::size_t>(torso)].geometry)
    front = std::max(front, world::shapeAabb(g.shape, a.X_WL[static_cast<std::size_t>(torso)] * g.X_LG).max.x());
  double prev = -1.0;
  for (double gap : {0.0, 0.03, 0.08, 0.20, 0.35}) {
    const world::Scene s = seatedWithTable(front + gap);
    PerspectiveEngine e(s);
    e.computeAll();
    const AgentPerspective& ap = e.agent(AgentId(0));
    double lean = 0;
    for (std::size_t k = 0; k < ap.reach.size(); ++k) {
      const VirtualState& vs = ap.states[static_cast<std::size_t>(ap.reach_states[k])];
      if (vs.spec->code != "L_T") continue;
      lean = vs.lean_rad;
      const Aabb t = s.entityAabb(id(s, "table"));
      for (const auto& step : vs.p_WS_steps)
        for (const Vec3& p : step)
          EXPECT_FALSE(p.x() > t.min.x() && p.z() < t.max.z()) << "gap " << gap << ": shoulder inside the table";
    }
    SCOPED_TRACE(testing::Message() << "gap " << gap);
    EXPECT_GE(lean, prev - 1e-9) << "a larger gap leans less";
    prev = lean;
  }
}

// Defect 6: a jar above the eye is seen by tilting the head up (Eq. 4.5 Tilt_Head).
TEST(Defect6, LookingUpIsAHeadEffort) {
  const std::string agents =
      "agents:\n  - {id: h, type: human, posture: standing, height: 1.75, pose: {xyz: [-0.5, 0, 0]}}\n";
  const world::Scene probe = test::sceneFromText(std::string(kHeader) + "  []\n" + agents);
  PerspectiveEngine pe(probe);
  pe.computeAll();
  const Vec3 eye = pe.agent(AgentId(0)).states.front().X_WE.translation();
  const world::Scene s = test::sceneFromText(
      std::string(kHeader) +
      fmt::format("  - {{id: jar, type: object, shape: {{cylinder: {{radius: 0.04, height: 0.12}}}}, pose: {{xyz: "
                  "[{:.3f}, {:.3f}, {:.3f}]}}}}\n",
                  eye.x() + 0.45, eye.y(), eye.z() + 0.7) +
      agents);
  PerspectiveEngine e(s);
  e.computeAll();
  EXPECT_EQ(e.leastEffort(AgentId(0), id(s, "jar"), Ability::kSee).effort, Effort::kLimb);
}

void expectSameObjects(const PerspectiveEngine& a, const PerspectiveEngine& b) {
  for (std::size_t i = 0; i < a.agents().size(); ++i) {
    const AgentPerspective& x = a.agents()[i];
    const AgentPerspective& y = b.agents()[i];
    ASSERT_EQ(x.states.size(), y.states.size());
    for (std::size_t k = 0; k < x.see.size(); ++k)
      for (std::size_t e = 0; e < x.see[k].objects.size(); ++e) {
        EXPECT_EQ(x.see[k].objects[e].status, y.see[k].objects[e].status) << "agent " << i << " see " << k;
        EXPECT_EQ(x.see[k].objects[e].occluders, y.see[k].objects[e].occluders) << "agent " << i << " see " << k;
      }
    for (std::size_t k = 0; k < x.reach.size(); ++k)
      for (std::size_t h = 0; h < x.reach[k].objects.size(); ++h)
        for (std::size_t e = 0; e < x.reach[k].objects[h].size(); ++e) {
          EXPECT_EQ(x.reach[k].objects[h][e].status, y.reach[k].objects[h][e].status)
              << "agent " << i << " reach " << k;
          EXPECT_EQ(x.reach[k].objects[h][e].obstructors, y.reach[k].objects[h][e].obstructors)
              << "agent " << i << " reach " << k << " hand " << h << " entity " << e;
        }
    for (std::size_t e = 0; e < x.least.size(); ++e)
      for (int ab = 0; ab < 2; ++ab) {
        EXPECT_EQ(x.least[e][static_cast<std::size_t>(ab)].effort, y.least[e][static_cast<std::size_t>(ab)].effort);
        EXPECT_EQ(x.least[e][static_cast<std::size_t>(ab)].blockers, y.least[e][static_cast<std::size_t>(ab)].blockers);
      }
  }
}

// Defect 8: a ring moved around (into, out of, onto) a closed box of six walls: the incremental
// update names the same obstructors and occluders as a full recomputation.
TEST(Defect8, IncrementalObstructorsInAClosedBoxEqualFull) {
  world::Scene s = test::sceneFromText(
      std::string(kHeader) + kTable73 +
      "  - {id: bottom, type: object, shape: {box: [0.3, 0.3, 0.02]}, pose: {xyz: [-0.1, 0, 0.74]}}\n"
      "  - {id: lid, type: object, shape: {box: [0.3, 0.3, 0.02]}, pose: {xyz: [-0.1, 0, 0.96]}}\n"
      "  - {id: wall_w, type: object, shape: {box: [0.02, 0.3, 0.2]}, pose: {xyz: [-0.24, 0, 0.85]}}\n"
      "  - {id: wall_e, type: object, shape: {box: [0.02, 0.3, 0.2]}, pose: {xyz: [0.04, 0, 0.85]}}\n"
      "  - {id: wall_s, type: object, shape: {box: [0.26, 0.02, 0.2]}, pose: {xyz: [-0.1, -0.14, 0.85]}}\n"
      "  - {id: wall_n, type: object, shape: {box: [0.26, 0.02, 0.2]}, pose: {xyz: [-0.1, 0.14, 0.85]}}\n"
      "  - {id: ring, type: object, shape: {cylinder: {radius: 0.03, height: 0.015}}, pose: {xyz: [-0.1, 0, 0.7575]}}\n"
      "agents:\n" +
      kStandingHuman + "  - {id: r, type: robot, model: pr2, pose: {xyz: [0.9, 0, 0], rpy: [0, 0, 180]}}\n");
  PerspectiveEngine inc(s);
  inc.computeAll();
  const EntityId ring = id(s, "ring");
  Rng rng(9);
  for (int m = 0; m < 16; ++m) {
    Pose X = s.entity(ring).X_WE;
    // Inside the box, outside it on the table, and nudges of a centimetre (no cell changes owner).
    if (m % 3 == 0)
      X.translation() = Vec3(rng.uniform(-0.18, -0.02), rng.uniform(-0.08, 0.08), 0.7575);
    else if (m % 3 == 1)
      X.translation() = Vec3(rng.uniform(-0.35, 0.35), rng.uniform(-0.35, 0.35), 0.7375);
    else
      X.translation() += Vec3(rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01), 0);
    s.setEntityPose(ring, X);
    inc.update({{ring}, {}, {}});
    PerspectiveEngine full(s);
    full.computeAll();
    SCOPED_TRACE(testing::Message() << "move " << m);
    expectSameObjects(inc, full);
    if (HasFailure()) return;
  }
}

}  // namespace
}  // namespace manava::perspective
