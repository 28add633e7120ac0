// A copied Scene is an independent scene: its bodies point into its own entities, not into the
// source (which may be gone). Also built with AddressSanitizer as scene_copy_asan_test, where
// reading a dangling Body::shape is a heap-use-after-free report instead of silent garbage.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "manava/world/scene_loader.h"
#include "manava_build_paths.h"  // MANAVA_DATA_DIR (generated)

#if defined(__SANITIZE_ADDRESS__)
// Only use-after-free is under test here; the libraries' process-lifetime caches are not leaks.
extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }
#endif

namespace manava::world {
namespace {

std::unique_ptr<Scene> makeScene() {
  return std::make_unique<Scene>(parseScene(R"(
name: copy
workspace: {min: [-2, -2, 0], max: [3, 2, 2.5], cell: 0.1}
objects:
  - {id: table, type: furniture, shape: {box: [1.2, 0.8, 0.75]}, pose: {xyz: [1, 0, 0.375]}}
  - {id: cup, type: object, shape: {cylinder: {radius: 0.04, height: 0.1}}, pose: {xyz: [1, 0.1, 0.8]}}
  - {id: ball, type: object, shape: {sphere: {radius: 0.1}}, pose: {xyz: [1.3, -0.2, 0.85]}}
agents:
  - {id: alice, type: human, height: 1.7, pose: {xyz: [0, 0, 0]}, posture: standing}
)",
                                            "copy.yaml", MANAVA_DATA_DIR "/scenes"));
}

// Bounds of every body, read through Body::shape (the pointer under test).
std::vector<Aabb> bodyBounds(const Scene& s) {
  std::vector<Aabb> out;
  for (const Body& b : s.bodies()) out.push_back(shapeAabb(*b.shape, b.X_WG));
  return out;
}

void expectOwnBodies(const Scene& s) {
  for (std::size_t i = 0; i < s.entities().size(); ++i) {
    const EntityId id(static_cast<EntityId::value_type>(i));
    const auto [first, count] = s.bodyRange(id);
    const Entity& e = s.entity(id);
    for (std::size_t k = first; k < first + count; ++k) {
      if (e.kind == EntityKind::Agent) continue;  // agent shapes live in the shared, immutable model
      EXPECT_EQ(s.bodies()[k].shape, &e.shape) << e.name;
    }
  }
}

void expectSameBounds(const std::vector<Aabb>& a, const std::vector<Aabb>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(a[i].min.isApprox(b[i].min, 1e-12)) << i;
    EXPECT_TRUE(a[i].max.isApprox(b[i].max, 1e-12)) << i;
  }
}

TEST(SceneCopy, CopyOutlivesItsSource) {
  auto src = makeScene();
  const std::vector<Aabb> before = bodyBounds(*src);
  Scene copy(*src);
  src.reset();  // frees the source's entities: a shallow copy's shapes would now dangle
  expectOwnBodies(copy);
  expectSameBounds(bodyBounds(copy), before);
}

TEST(SceneCopy, AssignmentOutlivesItsSourceAndSelfAssignmentIsHarmless) {
  auto src = makeScene();
  const std::vector<Aabb> before = bodyBounds(*src);
  Scene copy;
  copy = *src;
  src.reset();
  expectOwnBodies(copy);
  expectSameBounds(bodyBounds(copy), before);
  Scene& alias = copy;
  copy = alias;
  expectOwnBodies(copy);
  expectSameBounds(bodyBounds(copy), before);
}

TEST(SceneCopy, CopyIsIndependentAndKeepsEveryField) {
  auto src = makeScene();
  src->setEntityPose(*src->findEntity("cup"), makePose(Vec3(0.9, 0.0, 0.8)));
  const Scene copy(*src);
  EXPECT_EQ(copy.name, src->name);
  EXPECT_EQ(copy.source, src->source);
  EXPECT_TRUE(copy.workspace.min.isApprox(src->workspace.min));
  EXPECT_DOUBLE_EQ(copy.workspace.cell, src->workspace.cell);
  ASSERT_EQ(copy.entities().size(), src->entities().size());
  ASSERT_EQ(copy.agents().size(), src->agents().size());
  for (std::size_t i = 0; i < copy.entities().size(); ++i) {
    const EntityId id(static_cast<EntityId::value_type>(i));
    EXPECT_EQ(copy.entity(id).name, src->entity(id).name);
    EXPECT_TRUE(copy.entity(id).X_WE.isApprox(src->entity(id).X_WE));
    EXPECT_EQ(copy.revision(id), src->revision(id));
    EXPECT_EQ(copy.bodyRange(id), src->bodyRange(id));
  }
  EXPECT_EQ(copy.agents()[0].q, src->agents()[0].q);
  ASSERT_EQ(copy.bodies().size(), src->bodies().size());
  for (std::size_t k = 0; k < copy.bodies().size(); ++k) {
    EXPECT_TRUE(copy.bodies()[k].X_WG.isApprox(src->bodies()[k].X_WG));
  }

  // Moving the source's cup changes neither the copy's pose, revision nor bodies.
  const EntityId cup = *src->findEntity("cup");
  const std::vector<Aabb> copy_before = bodyBounds(copy);
  src->setEntityPose(cup, makePose(Vec3(1.4, 0.3, 0.8)));
  EXPECT_EQ(copy.revision(cup), src->revision(cup) - 1);
  expectSameBounds(bodyBounds(copy), copy_before);
}

TEST(SceneRevisions, ChangedSinceListsExactlyTheMutatedEntities) {
  auto s = makeScene();
  const std::vector<std::uint64_t> snap = s->revisions();
  EXPECT_TRUE(s->changedSince(snap).empty());
  const EntityId cup = *s->findEntity("cup");
  const AgentId alice = *s->findAgent("alice");
  s->setEntityPose(cup, makePose(Vec3(1.1, 0.1, 0.8)));
  s->setAgentJoint(alice, "waist_yaw", 0.2);
  const std::vector<EntityId> changed = s->changedSince(snap);
  ASSERT_EQ(changed.size(), 2u);
  EXPECT_EQ(changed[0], cup);
  EXPECT_EQ(changed[1], s->agent(alice).entity);
  // Brute force: exactly the entities whose revision moved.
  for (std::size_t i = 0; i < s->entities().size(); ++i) {
    const EntityId id(static_cast<EntityId::value_type>(i));
    const bool listed = std::find(changed.begin(), changed.end(), id) != changed.end();
    EXPECT_EQ(listed, s->revision(id) != snap[i]) << s->entity(id).name;
  }
}

TEST(SceneCopy, MoveKeepsBodiesValid) {
  auto src = makeScene();
  const std::vector<Aabb> before = bodyBounds(*src);
  Scene moved(std::move(*src));
  src.reset();
  expectOwnBodies(moved);
  expectSameBounds(bodyBounds(moved), before);
}

}  // namespace
}  // namespace manava::world
