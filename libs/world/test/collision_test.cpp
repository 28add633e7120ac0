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
  EXPECT_TRUE(cw.entitiesCollide(id("table"), id("cube")));     // resting contact counts
  EXPECT_TRUE(cw.entitiesCollide(id("table"), id("bottle")));   // half sunk into the top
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
