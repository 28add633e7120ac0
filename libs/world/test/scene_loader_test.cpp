#include "manava/world/scene_loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "manava/core/file_io.h"
#include "manava_build_paths.h"  // MANAVA_DATA_DIR and friends (generated)
#include "test_scenes.h"

namespace manava::world {
namespace {

namespace fs = std::filesystem;

/// Every file of the bad-scene corpus starts with "# expect: <message after the file name>" or
/// "# expect-contains: <part of the message>"; loading it must throw exactly that InputError.
TEST(BadSceneCorpus, EveryFileFailsWithItsMessage) {
  const fs::path dir = fs::path(MANAVA_SOURCE_DIR) / "libs/world/test/bad_scenes";
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    std::ifstream in(entry.path());
    std::string first;
    std::getline(in, first);
    const std::string exact = "# expect: ", contains = "# expect-contains: ";
    ASSERT_TRUE(first.rfind(exact, 0) == 0 || first.rfind(contains, 0) == 0) << entry.path() << " lacks an expectation";
    const std::string file = entry.path().string();
    try {
      loadScene(entry.path());
      ADD_FAILURE() << file << " loaded but should fail";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      if (first.rfind(exact, 0) == 0) {
        // Line numbers in the expectation count from the scene's own first line, which is the
        // expectation comment itself, so they are the real file lines.
        EXPECT_EQ(msg, file + first.substr(exact.size())) << entry.path().filename();
      } else {
        EXPECT_NE(msg.find(first.substr(contains.size())), std::string::npos) << msg;
      }
    }
    ++checked;
  }
  EXPECT_GE(checked, 30);
}

TEST(SceneLoader, IssueExampleLoadsWithResolvedValues) {
  const Scene s = loadScene(defaultScenePath());
  EXPECT_EQ(s.name, "table-two-humans-pr2");
  EXPECT_EQ(s.entities().size(), 7u);
  ASSERT_EQ(s.agents().size(), 3u);
  EXPECT_EQ(s.workspace.dims(), (std::array<int, 3>{60, 60, 50}));
  EXPECT_EQ(s.workspace.cellCount(), 180000u);
  const Entity& tape = s.entity(*s.findEntity("tape"));
  EXPECT_DOUBLE_EQ(tape.props.weight_kg, 0.1);
  EXPECT_TRUE(tape.props.graspable);
  EXPECT_FALSE(s.entity(*s.findEntity("table")).props.graspable);  // furniture default
  const Agent& h1 = s.agent(*s.findAgent("human1"));
  EXPECT_TRUE(h1.isHuman());
  EXPECT_EQ(h1.posture, "sitting");
  EXPECT_DOUBLE_EQ(h1.height, 1.75);
  // rpy [0, 0, 180] deg: the human faces -x.
  EXPECT_NEAR((h1.X_WB.linear() * Vec3::UnitX()).x(), -1.0, 1e-12);
  const Agent& pr2 = s.agent(*s.findAgent("pr2"));
  const auto& kin = pr2.model->kinematics;
  EXPECT_DOUBLE_EQ(pr2.q[kin.joints[kin.jointIndex("torso_lift")].q_index], 0.1);  // metres, prismatic
}

TEST(SceneLoader, RevoluteJointValuesAreDegrees) {
  const Scene s = testing::sceneFromText(R"(
name: j
agents:
  - {id: r, type: robot, model: pr2, pose: {xyz: [0, 0, 0]}, joints: {head_pan: 30}}
)");
  const Agent& a = s.agent(AgentId(0));
  const auto& kin = a.model->kinematics;
  EXPECT_NEAR(a.q[kin.joints[kin.jointIndex("head_pan")].q_index], deg2rad(30), 1e-12);
}

TEST(SceneLoader, EveryBundledSceneLoads) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(dataDir() / "scenes")) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(loadScene(entry.path())) << entry.path();
    ++n;
  }
  EXPECT_GE(n, 10);
}

TEST(SceneLoader, CollectsIssuesFromSeveralEntries) {
  try {
    testing::sceneFromText(R"(
name: many
objects:
  - {id: a, type: object, shape: {box: [0, 1, 1]}, pose: {xyz: [0, 0, 0]}}
  - {id: b, type: thing, shape: {box: [1, 1, 1]}, pose: {xyz: [0, 0, 0]}}
)");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 2u);
    EXPECT_EQ(e.issues()[0].key, "objects[0].shape.box[0]");
    EXPECT_EQ(e.issues()[1].key, "objects[1].type");
  }
}

TEST(SceneLoader, AgentLinkPosesFollowBaseMoves) {
  Scene s = loadScene(defaultScenePath());
  const AgentId h = *s.findAgent("human2");
  const int eye = s.agent(h).model->semantics.eye_link;
  const Vec3 before = s.agent(h).X_WL[eye].translation();
  s.setAgentBase(h, makePose(Vec3(0.0, 0.35, 0), Vec3(0, 0, deg2rad(-90))));
  const Vec3 after = s.agent(h).X_WL[eye].translation();
  EXPECT_NEAR((after - before).y(), -0.5, 1e-9);
  EXPECT_NEAR((after - before).x(), 0.0, 1e-9);
  EXPECT_EQ(s.revision(s.agent(h).entity), 1u);
}

}  // namespace
}  // namespace manava::world
