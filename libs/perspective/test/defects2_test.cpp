// Issue 9, defects 7 and 9: displacement on a real floor grid, the hands that reach, robots at rest.
#include <gtest/gtest.h>

#include <algorithm>

#include "manava/perspective/perspective_engine.h"
#include "manava/world/kinematics.h"
#include "test_util.h"

namespace manava::perspective {
namespace {

// Defect 7: a floor path never crosses the table. Any path from the seated human2 (north side of
// the default table) to a base south of the table goes around one of the table's corners, so it
// is at least as long as the polyline through the nearer pair of corners.
TEST(Defect7, DisplacementPathsGoAroundTheTable) {
  world::Scene s = test::dataScene("table-two-humans-pr2.yaml");
  const EntityId bottle = *s.findEntity("bottle");
  Pose X = s.entity(bottle).X_WE;
  X.translation() = Vec3(0.0, -0.33, 0.855);  // far edge of the table, seen from human2
  s.setEntityPose(bottle, X);
  PerspectiveEngine e(s);
  e.computeAll();
  const AgentId h2 = *s.findAgent("human2");
  const Aabb t = s.entityAabb(*s.findEntity("table"));
  const Vec3 start = s.agent(h2).X_WB.translation();
  const auto cands = e.displacement(h2, bottle, Ability::kReach);
  ASSERT_FALSE(cands.empty());
  int south = 0;
  for (const auto& c : cands) {
    const Vec3 b = c.X_WB.translation();
    if (b.y() >= t.min.y()) continue;
    ++south;
    double bound = 1e9;
    for (double x : {t.min.x(), t.max.x()}) {
      const Vec3 c1(x, t.max.y(), 0), c2(x, t.min.y(), 0);
      bound = std::min(
          bound, (c1 - Vec3(start.x(), start.y(), 0)).norm() + (c2 - c1).norm() + (Vec3(b.x(), b.y(), 0) - c2).norm());
    }
    EXPECT_GE(c.path_length, bound - 0.15) << "base " << b.transpose();  // 0.15: floor-cell rounding
  }
  (void)south;
}

// Defect 7: the thesis S7 right human reaches the black tape by moving (it was No_Possible_Known:
// goal cells had to lie 0.3–0.4 m outside the table's box even where the full-body check passed).
TEST(Defect7, S7RightHumanReachesTheBlackTapeByDisplacement) {
  const world::Scene s = test::dataScene("s7-fig4.13-two-humans-pr2-tapes.yaml");
  PerspectiveEngine e(s);
  e.computeAll();
  const LeastEffort d =
      e.leastEffortWithDisplacement(*s.findAgent("human_right"), *s.findEntity("black_tape"), Ability::kReach);
  EXPECT_LE(d.effort, Effort::kDisplacement) << d.state;
}

// Defect 9: every hand that reaches is reported, the nearest first. A can on the PR2's left.
TEST(Defect9, HandsThatReachNearestFirst) {
  const world::Scene s = test::sceneFromText(R"(
name: can-left
workspace: {min: [-1.5, -1.5, 0.0], max: [1.5, 1.5, 2.5], cell: 0.05}
objects:
  - {id: table, type: furniture, shape: {box: [1.2, 0.8, 0.73]}, pose: {xyz: [0, 0, 0.365]}}
  - {id: can, type: object, shape: {cylinder: {radius: 0.033, height: 0.12}}, pose: {xyz: [-0.5, 0.3, 0.79]}}
agents:
  - {id: pr2, type: robot, model: pr2, posture: rest, pose: {xyz: [-0.95, 0, 0]}, joints: {torso_lift: 0.1}}
)");
  PerspectiveEngine e(s);
  e.computeAll();
  const AgentId r(0);
  const LeastEffort& le = e.leastEffort(r, *s.findEntity("can"), Ability::kReach);
  ASSERT_LT(le.effort, Effort::kDisplacement);
  ASSERT_FALSE(le.hands.empty());
  EXPECT_EQ(le.hand, le.hands.front());
  // Independent: distances from the shoulders (current posture) to the can's centre.
  const world::Agent& a = s.agent(r);
  const Vec3 can = s.entityAabb(*s.findEntity("can")).center();
  std::vector<double> dist;
  for (const world::Arm& arm : a.model->semantics.arms)
    dist.push_back((a.X_WL[static_cast<std::size_t>(arm.shoulder_link)].translation() - can).norm());
  const int nearest = static_cast<int>(std::min_element(dist.begin(), dist.end()) - dist.begin());
  EXPECT_EQ(a.model->semantics.arms[static_cast<std::size_t>(le.hand)].side, "left");
  EXPECT_EQ(le.hand, nearest);
}

// Defect 9: the bundled scenes' PR2 rests with its arms tucked, none of its links over the table.
TEST(Defect9, RobotRestPostureKeepsTheArmsOffTheTable) {
  const world::Scene s = test::dataScene("table-two-humans-pr2.yaml");
  const world::Agent& a = s.agent(*s.findAgent("pr2"));
  EXPECT_EQ(a.posture, "rest");
  const Aabb t = s.entityAabb(*s.findEntity("table"));
  for (const world::Arm& arm : a.model->semantics.arms) {
    const Vec3 p = a.X_WL[static_cast<std::size_t>(arm.hand_link)].translation();
    EXPECT_LT(p.x(), t.min.x()) << arm.side << " hand over the table";
  }
}

}  // namespace
}  // namespace manava::perspective
