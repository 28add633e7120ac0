// Object property database: grasps (collision-free, antipodal, within the opening), stable
// placements (exact values on primitives), the disk cache (miss / hit / stale / corrupt) and the
// simultaneous compatible grasps of Eq. 7.5 on the YCB mustard bottle. Results are re-checked by
// code that does not produce them: a separating-axis box test, exact facet distances, raw JSON.
#include "manava/affordance/object_database.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "manava/core/error.h"
#include "manava/core/file_io.h"
#include "manava_build_paths.h"

namespace manava::affordance {
namespace {

namespace fs = std::filesystem;

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("manava_affordance_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Separating-axis test of two oriented boxes (15 axes), independent of FCL.
bool obbOverlap(const Pose& A, const Vec3& sa, const Pose& B, const Vec3& sb) {
  const Mat3 Ra = A.linear(), Rb = B.linear();
  const Vec3 d = B.translation() - A.translation();
  const Vec3 ha = 0.5 * sa, hb = 0.5 * sb;
  std::vector<Vec3> axes;
  for (int i = 0; i < 3; ++i) axes.push_back(Ra.col(i)), axes.push_back(Rb.col(i));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Vec3 c = Ra.col(i).cross(Rb.col(j));
      if (c.norm() > 1e-9) axes.push_back(c.normalized());
    }
  for (const Vec3& L : axes) {
    double ra = 0, rb = 0;
    for (int i = 0; i < 3; ++i) ra += ha[i] * std::abs(Ra.col(i).dot(L)), rb += hb[i] * std::abs(Rb.col(i).dot(L));
    if (std::abs(d.dot(L)) > ra + rb) return false;
  }
  return true;
}

GraspParams fastParams() {
  GraspParams p;
  p.positions = 300;
  p.directions = 8;
  return p;
}

TEST(HandModel, LoadsRobotAndHumanHands) {
  const HandModel pr2 = loadHandModel("pr2", MANAVA_DATA_DIR);
  ASSERT_EQ(pr2.modes.size(), 1u);
  EXPECT_NEAR(pr2.modes[0].max_opening, 0.086, 1e-12);
  EXPECT_NEAR(pr2.modes[0].finger_depth, 0.07, 1e-12);
  const HandModel human = loadHandModel("human", MANAVA_DATA_DIR);
  ASSERT_EQ(human.modes.size(), 2u);
  EXPECT_EQ(human.modes[0].type, GraspType::kPower);
  EXPECT_EQ(human.modes[1].type, GraspType::kPrecision);
  EXPECT_THROW(loadHandModel("octopus", MANAVA_DATA_DIR), InputError);
}

TEST(Grasps, BoxGraspsAreAntipodalCollisionFreeAndWithinTheOpening) {
  const world::Shape box = world::Box{Vec3(0.06, 0.2, 0.12)};
  const ObjectGeometry geom(box);
  const HandModel pr2 = loadHandModel("pr2", MANAVA_DATA_DIR);
  const auto grasps = sampleGrasps(geom, pr2, fastParams());
  ASSERT_FALSE(grasps.empty());
  const Vec3 half(0.03, 0.1, 0.06);
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    const Grasp& g = grasps[i];
    if (i > 0) {
      EXPECT_GE(grasps[i - 1].quality, g.quality);
    }
    EXPECT_LE(g.opening, pr2.modes[0].max_opening);
    // Only the 0.06 side fits the 0.086 gripper: the closing axis is x, the opening 0.06.
    EXPECT_NEAR(std::abs(g.X_OG.linear().col(1).x()), 1.0, 1e-6);
    EXPECT_NEAR(g.opening, 0.06, 1e-4);
    for (const Vec3& c : {g.contact_a, g.contact_b})
      EXPECT_NEAR((c.cwiseAbs() - half).maxCoeff(), 0.0, 1e-4) << "contact on the surface";
    // Independent collision check: the closed hand's boxes against the object box (SAT).
    for (const auto& b : handBoxes(pr2, pr2.modes[0], g.opening, g.depth))
      EXPECT_FALSE(obbOverlap(Pose::Identity(), 2 * half, g.X_OG * b.X_GB, b.size)) << "grasp " << i;
  }
}

TEST(Grasps, TooWideObjectHasNoGripperGrasp) {
  const ObjectGeometry geom(world::Box{Vec3(0.2, 0.2, 0.2)});
  EXPECT_TRUE(sampleGrasps(geom, loadHandModel("pr2", MANAVA_DATA_DIR), fastParams()).empty());
}

TEST(Placements, BoxFacetsScoredByDistanceToTheNearestEdge) {
  const ObjectGeometry geom(world::Box{Vec3(0.2, 0.1, 0.05)});
  const auto ps = stablePlacements(geom, GraspParams{});
  ASSERT_EQ(ps.size(), 6u);
  // Resting on a 0.2 x 0.1 face: the centre is 0.05 from the nearest edge; on 0.2 x 0.05: 0.025;
  // on 0.1 x 0.05: 0.025.
  EXPECT_NEAR(ps[0].stability, 0.05, 1e-9);
  EXPECT_NEAR(ps[1].stability, 0.05, 1e-9);
  for (std::size_t i = 2; i < 6; ++i) EXPECT_NEAR(ps[i].stability, 0.025, 1e-9);
  for (const auto& p : ps) {
    // Placed: the facet's vertices on z = 0, every hull vertex above, the COM over the origin.
    for (double yaw : {0.0, 1.0}) {
      const Pose X = p.at(yaw);
      for (const auto& v : p.polygon_O) EXPECT_NEAR((X * v).z(), 0.0, 1e-9);
      for (const auto& v : geom.mesh().vertices) EXPECT_GE((X * v.cast<double>()).z(), -1e-9);
      EXPECT_NEAR((X * geom.info().com).head<2>().norm(), 0.0, 1e-9);
    }
  }
}

TEST(Placements, TallThinCylinderPrefersItsDiscs) {
  const ObjectGeometry geom(world::Cylinder{0.035, 0.25}, 32);
  const auto ps = stablePlacements(geom, GraspParams{});
  ASSERT_GE(ps.size(), 2u);
  const double apothem = 0.035 * std::cos(kPi / 32);
  EXPECT_NEAR(ps[0].stability, apothem, 1e-6);
  EXPECT_NEAR(std::abs(ps[0].normal_O.z()), 1.0, 1e-9);
  EXPECT_NEAR(std::abs(ps[1].normal_O.z()), 1.0, 1e-9);
}

TEST(Placements, CentreOfMassOutsideEveryTiltedFacetIsNotStable) {
  // A wedge (right triangle prism): resting on the hypotenuse is stable, the COM projects inside
  // the two legs too; every accepted facet must have the COM strictly inside (checked by distance).
  auto mesh = std::make_shared<world::TriMesh>();
  mesh->vertices = {{0, 0, 0}, {0.3f, 0, 0}, {0, 0, 0.05f}, {0, 0.1f, 0}, {0.3f, 0.1f, 0}, {0, 0.1f, 0.05f}};
  mesh->triangles = {{0, 2, 1}, {3, 4, 5}, {0, 1, 4}, {0, 4, 3}, {0, 3, 5}, {0, 5, 2}, {1, 2, 5}, {1, 5, 4}};
  const ObjectGeometry geom(world::MeshShape{mesh, "wedge"});
  const auto ps = stablePlacements(geom, GraspParams{});
  ASSERT_FALSE(ps.empty());
  for (const auto& p : ps) EXPECT_GT(p.stability, 0.001);
}

TEST(Database, ColdBuildThenWarmHitThenStaleAndCorruptAreRebuilt) {
  const fs::path dir = tempDir("cache");
  const world::Shape bottle = world::Cylinder{0.035, 0.25};
  std::vector<Grasp> cold;
  {
    ObjectDatabase db(dir, MANAVA_DATA_DIR, fastParams());
    const auto& p = db.get(bottle, "pr2", "bottle");
    EXPECT_EQ(p.cache, "miss");
    EXPECT_FALSE(p.grasps.empty());
    EXPECT_FALSE(p.placements.empty());
    EXPECT_EQ(p.yaws.size(), 10u);
    cold = p.grasps;
    ASSERT_TRUE(fs::exists(db.cacheFile(bottle, "pr2", "bottle")));
  }
  ObjectDatabase db2(dir, MANAVA_DATA_DIR, fastParams());
  const auto& warm = db2.get(bottle, "pr2", "bottle");
  EXPECT_EQ(warm.cache, "hit");
  ASSERT_EQ(warm.grasps.size(), cold.size());
  for (std::size_t i = 0; i < cold.size(); ++i) {
    EXPECT_TRUE(warm.grasps[i].X_OG.isApprox(cold[i].X_OG, 1e-9));
    EXPECT_DOUBLE_EQ(warm.grasps[i].quality, cold[i].quality);
  }
  // Same label, another shape: the stored key no longer matches.
  ObjectDatabase db3(dir, MANAVA_DATA_DIR, fastParams());
  const world::Shape wider = world::Cylinder{0.03, 0.25};
  EXPECT_EQ(db3.get(wider, "pr2", "bottle").cache, "stale");
  // A corrupt file is ignored and rewritten.
  const fs::path f = db3.cacheFile(bottle, "pr2", "bottle");
  writeFileAtomic(f, "{\"format\": 1, \"key\": tru");
  ObjectDatabase db4(dir, MANAVA_DATA_DIR, fastParams());
  EXPECT_EQ(db4.get(bottle, "pr2", "bottle").cache, "corrupt");
  ObjectDatabase db5(dir, MANAVA_DATA_DIR, fastParams());
  EXPECT_EQ(db5.get(bottle, "pr2", "bottle").cache, "hit");
  fs::remove_all(dir);
}

// Eq. 7.5 on the YCB mustard bottle (z up, 0.19 m tall, body 0–0.14 m, cap above): a PR2 grasp
// at the top end leaves the body free for a human power grasp; a grasp whose pads cover the
// mid-height leaves no room for the human hand (0.088 m wide, fingers 0.09 m long) on either side.
// (A grasp a centimetre higher does: the palm under the bottle, fingers up to 8 cm.)
TEST(CompatibleGrasps, MustardBottleEndGraspCompatibleMiddleGraspNot) {
  const fs::path shared = sharedDataDir();
  if (shared.empty() || !fs::exists(shared / "objects" / "ycb_006_mustard_bottle.obj"))
    GTEST_SKIP() << "shared data (objects/ycb_006_mustard_bottle.obj) absent";
  const fs::path mesh_file = shared / "objects" / "ycb_006_mustard_bottle.obj";
  const world::Shape bottle = world::MeshShape{world::loadMesh(mesh_file, Vec3::Ones()), mesh_file.string()};
  const ObjectGeometry geom(bottle);
  const HandModel pr2 = loadHandModel("pr2", MANAVA_DATA_DIR);
  const HandModel human = loadHandModel("human", MANAVA_DATA_DIR);
  GraspParams p;
  p.max_grasps = 400;
  const auto robot = sampleGrasps(geom, pr2, p);
  const auto hand = sampleGrasps(geom, human, p);
  ASSERT_FALSE(robot.empty());
  ASSERT_FALSE(hand.empty());
  const double weight = 0.603;  // YCB 006 mustard bottle mass
  const auto compat = compatibleGrasps(pr2, robot, human, hand, weight);
  const double zmin = geom.info().bounds.min.z(), zmax = geom.info().bounds.max.z();
  const double h = zmax - zmin;
  int end_ok = 0, end_total = 0, mid_ok = 0, mid_total = 0;
  for (std::size_t i = 0; i < robot.size(); ++i) {
    const double z = (robot[i].X_OG.translation().z() - zmin) / h;  // 0 bottom .. 1 top
    const bool horizontal = std::abs(robot[i].X_OG.linear().col(0).z()) < 0.2;
    if (!horizontal) continue;
    if (z > 0.8) ++end_total, end_ok += !compat[i].empty();
    // Around the middle: the gripper's pads cover the bottle's mid-height.
    const double z_mid = 0.5 * (zmin + zmax);
    if (std::abs(robot[i].X_OG.translation().z() - z_mid) <= 0.5 * pr2.modes[0].finger_width) {
      ++mid_total, mid_ok += !compat[i].empty();
      for (int j : compat[i])
        ADD_FAILURE() << "middle robot grasp at " << robot[i].X_OG.translation().transpose() << " approach "
                      << robot[i].X_OG.linear().col(0).transpose() << " closing "
                      << robot[i].X_OG.linear().col(1).transpose() << " fits human " << graspTypeName(hand[j].type)
                      << " at " << hand[j].X_OG.translation().transpose() << " approach "
                      << hand[j].X_OG.linear().col(0).transpose() << " closing "
                      << hand[j].X_OG.linear().col(1).transpose();
    }
    // Independent re-check of every reported pair: no overlap of the hands' boxes (SAT).
    for (int j : compat[i]) {
      const auto& g2 = hand[j];
      auto b2 = handBoxes(human, human.modes[g2.mode], g2.opening, g2.depth);
      for (const auto& a : handBoxes(pr2, pr2.modes[0], robot[i].opening, robot[i].depth))
        for (const auto& b : b2) EXPECT_FALSE(obbOverlap(robot[i].X_OG * a.X_GB, a.size, g2.X_OG * b.X_GB, b.size));
    }
  }
  std::printf("mustard: %zu PR2 grasps, %zu human grasps; top end %d of %d compatible, middle %d of %d\n", robot.size(),
              hand.size(), end_ok, end_total, mid_ok, mid_total);
  EXPECT_GT(end_total, 0);
  EXPECT_GT(mid_total, 0);
  EXPECT_GT(end_ok, 0) << end_ok << " of " << end_total << " top-end grasps have a compatible human grasp";
  EXPECT_EQ(mid_ok, 0) << mid_ok << " of " << mid_total << " middle grasps have a compatible human grasp";
}

}  // namespace
}  // namespace manava::affordance
