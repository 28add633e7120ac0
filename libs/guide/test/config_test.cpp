// The guide's parameters and state machine as data: the bundled file, strict loading errors,
// and the hold/timeout semantics of the transition table.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "manava/core/file_io.h"
#include "manava/guide/state_machine.h"

namespace manava::guide {
namespace {

using ::testing::HasSubstr;

std::string bundled() { return readTextFile(dataDir() / "guide" / "guide.yaml"); }

GuideParams parse(const std::string& text) { return guideParamsFromYaml(parseYamlString(text, "guide.yaml")); }

/// Replaces the first occurrence of `from` (which must exist) in the bundled file.
std::string edited(const std::string& from, const std::string& to) {
  std::string s = bundled();
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) s.replace(pos, from.size(), to);
  return s;
}

std::string errorOf(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.formatAll();
  }
  return "";
}

TEST(GuideParams, BundledFileHasTheThesisVarianceSets) {
  const GuideParams p = defaultGuideParams();
  EXPECT_DOUBLE_EQ(p.variances.mentor.var_x, 3.5);
  EXPECT_DOUBLE_EQ(p.variances.mentor.var_y, 1.75);
  EXPECT_NEAR(p.variances.mentor.var_angle, 2 * kPi / 3, 1e-6);
  EXPECT_DOUBLE_EQ(p.variances.mentor.var_speed, 1.0);
  EXPECT_NEAR(p.variances.narrow.var_angle, kPi, 1e-6);
  EXPECT_NEAR(p.variances.resume.var_angle, kPi / 2, 1e-6);
  EXPECT_DOUBLE_EQ(p.variances.resume.var_speed, 0.5);
  EXPECT_NEAR(p.variances.passing.var_angle, 5 * kPi / 6, 1e-6);
  EXPECT_NEAR(p.thresholds.deviate(), 3.357, 1e-3);
  // Every non-final state has a way out; the table names the states of the issue.
  for (GuideState s :
       {GuideState::kGuide, GuideState::kSlow, GuideState::kWait, GuideState::kDeviate, GuideState::kSearch}) {
    EXPECT_FALSE(p.from(s).empty()) << toString(s);
  }
}

TEST(GuideParams, UnknownTopLevelKeyIsRejected) {
  EXPECT_THAT(errorOf(bundled() + "colour: blue\n"), HasSubstr("colour"));
}

TEST(GuideParams, UnknownStateNamesTheKeyAndTheChoices) {
  const std::string e = errorOf(edited("{from: guide, to: done", "{from: mentorr, to: done"));
  EXPECT_THAT(e, HasSubstr("from"));
  EXPECT_THAT(e, HasSubstr("mentorr"));
  EXPECT_THAT(e, HasSubstr("guide, slow, wait, deviate, search, break, done"));
}

TEST(GuideParams, UnknownTriggerIsRejected) {
  const std::string e = errorOf(edited("trigger: goal_reached", "trigger: goal_reachd"));
  EXPECT_THAT(e, HasSubstr("trigger"));
  EXPECT_THAT(e, HasSubstr("goal_reachd"));
}

TEST(GuideParams, BadNumbersAreRejectedWithTheirKey) {
  EXPECT_THAT(errorOf(edited("var_x: 3.5, var_y: 1.75, var_angle: 2.0943951",
                             "var_x: -3.5, var_y: 1.75, var_angle: 2.0943951")),
              HasSubstr("var_x"));
  EXPECT_THAT(errorOf(edited("keep_mass: 0.35", "keep_mass: 1.35")), HasSubstr("keep_mass"));
  EXPECT_THAT(errorOf(edited("keep_mass: 0.35", "keep_mass: 0.48")), HasSubstr("keep_mass < wait_mass"));
  EXPECT_THAT(errorOf(edited("hold_s: 1.0", "hold_s: -1.0")), HasSubstr("hold_s"));
}

TEST(GuideParams, MissingReasonAndFinalStateSourcesAreRejected) {
  EXPECT_THAT(errorOf(edited(", reason: \"goal reached\"}", "}")), HasSubstr("reason"));
  EXPECT_THAT(errorOf(edited("{from: guide, to: done", "{from: break, to: done")), HasSubstr("non-final"));
}

TEST(GuideParams, StateWithoutAWayOutIsRejected) {
  // Drop every transition out of search.
  std::istringstream in(bundled());
  std::string line;
  std::string text;
  while (std::getline(in, line)) {
    if (line.find("{from: search") == std::string::npos) text += line + "\n";
  }
  EXPECT_THAT(errorOf(text), HasSubstr("transition out of state 'search'"));
}

