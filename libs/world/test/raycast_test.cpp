#include "manava/world/raycast.h"

#include <gtest/gtest.h>

#include "manava/core/error.h"
#include "manava/world/agent_model.h"
#include "manava/world/scene.h"
#include "test_scenes.h"

namespace manava::world {
namespace {

Ray ray(Vec3f o, Vec3f d) {
  Ray r;
  r.origin = o;
  r.direction = d.normalized();
  return r;
}

TEST(RayCaster, FirstHitIsNearestEntityWithExactDistance) {
  const Scene s = testing::rayScene();
  const RayCaster rc(s);
  // From x = -5 along +x: the cube's -x face is at x = -0.5, 4.5 m away.
  const RayHit h = rc.cast(ray({-5, 0, 0}, {1, 0, 0}));
  ASSERT_TRUE(h.hit());
  EXPECT_EQ(s.entity(h.entity).name, "cube");
  EXPECT_NEAR(h.t, 4.5f, 1e-4f);
}

TEST(RayCaster, RaysFromBetweenObjectsHitTheNextOne) {
  const Scene s = testing::rayScene();
  const RayCaster rc(s);
  const RayHit to_box = rc.cast(ray({0.8f, 0, 0}, {1, 0, 0}));   // box face at 1.3
  const RayHit to_ball = rc.cast(ray({2.0f, 0, 0}, {1, 0, 0}));  // sphere front at 2.8 (tessellated)
  const RayHit back = rc.cast(ray({2.0f, 0, 0}, {-1, 0, 0}));    // box back face at 1.7
  ASSERT_TRUE(to_box.hit() && to_ball.hit() && back.hit());
  EXPECT_EQ(s.entity(to_box.entity).name, "small_box");
  EXPECT_NEAR(to_box.t, 0.5f, 1e-4f);
  EXPECT_EQ(s.entity(to_ball.entity).name, "ball");
  EXPECT_NEAR(to_ball.t, 0.8f, 0.01f);  // polygonal sphere: within a few mm of the true surface
  EXPECT_EQ(s.entity(back.entity).name, "small_box");
  EXPECT_NEAR(back.t, 0.3f, 1e-4f);
}

TEST(RayCaster, MissesAndMaxDistance) {
  const Scene s = testing::rayScene();
  const RayCaster rc(s);
  EXPECT_FALSE(rc.cast(ray({-5, 0, 0}, {-1, 0, 0})).hit());
  Ray short_ray = ray({-5, 0, 0}, {1, 0, 0});
  short_ray.t_max = 4.0f;
  EXPECT_FALSE(rc.cast(short_ray).hit());
  EXPECT_FALSE(rc.cast(ray({-5, 0, 1.4f}, {1, 0, 0})).hit());  // passes between cube top and pole bottom
}

TEST(RayCaster, IgnoredEntityIsTransparent) {
  const Scene s = testing::rayScene();
  const RayCaster rc(s);
  const EntityId cube = *s.findEntity("cube");
  const RayHit h = rc.cast(ray({-5, 0, 0}, {1, 0, 0}), cube);
  ASSERT_TRUE(h.hit());
  EXPECT_EQ(s.entity(h.entity).name, "small_box");
  EXPECT_NEAR(h.t, 6.3f, 1e-4f);
}

TEST(RayCaster, BatchEqualsSingleCasts) {
  const Scene s = testing::rayScene();
  const RayCaster rc(s);
  std::vector<Ray> rays;
  for (int i = 0; i < 1000; ++i) {
    const float a = 0.0063f * static_cast<float>(i);
    rays.push_back(ray({-3, 0.1f, 0.2f}, {std::cos(a), std::sin(a), 0.3f * std::sin(3 * a)}));
  }
  std::vector<RayHit> hits(rays.size());
  rc.castBatch(rays, hits);
  int n_hit = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const RayHit one = rc.cast(rays[i]);
    EXPECT_EQ(one.entity, hits[i].entity);
    if (one.hit()) {
      EXPECT_FLOAT_EQ(one.t, hits[i].t);
      ++n_hit;
    }
  }
  EXPECT_GT(n_hit, 50);
  EXPECT_LT(n_hit, 1000);
}

TEST(RayCaster, UpdateEntityMovesItsGeometry) {
  Scene s = testing::rayScene();
  RayCaster rc(s);
  const EntityId box = *s.findEntity("small_box");
  s.setEntityPose(box, makePose(Vec3(1.5, 1.0, 0)));  // out of the x axis
  rc.updateEntity(s, box);
  const RayHit h = rc.cast(ray({0.8f, 0, 0}, {1, 0, 0}));
  ASSERT_TRUE(h.hit());
  EXPECT_EQ(s.entity(h.entity).name, "ball");
  const RayHit moved = rc.cast(ray({1.5f, 0, 0}, {0, 1, 0}));
  ASSERT_TRUE(moved.hit());
  EXPECT_EQ(s.entity(moved.entity).name, "small_box");
  EXPECT_NEAR(moved.t, 0.8f, 1e-4f);
}

// The world's two parameter structs on the params facility (strict reader, echo, range checks).
TEST(WorldParams, RayCasterAndHumanParamsReadEchoAndCheck) {
  RayCasterParams rp;
  params::readYaml(parseYamlString("curve_segments: 48\n", "raycast.yaml"), rp);
  EXPECT_EQ(rp.curve_segments, 48);
  EXPECT_EQ(rp.threads, 1);
  EXPECT_EQ(params::toJson(rp).dump(), R"({"curve_segments":48,"threads":1})");
  try {
    params::readYaml(parseYamlString("curve_segments: 2\nthread: 4\n", "raycast.yaml"), rp);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("raycast.yaml:2:1: key 'thread'"), std::string::npos) << e.what();
  }
  rp.threads = 0;
  ASSERT_EQ(params::validate(rp).size(), 1u);
  EXPECT_EQ(params::validate(rp)[0], "threads: expected an integer in [1, 256], got 0");
  // The human's stature: the same 1.0 .. 2.3 m that makeHumanModel and the scene loader accept.
  EXPECT_TRUE(params::validate(HumanParams{1.0}).empty());
  EXPECT_TRUE(params::validate(HumanParams{2.3}).empty());
  EXPECT_FALSE(params::validate(HumanParams{2.31}).empty());
  EXPECT_THROW(makeHumanModel(HumanParams{2.31}), std::invalid_argument);
  HumanParams hp;
  params::readYaml(parseYamlString("height: 1.6\n", "human.yaml"), hp);
  EXPECT_DOUBLE_EQ(hp.height, 1.6);
  EXPECT_EQ(makeHumanModel(hp)->name, makeHumanModel(HumanParams{1.6})->name);
}

}  // namespace
}  // namespace manava::world
