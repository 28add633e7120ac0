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
  EXPECT_EQ(values(m), (std::vector<std::string>{"restByPosture", "manipulation", "restOnSupport@box", "manipulation",
                                                 "restOnSupport@table", "manipulation"}))
      << ::testing::PrintToString(m);
  const double t2 = defaultSituationParams().motion.t2;
  // Rest on a support needs the hand still in the torso frame for t2 after it arrived.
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
  // Every movement of the right hand: sitting down, standing up, to the box, to the table, the lift.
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

}  // namespace
}  // namespace manava::situation