TEST(GuideParams, BundledDrivingAndTrackingBlocksSayWhatTheCodeSays) {
  // The numbers that used to be literals in guide_controller.cpp / reengage.cpp are data now;
  // the bundled file and the built-in defaults must agree (runs did not change with the move).
  const GuideParams file = defaultGuideParams();
  const GuideParams code;
  EXPECT_DOUBLE_EQ(file.fetch_near_m, code.fetch_near_m);
  EXPECT_DOUBLE_EQ(file.in_the_way_cos, code.in_the_way_cos);
  EXPECT_DOUBLE_EQ(file.in_the_way_gap_m, code.in_the_way_gap_m);
  EXPECT_DOUBLE_EQ(file.chase_stop_m, code.chase_stop_m);
  EXPECT_DOUBLE_EQ(file.side_dead_band_m, code.side_dead_band_m);
  EXPECT_DOUBLE_EQ(file.goal_ahead_deg, code.goal_ahead_deg);
  EXPECT_DOUBLE_EQ(file.chord_check_from_m, code.chord_check_from_m);
  EXPECT_DOUBLE_EQ(file.chord_clearance_m, code.chord_clearance_m);
  const navigation::PathTrackerParams& f = file.tracking;
  const navigation::PathTrackerParams& c = code.tracking;
  EXPECT_DOUBLE_EQ(f.lookahead_m, c.lookahead_m);
  EXPECT_DOUBLE_EQ(f.turn_gain, c.turn_gain);
  EXPECT_DOUBLE_EQ(f.turn_in_place_rad, c.turn_in_place_rad);
  EXPECT_DOUBLE_EQ(f.slow_down_m, c.slow_down_m);
  EXPECT_DOUBLE_EQ(f.min_speed_fraction, c.min_speed_fraction);
  EXPECT_EQ(f.progress_window, c.progress_window);
  EXPECT_DOUBLE_EQ(f.turn_speed_fraction, c.turn_speed_fraction);
  EXPECT_DOUBLE_EQ(f.approach_speed_per_m, c.approach_speed_per_m);
  EXPECT_DOUBLE_EQ(f.approach_min_mps, c.approach_min_mps);
  EXPECT_DOUBLE_EQ(f.stop_within_m, c.stop_within_m);
  // The guide's profile differs from the navigation robots' (creeps on while turning).
  EXPECT_GT(c.turn_speed_fraction, navigation::PathTrackerParams{}.turn_speed_fraction);
}

TEST(GuideParams, DrivingAndTrackingValuesAreReadAndCheckedByKey) {
  const GuideParams p = parse(edited("  lookahead_m: 0.5\n", "  lookahead_m: 0.8\n"));
  EXPECT_DOUBLE_EQ(p.tracking.lookahead_m, 0.8);
  const GuideParams q = parse(edited("  chase_stop_m: 1.2 ", "  chase_stop_m: 2.0 "));
  EXPECT_DOUBLE_EQ(q.chase_stop_m, 2.0);
  EXPECT_THAT(errorOf(edited("  turn_gain: 2.5\n", "  turn_gain: -1\n")), HasSubstr("turn_gain"));
  EXPECT_THAT(errorOf(edited("  turn_gain: 2.5\n", "  turn_gian: 2.5\n")), HasSubstr("turn_gian"));
  EXPECT_THAT(errorOf(edited("  in_the_way_cos: 0.7 ", "  in_the_way_cos: 1.5 ")), HasSubstr("in_the_way_cos"));
  EXPECT_THAT(errorOf(edited("  goal_ahead_deg: 30 ", "  goal_ahead_deg: 200 ")), HasSubstr("goal_ahead_deg"));
  // Both blocks are optional: a file without them keeps the defaults.
  std::string s = bundled();
  s.erase(s.find("driving:"), s.find("# First matching transition") - s.find("driving:"));
  const GuideParams d = parse(s);
  EXPECT_DOUBLE_EQ(d.tracking.approach_min_mps, GuideParams{}.tracking.approach_min_mps);
  EXPECT_DOUBLE_EQ(d.fetch_near_m, GuideParams{}.fetch_near_m);
}

// One field list (state_machine.h GuideParams::fields) drives the reader, the echo and the checks:
// the echo of the bundled file, transitions included, reads back to the same parameters.
TEST(GuideParams, EchoOfTheBundledFileReadsBackToTheSame) {
  const GuideParams p = defaultGuideParams();
  const nlohmann::json echo = guideParamsJson(p);
  EXPECT_DOUBLE_EQ(echo.at("speeds").at("nominal_mps").get<double>(), 0.7);
  EXPECT_DOUBLE_EQ(echo.at("tracking").at("turn_in_place_deg").get<double>(), 60.0);
  EXPECT_EQ(echo.at("transitions").size(), p.transitions.size());
  const GuideParams back = parse(echo.dump());
  EXPECT_EQ(guideParamsJson(back), echo);
  EXPECT_TRUE(back.validate().empty());
  ASSERT_EQ(back.transitions.size(), p.transitions.size());
  for (std::size_t i = 0; i < p.transitions.size(); ++i) {
    EXPECT_EQ(back.transitions[i].trigger, p.transitions[i].trigger) << i;
    EXPECT_EQ(back.transitions[i].reason, p.transitions[i].reason) << i;
    EXPECT_EQ(back.transitions[i].hold_s, p.transitions[i].hold_s) << i;
  }
  // The bundled numbers are the code's defaults, except the transitions and the variance angles
  // written with 8 digits (2.0943951 for 2π/3).
  nlohmann::json code = guideParamsJson(GuideParams{});
  nlohmann::json file = echo;
  file.erase("transitions");
  code.erase("transitions");
  for (auto* j : {&file, &code})
    for (auto& [name, set] : (*j)["variances"].items()) set.erase("var_angle");
  EXPECT_EQ(file, code);
}

