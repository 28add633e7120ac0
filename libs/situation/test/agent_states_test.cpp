// Agent states over time: the S14 replay (posture, hand mode, occupancy and motion with their
// assurance windows, asserted with times), a ±5 mm jitter stream that never flickers a motion fact,
// and a head turning to a mug (isLookingAt after t3).
#include <gtest/gtest.h>

#include "manava/situation/scenarios.h"
#include "test_util.h"

namespace manava::situation {
namespace {

using testing::timeline;
using Line = std::vector<std::pair<double, std::string>>;

/// Values only (times checked separately).
std::vector<std::string> values(const Line& l) {
  std::vector<std::string> v;
  for (const auto& [t, s] : l) v.push_back(s);
  return v;
}
double timeOf(const Line& l, const std::string& value, double after = -1) {
  for (const auto& [t, s] : l)
    if (s == value && t > after) return t;
  return -1;
}

class S14 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new Scenario(s14Scenario());
    replay_ = testing::replay(scenario_->scene_yaml, scenario_->stream_jsonl, false).release();
  }
  static void TearDownTestSuite() {
    delete replay_;
    delete scenario_;
  }
  const FactStore& store() const { return replay_->sa->store(); }
  double mark(const char* m) const { return scenario_->marks.at(m); }
  static Scenario* scenario_;
  static testing::Replay* replay_;
};
Scenario* S14::scenario_ = nullptr;
testing::Replay* S14::replay_ = nullptr;

TEST_F(S14, PostureSitsDownAndStandsUpAtHalfTheBend) {
  const Line p = timeline(store(), "human1", "hasPosture");
  ASSERT_EQ(values(p), (std::vector<std::string>{"standing", "sitting", "standing"}));
  // Linear bends over 1 s: half the sitting bend is reached mid-way (frames every 0.1 s); sitting
  // from the frame the bend reaches half, standing from the first frame below half.
  EXPECT_NEAR(p[1].first, mark("sit_start") + 0.5, 1e-9);
  EXPECT_NEAR(p[2].first, mark("stand_start") + 0.6, 1e-9);
}

TEST_F(S14, HandModeSequenceOfFig514And515) {
  const Line m = timeline(store(), "human1", "hasHandMode", "right_hand");
  EXPECT_EQ(values(m), (std::vector<std::string>{"restByPosture", "manipulation", "restOnSupport@human1",
                                                 "manipulation", "restByPosture", "manipulation", "restOnSupport@box",
                                                 "manipulation", "restOnSupport@table", "manipulation"}))
      << ::testing::PrintToString(m);
  const double t2 = defaultSituationParams().motion.t2;
  // Rest on a support needs the hand still in the torso frame for t2 after it arrived.
  // Fig 5.15: the hand on the lap. That move took 0.5 s < t3, so it never counted as motion and
  // the hand is still as soon as its 3-frame mean stops changing (0.3 s after the stop).
  EXPECT_NEAR(timeOf(m, "restOnSupport@human1"), mark("lap_end") + 0.3, 1e-9);
  const double on_box = timeOf(m, "restOnSupport@box");
  EXPECT_GE(on_box, mark("box_end") + t2 - 1e-9);
  EXPECT_LE(on_box, mark("box_end") + t2 + 0.35);
  const double on_table = timeOf(m, "restOnSupport@table");
  EXPECT_GE(on_table, mark("table_end") + t2 - 1e-9);
  EXPECT_LE(on_table, mark("table_end") + t2 + 0.35);
  // The left hand hangs down the whole time.
  EXPECT_EQ(values(timeline(store(), "human1", "hasHandMode", "left_hand")),
            (std::vector<std::string>{"restByPosture"}));
}

TEST_F(S14, OccupancyFreeThenHoldingTheTape) {
  const Line h = timeline(store(), "human1", "isHolding", "right_hand", "grey_tape");
  ASSERT_EQ(values(h), (std::vector<std::string>{"true@grey_tape"}));
  // Held once lifted clear of the table (on_gap 3 cm), early in the lift.
  EXPECT_GT(h[0].first, mark("lift_start"));
  EXPECT_LE(h[0].first, mark("lift_start") + 0.5);
  EXPECT_EQ(testing::valueOf(store(), "grey_tape", "isInHandOf", "human1", "right_hand"), "true");
  EXPECT_EQ(testing::valueOf(store(), "grey_tape", "isOn", "table"), "");
}

