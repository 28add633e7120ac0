// Object states: S15's exact relation list, S10/S11 support and container detection feeding
// isOn / isIn, the four inside subtypes, held and floating objects, agent-relative directions.
#include <gtest/gtest.h>

#include "manava/perspective/perspective_engine.h"
#include "test_util.h"

namespace manava::situation {
namespace {

using testing::factSet;
const std::set<std::string> kObjectStates = {"isOn", "isIn", "isInHandOf", "isFloating"};

TEST(ObjectStates, S15SurpriseBoxGivesExactlyTheThesisEightRelations) {
  world::Scene scene = testing::sceneFile("s15-fig5.17-surprise-box.yaml");
  SituationAssessor sa(scene, defaultSituationParams(), {false, false});
  sa.start(0.0);
  // Fig 5.18, in the thesis's order.
  const std::set<std::string> expected = {"isIn(yellow_cube, surprise_box)=coveredBy",
                                          "isOn(yellow_cube, trashbin)",
                                          "isIn(yellow_cube, trashbin)=lyingInside",
                                          "isOn(surprise_box, trashbin)",
                                          "isIn(surprise_box, trashbin)=lyingInside",
                                          "isOn(trashbin, table)",
                                          "isOn(toy_dog, table)",
                                          "isOn(grey_tape, table)"};
  EXPECT_EQ(factSet(sa.store(), kObjectStates), expected);
}

/// S10: the box top is a support the grid detects; a cube put there is on the box, and the grid's
/// support owner under the cube (an independent voxel computation) names the same entity.
TEST(ObjectStates, S10SupportDetectionFeedsIsOn) {
  world::Scene scene = testing::sceneFile("s10-fig5.4-put-onto.yaml");
  perspective::WorkspaceGrid grid(scene);  // the put-onto support places, before the cube is there
  world::Entity cube;
  cube.name = "cube";
  cube.shape = world::Box{Vec3(0.05, 0.05, 0.05)};
  cube.X_WE = makePose(Vec3(0.0, 0.1, 0.93 + 0.025));
  scene.addEntity(cube);
  SituationAssessor sa(scene, defaultSituationParams(), {false, false});
  sa.start(0.0);
  EXPECT_EQ(testing::valueOf(sa.store(), "cube", "isOn", "box"), "true");
  EXPECT_EQ(testing::valueOf(sa.store(), "box", "isOn", "table"), "true");
  std::array<int, 3> ijk;
  ASSERT_TRUE(grid.cellOf(Vec3(0.0, 0.1, 0.97), ijk));  // the free cell layer on the box top
  const auto own = grid.supportOwner(grid.index(ijk[0], ijk[1], ijk[2]));
  ASSERT_GE(own, 0);
  EXPECT_EQ(scene.entities()[static_cast<std::size_t>(own)].name, "box");
}

/// S11: the waste bin is a container (open side cells in the grid); a cube dropped in lies inside it.
TEST(ObjectStates, S11ContainerDetectionFeedsIsIn) {
  world::Scene scene = testing::sceneFile("s11-fig5.5-trashbin.yaml");
  world::Entity cube;
  cube.name = "cube";
  cube.shape = world::Box{Vec3(0.05, 0.05, 0.05)};
  cube.X_WE = makePose(Vec3(0.0, 0.0, 0.01 + 0.026));
  scene.addEntity(cube);
  perspective::WorkspaceGrid grid(scene);
  EXPECT_GT(grid.openSideCellsOf(*scene.findEntity("trashbin")).count(), 0u);
  SituationAssessor sa(scene, defaultSituationParams(), {false, false});
  sa.start(0.0);
  EXPECT_EQ(factSet(sa.store(), kObjectStates),
            (std::set<std::string>{"isIn(cube, trashbin)=lyingInside", "isOn(cube, trashbin)"}));
}

/// The four subtypes by the vertical-sweep rule: a solid box around a cube (closed inside), a bin
/// over a cube on the table (covered by), a cube on a stand inside a bin (enclosed by).
TEST(ObjectStates, InsideSubtypes) {
  world::Scene scene = testing::sceneFromText(R"(
name: subtypes
workspace: {min: [-1.5, -1.5, 0.0], max: [1.5, 1.5, 2.0], cell: 0.05}
objects:
  - {id: table, type: furniture, shape: {box: [2.0, 1.0, 0.7]}, pose: {xyz: [0, 0, 0.35]}}
  - {id: safe, type: object, shape: {box: [0.3, 0.3, 0.3]}, pose: {xyz: [-0.6, 0, 0.85]}}
  - {id: jewel, type: object, shape: {box: [0.04, 0.04, 0.04]}, pose: {xyz: [-0.6, 0, 0.85]}}
  - {id: cover, type: object, shape: {mesh: {file: ../meshes/trashbin.obj}}, pose: {xyz: [0, 0, 1.05], rpy: [180, 0, 0]}}
  - {id: mouse, type: object, shape: {box: [0.05, 0.05, 0.05]}, pose: {xyz: [0, 0, 0.725]}}
  - {id: bin, type: object, shape: {mesh: {file: ../meshes/trashbin.obj}}, pose: {xyz: [0.6, 0, 0.7]}}
  - {id: stand, type: object, shape: {box: [0.06, 0.06, 0.1]}, pose: {xyz: [0.6, 0, 0.76]}}
  - {id: ball, type: object, shape: {box: [0.05, 0.05, 0.05]}, pose: {xyz: [0.6, 0, 0.835]}}
)");
  SituationAssessor sa(scene, defaultSituationParams(), {false, false});
  sa.start(0.0);
  const auto in = factSet(sa.store(), {"isIn"});
  EXPECT_TRUE(in.count("isIn(jewel, safe)=closedInside")) << ::testing::PrintToString(in);
  EXPECT_TRUE(in.count("isIn(mouse, cover)=coveredBy")) << ::testing::PrintToString(in);
  EXPECT_TRUE(in.count("isIn(ball, bin)=enclosedBy")) << ::testing::PrintToString(in);
  EXPECT_TRUE(in.count("isIn(stand, bin)=lyingInside")) << ::testing::PrintToString(in);
  EXPECT_EQ(testing::valueOf(sa.store(), "ball", "isOn", "stand"), "true");
  EXPECT_EQ(testing::valueOf(sa.store(), "mouse", "isOn", "table"), "true");
}

TEST(ObjectStates, FloatingAndMovedObjectsUpdateIncrementally) {
  world::Scene scene = testing::sceneFile("s15-fig5.17-surprise-box.yaml");
  SituationAssessor sa(scene, defaultSituationParams(), {false, false});
  sa.start(0.0);
  world::WorldFrame f;
  f.t = 0.1;
  f.poses["grey_tape"] = makePose(Vec3(0.25, -0.2, 1.2));
  const FrameStats st = sa.step(f, "test");
  EXPECT_EQ(testing::valueOf(sa.store(), "grey_tape", "isFloating"), "true");
  EXPECT_EQ(testing::valueOf(sa.store(), "grey_tape", "isOn", "table"), "");
  // Only the tape's groups (and the relations that mention it) were recomputed, not the bin's.
  EXPECT_LT(st.groups_recomputed, 40);
  EXPECT_EQ(testing::valueOf(sa.store(), "trashbin", "isOn", "table"), "true");
}

TEST(SpatialRelations, DirectionsFromEachAgentsPerspective) {
  world::Scene scene = testing::sceneFile("s15-fig5.17-surprise-box.yaml");
  SituationAssessor sa(scene, defaultSituationParams(), {false, false});
  sa.start(0.0);
  // The human stands at x = 0.9 facing -x; the toy dog is 16° to its right: in front, not "right".
  EXPECT_EQ(testing::valueOf(sa.store(), "toy_dog", "isInFrontOf", "human"), "true");
  EXPECT_EQ(testing::valueOf(sa.store(), "toy_dog", "isRightOf", "human"), "");
  EXPECT_EQ(testing::valueOf(sa.store(), "toy_dog", "isNear", "human"), "true");
  EXPECT_EQ(testing::valueOf(sa.store(), "toy_dog", "isNextTo", "grey_tape"), "");  // 0.40 m > 0.15 m
  world::WorldFrame f;
  f.t = 0.1;
  f.poses["grey_tape"] = makePose(Vec3(0.9, -0.6, 1.0));  // held out at the human's left (-y world)
  sa.step(f, "test");
  EXPECT_EQ(testing::valueOf(sa.store(), "grey_tape", "isLeftOf", "human"), "true");
  EXPECT_EQ(testing::valueOf(sa.store(), "grey_tape", "isInFrontOf", "human"), "");
  f.t = 0.2;
  f.poses["grey_tape"] = makePose(Vec3(0.3, 0.2, 0.745));  // beside the dog
  sa.step(f, "test");
  EXPECT_EQ(testing::valueOf(sa.store(), "toy_dog", "isNextTo", "grey_tape"), "true");
  EXPECT_EQ(testing::valueOf(sa.store(), "grey_tape", "isNextTo", "toy_dog"), "true");
}

}  // namespace
}  // namespace manava::situation