TEST(GuideParams, SectionValuesNameKeyAndLine) {
  EXPECT_THAT(errorOf(edited("  fetch_mps: 0.45 ", "  fetch_mps: 0 ")),
              HasSubstr(":20:14: key 'speeds.fetch_mps': expected a number > 0, got 0"));
  EXPECT_THAT(errorOf(edited("  stop_fraction: 0.1 ", "  stop_fraction: 1 ")),
              HasSubstr("key 'speeds.stop_fraction': expected a number in [0, 1), got 1"));
  EXPECT_THAT(errorOf(edited("  prediction_step_s: 0.25", "  prediction_step_s: 9")),
              HasSubstr("key 'reengagement.prediction_step_s': expected a step in [0.01, prediction_horizon_s] s"));
  EXPECT_THAT(errorOf(edited("  moving_mps: 0.2 ", "  walking_mps: 0.2 ")),
              HasSubstr("key 'perception.walking_mps': expected one of the keys moving_mps"));
  GuideParams p = defaultGuideParams();
  p.thresholds.wait_mass = 0.3;
  ASSERT_EQ(p.validate().size(), 1u);
  EXPECT_THAT(p.validate()[0], HasSubstr("keep_mass < wait_mass <= deviate_mass"));
}

TEST(GuideParams, MissingFileIsAnInputError) { EXPECT_THROW(loadGuideParams("/nonexistent/guide.yaml"), InputError); }

GuideParams tiny() {
  GuideParams p;
  p.transitions = {{GuideState::kGuide, GuideState::kWait, Trigger::kBeliefStop, 0.0, 0.0, "stop"},
                   {GuideState::kWait, GuideState::kGuide, Trigger::kResumeOk, 0.5, 0.0, "resume"},
                   {GuideState::kWait, GuideState::kBreak, Trigger::kDisengaged, 3.0, 0.0, "break"},
                   {GuideState::kWait, GuideState::kDeviate, Trigger::kAlways, 0.0, 2.0, "timeout"}};
  return p;
}

TEST(StateMachine, HoldCountsFromStateEntryNotBefore) {
  const GuideParams p = tiny();
  StateMachine sm(p);
  TriggerValues tv;
  tv[Trigger::kResumeOk] = true;  // true already while guiding
  EXPECT_FALSE(sm.update(0.0, tv));
  tv[Trigger::kBeliefStop] = true;
  ASSERT_TRUE(sm.update(0.1, tv));
  EXPECT_EQ(sm.state(), GuideState::kWait);
  tv[Trigger::kBeliefStop] = false;
  EXPECT_FALSE(sm.update(0.3, tv));  // resume has held 0.2 s since entering wait
  const auto c = sm.update(0.6, tv);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->state, GuideState::kGuide);
  EXPECT_EQ(c->reason, "resume");
}

TEST(StateMachine, TimeoutAndPersistentDisengagement) {
  const GuideParams p = tiny();
  StateMachine sm(p);
  TriggerValues tv;
  tv[Trigger::kBeliefStop] = true;
  tv[Trigger::kAlways] = true;
  sm.update(1.0, tv);
  ASSERT_EQ(sm.state(), GuideState::kWait);
  // Disengaged since t = -5 (an earlier state): its 3 s hold is already met.
  tv[Trigger::kDisengaged] = true;
  tv.disengaged_since_s = -5.0;
  const auto c = sm.update(1.1, tv);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->state, GuideState::kBreak);
  EXPECT_FALSE(sm.update(2.0, tv));  // break is final
  // Without the disengagement, the after_s timeout of wait fires at 2 s in the state.
  StateMachine sm2(p);
  TriggerValues tv2;
  tv2[Trigger::kBeliefStop] = true;
  tv2[Trigger::kAlways] = true;
  sm2.update(0.0, tv2);
  EXPECT_FALSE(sm2.update(1.9, tv2));
  const auto c2 = sm2.update(2.0, tv2);
  ASSERT_TRUE(c2);
  EXPECT_EQ(c2->state, GuideState::kDeviate);
}

// The machine keeps its own parameters: built from a temporary (which dies at the end of the
// full expression) it still runs its table, and later changes to the caller's object do not
// reach it. With a reference member this read freed memory (ASan: stack-use-after-scope).
TEST(StateMachine, HoldsItsParametersByValue) {
  StateMachine from_temporary(tiny());
  TriggerValues tv;
  tv[Trigger::kBeliefStop] = true;
  const auto c = from_temporary.update(0.1, tv);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->state, GuideState::kWait);
  EXPECT_EQ(from_temporary.params().transitions.size(), 4u);

  GuideParams p = tiny();
  StateMachine sm(p);
  p.transitions.clear();  // the caller's copy changes; the machine's does not
  EXPECT_TRUE(sm.update(0.1, tv));
  EXPECT_EQ(sm.state(), GuideState::kWait);
}

}  // namespace
}  // namespace manava::guide
