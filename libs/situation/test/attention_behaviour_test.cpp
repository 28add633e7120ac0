// S16 and the attention behaviours (thesis §5.4.3, A23): share, fetch and focus run in a closed
// loop (behaviour → robot neck → facts → behaviour). Each phase change is checked against the
// facts it waits for and the assurance window t3 that delays them, and each gaze is re-checked by
// geometry alone: the robot's eye ray against the target's box or point, not the attention cone.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "manava/situation/attention_run.h"
#include "test_util.h"

namespace manava::situation {
namespace {

using Seq = std::vector<std::pair<double, std::string>>;

/// Changes of a per-frame string (first value included), e.g. what the robot looks at.
template <class F>
Seq changesOf(const AttentionRun& r, F&& get) {
  Seq out;
  for (const AttentionFrame& f : r.frames)
    if (out.empty() || out.back().second != get(f)) out.emplace_back(f.t, get(f));
  return out;
}
std::vector<std::string> names(const Seq& s) {
  std::vector<std::string> v;
  for (const auto& [t, n] : s) v.push_back(n);
  return v;
}
double when(const Seq& s, const std::string& name) {
  for (const auto& [t, n] : s)
    if (n == name) return t;
  return -1;
}
const AttentionFrame& frameAt(const AttentionRun& r, double t) {
  for (const AttentionFrame& f : r.frames)
    if (std::abs(f.t - t) < 1e-9) return f;
  throw std::runtime_error("no frame at " + std::to_string(t));
}
Aabb boxOf(const std::string& entity) {
  const world::Scene s = testing::sceneFromText(s16SceneYaml());
  return s.entityAabb(*s.findEntity(entity));
}

TEST(AttentionBehaviour, S16FetchLooksAtThePersonThenAtTheToyUntilTheyFollow) {
  const AttentionRun r = runAttention(s16SceneYaml(), {"fetch", "hrp2", "human1", "toy_dino"});
  const double t3 = defaultSituationParams().motion.t3;
  ASSERT_TRUE(r.outcome.has_value());
  EXPECT_EQ(r.outcome->status, Status::kExact) << r.outcome->summary();
  ASSERT_EQ(names(r.history), (std::vector<std::string>{"engage", "show", "done"}));
  const double show = r.history[1].first, done = r.history[2].first;
  // What each one was found looking at (the robot's facts), in order.
  const Seq robot = changesOf(r, [](const AttentionFrame& f) { return f.robot_looks_at; });
  const Seq person = changesOf(r, [](const AttentionFrame& f) { return f.human_looks_at; });
  EXPECT_EQ(names(robot), (std::vector<std::string>{"", "human1", "toy_dino"})) << ::testing::PrintToString(robot);
  EXPECT_EQ(names(person), (std::vector<std::string>{"", "book", "hrp2", "toy_dino"}))
      << ::testing::PrintToString(person);
  // Each phase ends on the first frame its fact holds, and each fact waits its window t3 after
  // the other's: the robot is seen looking at the person, then the person at the robot.
  EXPECT_DOUBLE_EQ(show, when(person, "hrp2"));
  EXPECT_DOUBLE_EQ(done, when(person, "toy_dino"));
  EXPECT_GE(when(person, "hrp2") - when(robot, "human1"), t3 - 1e-9);
  EXPECT_GE(when(robot, "toy_dino") - show, t3 - 1e-9);
  EXPECT_GE(done - when(robot, "toy_dino"), t3 - 1e-9);
  // Geometry: when the person looked back, the robot's eye axis passed within 5 cm of the
  // person's eye; at the end both eye axes cross the toy's box.
  const AttentionFrame& engaged = frameAt(r, show);
  const Pose& re = engaged.robot_eye;
  EXPECT_LT(testing::rayDistance(re.translation(), re.linear().col(0), engaged.human_eye.translation()), 0.05);
  const AttentionFrame& last = r.frames.back();
  EXPECT_TRUE(testing::rayHitsBox(last.robot_eye.translation(), last.robot_eye.linear().col(0), boxOf("toy_dino")));
  EXPECT_TRUE(testing::rayHitsBox(last.human_eye.translation(), last.human_eye.linear().col(0), boxOf("toy_dino")));
  // The commands: the person during engage, the toy during show.
  for (const AttentionFrame& f : r.frames) {
    if (f.command.finished) continue;
    EXPECT_EQ(f.command.entity, f.t < show ? "human1" : "toy_dino") << f.t;
  }
}

TEST(AttentionBehaviour, FetchWithAPersonWhoNeverLooksTimesOutInTheShowPhase) {
  AttentionRunOptions o;
  o.responsive = false;
  o.seconds = 15;
  const AttentionRun r = runAttention(s16SceneYaml(), {"fetch", "hrp2", "human1", "toy_dino"}, o);
  ASSERT_TRUE(r.outcome.has_value());
  EXPECT_EQ(r.outcome->status, Status::kTimeout);
  // engage max_s 4 (then on to show), show max_s 6 (then fail): data/situation/attention.yaml.
  ASSERT_EQ(names(r.history), (std::vector<std::string>{"engage", "show", "failed"}));
  EXPECT_NEAR(r.history[1].first, 4.0, 1e-9);
  EXPECT_NEAR(r.history[2].first, 10.0, 1e-9);
  ASSERT_EQ(r.outcome->failures.size(), 2u);
  EXPECT_EQ(r.outcome->failures[0].stage, "engage");
  EXPECT_EQ(r.outcome->failures[0].constraint, "isLookingAt(human, robot)");
  EXPECT_EQ(r.outcome->failures[1].stage, "show");
  // The robot still did its part: it ended up looking at the toy.
  EXPECT_EQ(r.frames.back().robot_looks_at, "toy_dino");
}

TEST(AttentionBehaviour, ShareFollowsThePersonsGazeOnceItIsAsserted) {
  AttentionRunOptions o;
  o.seconds = 8;
  o.human_looks = {{0.0, "book"}, {3.0, "toy_dino"}};
  const AttentionRun r = runAttention(s16SceneYaml(), {"share", "hrp2", "human1", ""}, o);
  const double t3 = defaultSituationParams().motion.t3;
  EXPECT_FALSE(r.outcome.has_value());  // share has no end of its own
  const Seq cmd = changesOf(r, [](const AttentionFrame& f) { return f.command.entity; });
  const Seq person = changesOf(r, [](const AttentionFrame& f) { return f.human_looks_at; });
  // Before the person's gaze is known the robot looks at the person (the last term).
  EXPECT_EQ(names(cmd), (std::vector<std::string>{"human1", "book", "toy_dino"})) << ::testing::PrintToString(cmd);
  EXPECT_DOUBLE_EQ(when(cmd, "book"), when(person, "book"));
  EXPECT_DOUBLE_EQ(when(cmd, "toy_dino"), when(person, "toy_dino"));
  EXPECT_GE(when(person, "toy_dino"), 3.0 + t3 - 1e-9);  // the turn starts at 3 s, then t3
  const AttentionFrame& last = r.frames.back();
  EXPECT_EQ(last.robot_looks_at, "toy_dino");
  EXPECT_TRUE(testing::rayHitsBox(last.robot_eye.translation(), last.robot_eye.linear().col(0), boxOf("toy_dino")));
}

TEST(AttentionBehaviour, FocusLooksAtTheHandOnlyWhileItIsInManipulationMode) {
  AttentionRunOptions o;
  o.seconds = 6;
  o.human_looks = {{0.0, "book"}};
  // The right arm hangs (rest by posture) until 2 s, then reaches forward over the table.
  o.human_joints = {{2.0, {{"r_shoulder_pitch", 0.0}}}, {3.0, {{"r_shoulder_pitch", 60.0}}}};
  const AttentionRun r = runAttention(s16SceneYaml(), {"focus", "hrp2", "human1", ""}, o);
  for (const AttentionFrame& f : r.frames) {
    if (f.t < 2.0) {
      EXPECT_EQ(f.command.entity, "") << f.t;  // no hand in manipulation mode: hold the head
    }
    if (!f.command.entity.empty()) {
      EXPECT_EQ(f.command.entity, "human1");
      EXPECT_EQ(f.command.part, "right_hand");
    }
  }
  EXPECT_EQ(r.frames.back().command.part, "right_hand");
  // Geometry: the hand by forward kinematics of the final arm pose lies on the robot's eye axis.
  world::Scene s = testing::sceneFromText(s16SceneYaml());
  const AgentId h = *s.findAgent("human1");
  s.setAgentJoint(h, "r_shoulder_pitch", deg2rad(60.0));
  const auto& arm = s.agent(h).model->semantics.arms[0];
  ASSERT_EQ(arm.side, "right");
  const Vec3 hand = s.agent(h).X_WL[arm.hand_link].translation();
  const Pose& re = r.frames.back().robot_eye;
  EXPECT_LT(testing::rayDistance(re.translation(), re.linear().col(0), hand), 0.03);
}

/// A rule may read an agent's beliefs: "human:isOn(target, table)" holds only when human1 itself
/// believes it, not when the robot knows it.
TEST(AttentionBehaviour, PatternsCanReadAPersonsBeliefs) {
  const auto file = std::filesystem::temp_directory_path() / "manava_attention_beliefs.yaml";
  std::ofstream(file) << "inform:\n  - {phase: show, look_at: [target], until: \"human:isOn(target, table)\"}\n";
  const AttentionRules rules = loadAttentionRules(file);
  ASSERT_EQ(rules.behaviours.at("inform").front().until.front().owner, "human");
  const world::Scene s = testing::sceneFromText(s16SceneYaml());
  AttentionBehaviour b(s, {"inform", "hrp2", "human1", "toy_dino"}, rules);
  FactStore st;
  EXPECT_EQ(b.step(st, 0.0).entity, "toy_dino");
  st.replaceGroup(kRobotOwner, "isOn", "toy_dino", {Assertion{"toy_dino", "isOn", "table", "", true}}, 0.1);
  b.step(st, 0.1);
  EXPECT_FALSE(b.outcome().has_value());  // the robot's fact is not the person's belief
  st.replaceGroup("human1", "isOn", "toy_dino", {Assertion{"toy_dino", "isOn", "table", "", true}}, 0.2);
  EXPECT_TRUE(b.step(st, 0.2).finished);
  ASSERT_TRUE(b.outcome().has_value());
  EXPECT_EQ(b.outcome()->status, Status::kExact);
  // An owner that is no agent of the scene is refused.
  std::ofstream(file) << "inform:\n  - {phase: show, look_at: [target], until: \"ghost:isOn(target, table)\"}\n";
  EXPECT_THROW(AttentionBehaviour(s, {"inform", "hrp2", "human1", "toy_dino"}, loadAttentionRules(file)), InputError);
}

TEST(AttentionBehaviour, RulesAreReadStrictly) {
  auto msg = [](const std::string& text) {
    const auto dir = std::filesystem::temp_directory_path() / "manava_attention_rules";
    std::filesystem::create_directories(dir);
    const auto file = dir / "a.yaml";
    std::ofstream(file) << text;
    try {
      loadAttentionRules(file);
    } catch (const InputError& e) {
      const std::string m = e.what();
      return m.substr(m.find("a.yaml"));
    }
    return std::string("accepted");
  };
  EXPECT_EQ(msg("share:\n  - {phase: s, look_at: [\"isLookingAt(human, ?)\"]}\n"), "accepted");
  const std::string pred = msg("share:\n  - {phase: s, look_at: [\"isStaringAt(human, ?)\"]}\n");
  EXPECT_NE(pred.find("a.yaml:2"), std::string::npos) << pred;
  EXPECT_NE(pred.find("isStaringAt"), std::string::npos) << pred;
  EXPECT_NE(msg("share:\n  - {phase: s, look_at: [\"isLookingAt(human, robot)\"]}\n").find("?"), std::string::npos);
  EXPECT_NE(msg("share:\n  - {phase: s, look_at: [somebody]}\n").find("role"), std::string::npos);
  EXPECT_NE(msg("share:\n  - {phase: s, look_at: [human], when: 1}\n").find("when"), std::string::npos);
  EXPECT_NE(msg("fetch:\n  - {phase: e, look_at: [human], on_timeout: later}\n").find("later"), std::string::npos);
  // A request naming an agent or target the scene lacks is refused before running.
  const world::Scene s = testing::sceneFromText(s16SceneYaml());
  EXPECT_THROW(AttentionBehaviour(s, {"fetch", "hrp2", "human1", "unicorn"}), InputError);
  EXPECT_THROW(AttentionBehaviour(s, {"stare", "hrp2", "human1", ""}), InputError);
  EXPECT_THROW(AttentionBehaviour(s, {"share", "hrp2", "nobody", ""}), InputError);
}

}  // namespace
}  // namespace manava::situation
