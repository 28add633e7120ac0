#include "manava/world/world_stream.h"

#include <gtest/gtest.h>

#include "manava/world/scene_loader.h"

namespace manava::world {
namespace {

TEST(WorldStream, ParsesAndAppliesFrames) {
  Scene s = loadScene(defaultScenePath());
  const auto frames = parseWorldStream(
      "{\"t\": 0.0, \"poses\": {\"box\": {\"xyz\": [0.3, 0.1, 0.855], \"rpy\": [0, 0, 90]}}}\n"
      "\n"
      "{\"t\": 0.5, \"joints\": {\"human1\": {\"neck_pan\": 30}}}\n",
      "s.jsonl");
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[1].line, 3);
  const auto changed0 = applyFrame(s, frames[0], "s.jsonl");
  ASSERT_EQ(changed0.size(), 1u);
  EXPECT_NEAR(s.entity(changed0[0]).X_WE.translation().x(), 0.3, 1e-12);
  applyFrame(s, frames[1], "s.jsonl");
  const Agent& h = s.agent(*s.findAgent("human1"));
  const auto& kin = h.model->kinematics;
  EXPECT_NEAR(h.q[kin.joints[kin.jointIndex("neck_pan")].q_index], deg2rad(30), 1e-12);
}

TEST(WorldStream, RoundTripThroughFrameLine) {
  Scene a = loadScene(defaultScenePath());
  const std::string line = frameLine(a, 1.0);
  Scene b = loadScene(defaultScenePath());
  b.setEntityPose(*b.findEntity("bottle"), makePose(Vec3(1, 1, 1)));
  const auto frames = parseWorldStream(line, "rt.jsonl");
  applyFrame(b, frames.at(0), "rt.jsonl");
  for (std::size_t i = 0; i < a.entities().size(); ++i)
    EXPECT_TRUE(a.entities()[i].X_WE.isApprox(b.entities()[i].X_WE, 1e-9)) << a.entities()[i].name;
  for (std::size_t i = 0; i < a.agents().size(); ++i) EXPECT_TRUE(a.agents()[i].q.isApprox(b.agents()[i].q, 1e-9));
}

TEST(WorldStream, BadLinesNameLineAndKey) {
  auto msg = [](const std::string& text) {
    try {
      parseWorldStream(text, "s.jsonl");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(msg("{\"t\": 1}\n{\"t\": 0.5}\n"),
            "s.jsonl:2: key 't': expected times that do not decrease (previous 1.000000), got 0.500000");
  EXPECT_EQ(msg("{\"t\": 0, \"pose\": {}}\n"),
            "s.jsonl:1: key 'pose': expected one of the keys t, poses, joints, got unknown key 'pose'");
  EXPECT_EQ(msg("{\"t\": 0, \"poses\": {\"box\": {\"xyz\": [1, 2]}}}\n"),
            "s.jsonl:1: key 'poses.box.xyz': expected a list of 3 numbers, got [1,2]");
  EXPECT_NE(msg("not json\n").find("s.jsonl:1: expected one JSON object per line"), std::string::npos);
}

TEST(WorldStream, UnknownEntityInFrame) {
  Scene s = loadScene(defaultScenePath());
  const auto frames = parseWorldStream("{\"t\": 0, \"poses\": {\"ghost\": {\"xyz\": [0, 0, 0]}}}\n", "s.jsonl");
  EXPECT_THROW(applyFrame(s, frames[0], "s.jsonl"), InputError);
}

}  // namespace
}  // namespace manava::world
