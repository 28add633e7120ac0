#include "manava/world/collision.h"

#include <gtest/gtest.h>

#include "manava/world/scene.h"
#include "test_scenes.h"

namespace manava::world {
namespace {

Scene stackScene() {
  // A cube on a table (touching), a ball 0.5 m above, a bottle inside the table top (colliding).
  return testing::sceneFromText(R"(
name: stack
objects:
  - {id: table, type: furniture, shape: {box: [1, 1, 0.7]}, pose: {xyz: [0, 0, 0.35]}}
  - {id: cube, type: object, shape: {box: [0.2, 0.2, 0.2]}, pose: {xyz: [0, 0, 0.8]}}
  - {id: ball, type: object, shape: {sphere: {radius: 0.1}}, pose: {xyz: [0, 0, 1.5]}}
  - {id: bottle, type: object, shape: {cylinder: {radius: 0.03, height: 0.2}}, pose: {xyz: [0.4, 0.4, 0.7]}}
  - {id: far_box, type: object, shape: {box: [0.2, 0.2, 0.2]}, pose: {xyz: [3, 0, 0.1]}}
)");
}

TEST(CollisionWorld, KnownCollidingAndFreePairs) {
  const Scene s = stackScene();
  const CollisionWorld cw(s);
  auto id = [&](const char* n) { return *s.findEntity(n); };
  EXPECT_TRUE(cw.entitiesCollide(id("table"), id("cube")));    // resting contact counts
  EXPECT_TRUE(cw.entitiesCollide(id("table"), id("bottle")));  // half sunk into the top
  EXPECT_FALSE(cw.entitiesCollide(id("cube"), id("ball")));
  EXPECT_FALSE(cw.entitiesCollide(id("table"), id("far_box")));
  const auto pairs = cw.allContacts();
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0], std::make_pair(id("table"), id("cube")));
  EXPECT_EQ(pairs[1], std::make_pair(id("table"), id("bottle")));
}

TEST(CollisionWorld, DistanceBetweenSeparatedEntities) {
  const Scene s = stackScene();
  const CollisionWorld cw(s);
  // Ball bottom at 1.4, cube top at 0.9: 0.5 m apart.
  EXPECT_NEAR(cw.distance(*s.findEntity("cube"), *s.findEntity("ball")), 0.5, 1e-6);
  EXPECT_DOUBLE_EQ(cw.distance(*s.findEntity("table"), *s.findEntity("cube")), 0.0);
}

TEST(CollisionWorld, UpdateAfterMove) {
  Scene s = stackScene();
  CollisionWorld cw(s);
  const EntityId ball = *s.findEntity("ball"), cube = *s.findEntity("cube");
  s.setEntityPose(ball, makePose(Vec3(0, 0, 0.95)));
  cw.updateEntity(s, ball);
  EXPECT_TRUE(cw.entitiesCollide(ball, cube));
  EXPECT_EQ(cw.allContacts().size(), 3u);
}

}  // namespace
}  // namespace manava::world

namespace manava::world {
namespace {

TEST(CollisionWorld, SeatedHumanLeaningIntoTheTableHitsItWithTheUpperTorso) {
  // Seated 0.35 m from the table edge (table top at 0.73 m): upright the upper torso is clear, leaning
  // forward 80 degrees brings the chest down onto the table top.
  Scene s = testing::sceneFromText(R"(
name: lean
objects:
  - {id: table, type: furniture, shape: {box: [1.2, 0.8, 0.73]}, pose: {xyz: [0, 0, 0.365]}}
agents:
  - {id: h, type: human, posture: sitting, height: 1.75, pose: {xyz: [0.95, 0, 0], rpy: [0, 0, 180]}}
)");
  const CollisionWorld cw(s);
  const AgentId h(0);
  const Agent& a = s.agent(h);
  const auto& upper = a.model->semantics.upper_torso_links;
  EXPECT_FALSE(cw.agentCollides(s, h, a.X_WL, upper));
  Eigen::VectorXd q = a.q;
  const auto& kin = a.model->kinematics;
  q[kin.joints[kin.jointIndex("waist_pitch")].q_index] = deg2rad(60);
  std::vector<Pose> X;
  forwardKinematics(kin, a.X_WB, q, X);
  const auto contacts = cw.agentContacts(s, h, X, upper);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(s.entity(contacts[0]).name, "table");
  // The agent's own body never counts as an obstacle, and an ignored entity is absent.
  EXPECT_FALSE(cw.agentCollides(s, h, X, upper, CollisionRequest{{*s.findEntity("table")}, false}));
}

TEST(CollisionWorld, SelfCollisionWhenAHandIsPushedIntoTheTorso) {
  Scene s = testing::sceneFromText(R"(
name: self
agents:
  - {id: h, type: human, posture: standing, height: 1.75, pose: {xyz: [0, 0, 0]}}
)");
  const CollisionWorld cw(s);
  const Agent& a = s.agent(AgentId(0));
  EXPECT_FALSE(cw.selfCollides(s, AgentId(0), a.X_WL));  // the reference posture is allowed
  // Bend the right elbow fully and swing the upper arm across the chest.
  const auto& kin = a.model->kinematics;
  Eigen::VectorXd q = a.q;
  auto set = [&](const char* j, double deg) {
    const int idx = kin.jointIndex(j);
    ASSERT_GE(idx, 0) << j;
    q[kin.joints[idx].q_index] = std::clamp(deg2rad(deg), kin.joints[idx].lower, kin.joints[idx].upper);
  };
  set("r_shoulder_yaw", 90);
  set("r_shoulder_pitch", -90);
  set("r_elbow", 140);
  std::vector<Pose> X;
  forwardKinematics(kin, a.X_WB, q, X);
  EXPECT_TRUE(cw.selfCollides(s, AgentId(0), X));
}

// Segments joined through a link without geometry (the LWR-like arm of jido.urdf: arm_2_link and
// arm_4_link around the elbow frame arm_3_link) are adjacent, so bending the elbow within its
// limits is no self-collision; the gripper folded back onto the base still is.
TEST(CollisionWorld, ElbowBendIsNoSelfCollisionButTheHandInTheBaseIs) {
  Scene s = testing::sceneFromText(R"(
name: jido-self
agents:
  - {id: jido, type: robot, model: jido, pose: {xyz: [0, 0, 0]}}
)");
  const CollisionWorld cw(s);
  const Agent& a = s.agent(AgentId(0));
  const auto& kin = a.model->kinematics;
  auto pose = [&](std::initializer_list<std::pair<const char*, double>> joints) {
    Eigen::VectorXd q = a.q;
    for (const auto& [j, deg] : joints) q[kin.joints[kin.jointIndex(j)].q_index] = deg2rad(deg);
    std::vector<Pose> X;
    forwardKinematics(kin, a.X_WB, q, X);
    return X;
  };
  EXPECT_FALSE(cw.selfCollides(s, AgentId(0), a.X_WL));
  EXPECT_FALSE(cw.selfCollides(s, AgentId(0), pose({{"arm_4", 110}})));
  EXPECT_FALSE(cw.selfCollides(s, AgentId(0), pose({{"arm_2", 60}, {"arm_4", 110}})));
  // Upper arm pitched back and down by 120°, the forearm straight down: it sinks into the
  // base box behind the arm mount (not adjacent to any arm link).
  EXPECT_TRUE(cw.selfCollides(s, AgentId(0), pose({{"arm_2", -120}, {"arm_4", -60}})));
}

}  // namespace
}  // namespace manava::world