TEST_F(S14, MotionStatusWaitsForItsAssuranceWindows) {
  const auto& mp = defaultSituationParams().motion;
  const Line r = timeline(store(), "human1", "hasMotionStatus", "right_hand");
  // Every movement of the right hand that lasts 1 s: sitting down, standing up, to the box, to the
  // table, the lift. The 0.5 s moves to the lap and back never last t3: no "moving" for them.
  const std::vector<std::pair<const char*, const char*>> phases = {{"sit_start", "sit_end"},
                                                                   {"stand_start", "stand_end"},
                                                                   {"box_start", "box_end"},
                                                                   {"table_start", "table_end"},
                                                                   {"lift_start", "lift_end"}};
  std::vector<std::string> expect = {"notMoving"};
  for (std::size_t i = 0; i < phases.size(); ++i) expect.insert(expect.end(), {"moving", "notMoving"});
  ASSERT_EQ(values(r), expect) << ::testing::PrintToString(r);
  for (std::size_t i = 0; i < phases.size(); ++i) {
    const double start = mark(phases[i].first), end = mark(phases[i].second);
    const double moving = r[1 + 2 * i].first, still = r[2 + 2 * i].first;
    // Moving only after changes went on for t3 (the first change is seen one frame after the start).
    EXPECT_GE(moving, start + 0.1 + mp.t3 - 1e-9) << phases[i].first;
    EXPECT_LE(moving, start + 0.1 + mp.t3 + 0.05) << phases[i].first;
    // Not moving only after t2 without change (the 3-frame mean keeps changing 0.2 s after the stop).
    EXPECT_GE(still, end + mp.t2 - 1e-9) << phases[i].second;
    EXPECT_LE(still, end + 0.3 + mp.t2 + 0.05) << phases[i].second;
  }
  // The base never moves and the head never turns.
  EXPECT_EQ(values(timeline(store(), "human1", "hasMotionStatus", "whole_body")),
            (std::vector<std::string>{"notMoving"}));
  EXPECT_EQ(values(timeline(store(), "human1", "hasMotionStatus", "head")), (std::vector<std::string>{"notMoving"}));
}

TEST(Motion, FiveMillimetreJitterNeverFlickers) {
  const Scenario s = jitterScenario(20.0, 0.005, 7);
  const auto r = testing::replay(s.scene_yaml, s.stream_jsonl, false);
  int motion_changes = 0;
  for (const Change& c : r->sa->store().changes())
    if ((c.key.predicate == "hasMotionStatus" || c.key.predicate == "isMoving") && c.t > 0.0) ++motion_changes;
  EXPECT_EQ(motion_changes, 0);
  for (const Event& e : r->sa->store().events())
    EXPECT_NE(e.kind, Event::Kind::kStartMoving) << e.subject << " " << e.t;
  // The same stream with 3 cm jitter does flip them: the test can fail.
  const Scenario loud = jitterScenario(20.0, 0.03, 7);
  const auto r2 = testing::replay(loud.scene_yaml, loud.stream_jsonl, false);
  int loud_changes = 0;
  for (const Change& c : r2->sa->store().changes())
    if (c.key.predicate == "hasMotionStatus" && c.t > 0.0) ++loud_changes;
  EXPECT_GT(loud_changes, 0);
}

TEST(Attention, TurningTheHeadToAMugGivesIsLookingAtAfterT3) {
  const Scenario s = attentionScenario();
  const auto r = testing::replay(s.scene_yaml, s.stream_jsonl, false);
  const double t3 = defaultSituationParams().motion.t3;
  const Line l = timeline(r->sa->store(), "human1", "isLookingAt");
  ASSERT_EQ(values(l), (std::vector<std::string>{"true@book", "true@mug"})) << ::testing::PrintToString(l);
  EXPECT_NEAR(l[0].first, t3, 1e-9);  // the book from the first frame on, asserted after t3
  EXPECT_GE(l[1].first, s.marks.at("turn_start") + t3);
  EXPECT_LE(l[1].first, s.marks.at("turn_end") + t3 + 1e-9);
  // At turn_end + t3/2 the head is on the mug but the window has not passed: still the book.
  const auto mid = r->sa->store().query({kRobotOwner, "human1", "isLookingAt", "", s.marks.at("turn_end") + 0.5 * t3});
  ASSERT_EQ(mid.size(), 1u);
  EXPECT_EQ(mid[0].key.target, "book");
}

