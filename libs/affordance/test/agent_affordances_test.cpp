// Agent–object, object–agent and agent–location affordances: S10 (the box top is a put-onto
// support for the middle human at Arm), S11 (the waste bin is a container with put-into places),
// take / point / carry on the default scene, move-to and point-to. Places are re-checked against
// the reach geometry (arm length from a swept shoulder point), not the map that produced them.
#include "manava/affordance/agent_affordances.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "independent_checks.h"
#include "manava/core/file_io.h"
#include "manava/world/scene_loader.h"
#include "manava_build_paths.h"

namespace manava::affordance {
namespace {
using checks::withinArmLength;

using perspective::Ability;
using perspective::Effort;

struct Fixture {
  world::Scene scene;
  std::unique_ptr<perspective::PerspectiveEngine> engine;
  explicit Fixture(const std::string& file)
      : scene(world::loadScene(std::string(MANAVA_DATA_DIR) + "/scenes/" + file)) {
    engine = std::make_unique<perspective::PerspectiveEngine>(scene);
    engine->computeAll();
  }
};

const PlaceAffordance* placeOf(const AgentAffordances& a, EntityId e, bool into) {
  for (const auto& p : a.places)
    if (p.entity == e && p.into == into) return &p;
  return nullptr;
}

std::filesystem::path cacheDir() { return std::filesystem::temp_directory_path() / "manava_affordance_agent_test"; }

// S10 (Fig. 5.4): the human seated in the middle of the table's side reaches, from where he is and
// at Arm_Effort as the thesis, part of the table top and the top of the box: both are detected as
// supports with put-onto places, each re-checked by arm-length geometry.
TEST(ObjectAgent, S10BoxTopIsAPutOntoPlaceForTheMiddleHuman) {
  Fixture f("s10-fig5.4-put-onto.yaml");
  const AgentId human = *f.scene.findAgent("human");
  const EntityId box = *f.scene.findEntity("box"), table = *f.scene.findEntity("table");
  ObjectDatabase db(cacheDir(), MANAVA_DATA_DIR);
  const AgentAffordances a = agentAffordances(*f.engine, db, human);
  for (EntityId e : {box, table}) {
    const PlaceAffordance* p = placeOf(a, e, false);
    ASSERT_NE(p, nullptr) << f.scene.entity(e).name;
    std::printf("S10 %s: %zu put-onto places at %s of %zu support cells\n", f.scene.entity(e).name.c_str(), p->cells,
                f.engine->hierarchy().name(Ability::kReach, p->effort).c_str(),
                f.engine->grid().supportCellsOf(e).count());
    EXPECT_EQ(p->effort, Effort::kLimb) << f.scene.entity(e).name;
    EXPECT_GT(p->cells, 0u);
    // Every place: a support cell of that entity, just above its top, within arm's length.
    const Aabb top = f.scene.entityAabb(e);
    p->places.forEach([&](std::size_t c) {
      const Vec3 x = f.engine->grid().center(c);
      EXPECT_EQ(f.engine->grid().supportOwner(c), static_cast<std::int32_t>(e.value()));
      EXPECT_NEAR(x.z(), top.max.z(), f.engine->grid().cell());
      EXPECT_TRUE(withinArmLength(*f.engine, human, p->effort, x));
    });
  }
  // Only part of the table top (the thesis: "some part of the tabletop"): the far side is out of reach.
  EXPECT_LT(placeOf(a, table, false)->cells, f.engine->grid().supportCellsOf(table).count() / 2);
  // The box is not a container: no put-into places.
  EXPECT_EQ(placeOf(a, box, true), nullptr);
}

// S11 (Fig. 5.5): the waste bin on the floor (0.35 m high, 0.3 m wide) is detected as a container
// (open-side cells at its rim) and the human seated beside it puts something into it from where he
// is, at Arm_Effort as the thesis, the bin where the scene has it. Every place lies over the bin's
// opening and its release point within arm's length; none is reached standing at the same spot.
TEST(ObjectAgent, S11TrashbinIsAContainerWithPutIntoPlaces) {
  Fixture f("s11-fig5.5-trashbin.yaml");
  const AgentId human = *f.scene.findAgent("human");
  const EntityId bin = *f.scene.findEntity("trashbin");
  ASSERT_TRUE(f.engine->grid().openSideCellsOf(bin).any());
  ObjectDatabase db(cacheDir(), MANAVA_DATA_DIR);
  const AgentAffordances a = agentAffordances(*f.engine, db, human);
  const PlaceAffordance* into = placeOf(a, bin, true);
  ASSERT_NE(into, nullptr);
  std::printf("S11: %zu put-into places at %s of %zu open-side cells\n", into->cells,
              f.engine->hierarchy().name(Ability::kReach, into->effort).c_str(),
              f.engine->grid().openSideCellsOf(bin).count());
  EXPECT_EQ(into->effort, Effort::kLimb);
  EXPECT_GT(into->cells, 0u);
  const Aabb box = f.scene.entityAabb(bin);
  into->places.forEach([&](std::size_t c) {
    const Vec3 x = f.engine->grid().center(c);
    EXPECT_TRUE(x.x() > box.min.x() && x.x() < box.max.x() && x.y() > box.min.y() && x.y() < box.max.y());
    EXPECT_TRUE(f.engine->grid().openSideCellsOf(bin).test(c));
    // Released at the opening: the cell or the one above it (the rim plane) within arm's length.
    EXPECT_TRUE(withinArmLength(*f.engine, human, into->effort, x) ||
                withinArmLength(*f.engine, human, into->effort, x + Vec3(0, 0, f.engine->grid().cell())));
  });
  // The same human standing there: his shoulder is 1.1 m above the rim, no opening cell is within
  // his arm's length at Arm_Effort (why the scene seats him).
  std::string text = readTextFile(std::string(MANAVA_DATA_DIR) + "/scenes/s11-fig5.5-trashbin.yaml");
  const auto at = text.find("posture: sitting");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 16, "posture: standing");
  world::Scene standing = world::parseScene(text, "s11-standing.yaml", std::string(MANAVA_DATA_DIR) + "/scenes");
  perspective::PerspectiveEngine se(standing);
  se.computeAll();
  EXPECT_FALSE(placesFor(se, human, bin, true, Effort::kLimb).any());
}

TEST(AgentObject, TakePointCarryOnTheDefaultScene) {
  Fixture f("table-two-humans-pr2.yaml");
  ObjectDatabase db(cacheDir(), MANAVA_DATA_DIR);
  const AgentId pr2 = *f.scene.findAgent("pr2");
  const AgentAffordances a = agentAffordances(*f.engine, db, pr2);
  const EntityId bottle = *f.scene.findEntity("bottle"), box = *f.scene.findEntity("box");
  const ObjectAffordance* b = nullptr;
  const ObjectAffordance* x = nullptr;
  for (const auto& o : a.objects) {
    if (o.object == bottle) b = &o;
    if (o.object == box) x = &o;
  }
  ASSERT_TRUE(b && x);
  // The bottle stands on the table within the PR2's reach: a grasp that misses the table exists.
  EXPECT_GT(b->grasps, 0);
  ASSERT_GE(b->grasp, 0);
  EXPECT_EQ(b->take, b->see <= Effort::kWholeBody && b->reach <= Effort::kWholeBody);
  // The witness grasp does not go through the table: its hand boxes stay above the table top.
  const auto& props = db.get(f.scene.entity(bottle).shape, "pr2", f.scene.name + ".bottle");
  const HandModel& hand = db.hand("pr2");
  const Grasp& g = props.grasps[static_cast<std::size_t>(b->grasp)];
  const double table_top = f.scene.entityAabb(*f.scene.findEntity("table")).max.z();
  for (const auto& hb : handBoxes(hand, hand.modes[0], g.opening, g.depth))
    for (int k = 0; k < 8; ++k) {
      const Vec3 s((k & 1) ? 0.5 : -0.5, (k & 2) ? 0.5 : -0.5, (k & 4) ? 0.5 : -0.5);
      const Vec3 p = f.scene.entity(bottle).X_WE * g.X_OG * hb.X_GB * Vec3(s.cwiseProduct(hb.size));
      EXPECT_GT(p.z(), table_top - 1e-6);
    }
  EXPECT_TRUE(b->carry);  // weight 0 (not given) within the PR2's 1.8 kg
  // The box (0.25 x 0.2 x 0.25 m) is wider than the PR2 gripper opens: no grasp, no take, no carry.
  EXPECT_EQ(x->grasps, 0);
  EXPECT_FALSE(x->take);
  EXPECT_FALSE(x->carry);
  EXPECT_TRUE(x->point);
}

TEST(AgentLocation, MoveToAndPointTo) {
  Fixture f("table-two-humans-pr2.yaml");
  const AgentId pr2 = *f.scene.findAgent("pr2");
  // A free floor spot beside the PR2 is reachable; a spot under the table is not (collision).
  const auto near = floorPath(*f.engine, pr2, Vec3(-1.0, -0.8, 0.0));
  ASSERT_TRUE(near.has_value());
  EXPECT_GE(*near, 0.8 - 1e-9);  // at least the straight-line distance
  EXPECT_FALSE(floorPath(*f.engine, pr2, Vec3(0.0, 0.0, 0.0)).has_value());
  // Pointing at the table's middle is not blocked; at a point inside the table it is.
  EXPECT_TRUE(lineFree(*f.engine, pr2, Vec3(-0.3, 0.0, 0.8)));
  EXPECT_FALSE(lineFree(*f.engine, pr2, Vec3(0.3, 0.0, 0.3)));
}

}  // namespace
}  // namespace manava::affordance