TEST(Attention, StretchedArmPointsAtTheObjectOnItsAxis) {
  world::Scene scene = testing::sceneFromText(R"(
name: pointing
workspace: {min: [-1.5, -1.5, 0.0], max: [3.0, 1.5, 2.5], cell: 0.05}
objects:
  - {id: shelf, type: furniture, shape: {box: [0.3, 2.0, 1.2]}, pose: {xyz: [2.6, 0, 0.6]}}
  - {id: vase, type: object, shape: {cylinder: {radius: 0.05, height: 0.2}}, pose: {xyz: [2.6, -0.25, 1.3]}}
  - {id: clock, type: object, shape: {box: [0.1, 0.1, 0.1]}, pose: {xyz: [2.6, 1.0, 1.3]}}
agents:
  - {id: human1, type: human, posture: standing, height: 1.75, pose: {xyz: [0, 0, 0], rpy: [0, 0, 0]}}
)");
  SituationAssessor sa(scene, defaultSituationParams(), {false, false});
  sa.start(0.0);
  EXPECT_TRUE(sa.store().group(kRobotOwner, "isPointingAt", "human1").empty());  // arms down
  // The right arm raised straight forward, about the vase's height: the vase lies on its axis,
  // the clock 20°+ off it.
  world::WorldFrame f;
  f.t = 0.1;
  f.joints["human1"]["r_shoulder_pitch"] = 85;
  sa.step(f, "point.jsonl");
  EXPECT_EQ(testing::valueOf(sa.store(), "human1", "isPointingAt", "vase", "right_hand"), "true");
  EXPECT_EQ(testing::valueOf(sa.store(), "human1", "isPointingAt", "clock", "right_hand"), "");
  EXPECT_EQ(testing::valueOf(sa.store(), "human1", "hasHandMode", "", "right_hand"), "manipulation");
}

/// Issue 11: pointing is computed for any agent with an arm. The PR2 stretches its right arm
/// straight ahead (its zero posture) towards a vase placed on that axis; a clock 30° off the axis
/// is not pointed at, and the folded left arm points at nothing.
TEST(Attention, RobotPointsWithAStretchedArmToo) {
  const std::string head =
      "name: robot-pointing\nworkspace: {min: [-1.5, -1.5, 0.0], max: [3.5, 1.5, 2.5], cell: 0.05}\n";
  const std::string robot =
      "agents:\n  - {id: pr2, type: robot, model: pr2, posture: rest, pose: {xyz: [0, 0, 0], rpy: [0, 0, 0]}}\n";
  // Where the stretched arm points, from forward kinematics of the robot alone.
  world::Scene probe = testing::sceneFromText(head + "objects: []\n" + robot);
  const AgentId pr2 = *probe.findAgent("pr2");
  for (const char* j : {"r_shoulder_pan", "r_shoulder_lift", "r_upper_arm_roll", "r_elbow_flex", "r_forearm_roll",
                        "r_wrist_flex", "r_wrist_roll"})
    probe.setAgentJoint(pr2, j, 0.0);
  const auto& arm = probe.agent(pr2).model->semantics.arms[0];
  const Vec3 sh = probe.agent(pr2).X_WL[arm.shoulder_link].translation();
  const Vec3 hand = probe.agent(pr2).X_WL[arm.hand_link].translation();
  const Vec3 axis = (hand - sh).normalized();
  const Vec3 vase = sh + 2.5 * axis;
  const double off = deg2rad(30);
  const Vec3 clock = sh + 2.5 * Vec3(std::cos(off), std::sin(off), 0);
  char objects[512];
  std::snprintf(objects, sizeof objects,
                "objects:\n  - {id: vase, type: object, shape: {box: [0.1, 0.1, 0.2]}, pose: {xyz: [%f, %f, %f]}}\n"
                "  - {id: clock, type: object, shape: {box: [0.1, 0.1, 0.1]}, pose: {xyz: [%f, %f, %f]}}\n",
                vase.x(), vase.y(), vase.z(), clock.x(), clock.y(), clock.z());
  world::Scene scene = testing::sceneFromText(head + objects + robot);
  SituationAssessor sa(scene, defaultSituationParams(), {false, false});
  sa.start(0.0);
  EXPECT_TRUE(sa.store().group(kRobotOwner, "isPointingAt", "pr2").empty());  // arms folded
  world::WorldFrame f;
  f.t = 0.1;
  for (const char* j : {"r_shoulder_lift", "r_elbow_flex", "r_wrist_flex"}) f.joints["pr2"][j] = 0;
  sa.step(f, "point.jsonl");
  // The independent check: the shoulder→hand ray of the posed robot crosses the vase's box only.
  const world::Agent& a = scene.agent(*scene.findAgent("pr2"));
  const Vec3 p0 = a.X_WL[arm.shoulder_link].translation();
  const Vec3 d = (a.X_WL[arm.hand_link].translation() - p0).normalized();
  ASSERT_TRUE(testing::rayHitsBox(p0, d, scene.entityAabb(*scene.findEntity("vase"))));
  ASSERT_FALSE(testing::rayHitsBox(p0, d, scene.entityAabb(*scene.findEntity("clock"))));
  EXPECT_EQ(testing::valueOf(sa.store(), "pr2", "isPointingAt", "vase", "right_hand"), "true");
  EXPECT_EQ(testing::valueOf(sa.store(), "pr2", "isPointingAt", "clock", "right_hand"), "");
  EXPECT_EQ(sa.store().group(kRobotOwner, "isPointingAt", "pr2").size(), 1u);  // not the folded left arm
}

}  // namespace
}  // namespace manava::situation
