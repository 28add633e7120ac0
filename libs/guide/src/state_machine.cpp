#include "manava/guide/state_machine.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "manava/core/file_io.h"
#include "manava/core/params.h"

namespace manava::guide {
namespace {

constexpr std::array<const char*, kGuideStateCount> kStateNames = {"guide",  "slow",  "wait", "deviate",
                                                                   "search", "break", "done"};
constexpr std::array<const char*, kTriggerCount> kTriggerNames = {
    "always",      "in_keep_band", "in_slow_band", "belief_stop",  "resume_ok",  "leave_taking", "person_lost",
    "person_seen", "reengaged",    "suspending",   "at_last_seen", "disengaged", "goal_reached"};

std::string joined(const auto& names) {
  std::string s;
  for (const char* n : names) s += (s.empty() ? "" : ", ") + std::string(n);
  return s;
}

VarianceSet readVariance(const YamlValue& v, bool need_speed) {
  v.allowOnly({"var_x", "var_y", "var_angle", "var_speed"});
  VarianceSet out;
  out.var_x = v.at("var_x").asPositive();
  out.var_y = v.at("var_y").asPositive();
  out.var_angle = v.at("var_angle").asPositive();
  if (need_speed) {
    out.var_speed = v.at("var_speed").asPositive();
  } else if (auto s = v.find("var_speed")) {
    out.var_speed = s->asPositive();
  }
  return out;
}

double readMass(const YamlValue& v) {
  const double p = v.asDouble();
  if (!(p > 0.0 && p < 1.0)) v.fail("a probability mass in (0, 1)", v.describe());
  return p;
}

}  // namespace

const char* toString(GuideState s) { return kStateNames[static_cast<int>(s)]; }

std::optional<GuideState> guideStateFromString(const std::string& s) {
  for (int i = 0; i < kGuideStateCount; ++i) {
    if (s == kStateNames[i]) return static_cast<GuideState>(i);
  }
  return std::nullopt;
}

const char* toString(Trigger t) { return kTriggerNames[static_cast<int>(t)]; }

std::optional<Trigger> triggerFromString(const std::string& s) {
  for (int i = 0; i < kTriggerCount; ++i) {
    if (s == kTriggerNames[i]) return static_cast<Trigger>(i);
  }
  return std::nullopt;
}

std::vector<const Transition*> GuideParams::from(GuideState s) const {
  std::vector<const Transition*> out;
  for (const Transition& t : transitions) {
    if (t.from == s) out.push_back(&t);
  }
  return out;
}

GuideParams guideParamsFromYaml(const YamlValue& doc) {
  doc.allowOnly({"variances", "thresholds", "speeds", "perception", "reengagement", "search", "driving", "tracking",
                 "transitions"});
  GuideParams p;
  {
    const YamlValue v = doc.at("variances");
    v.allowOnly({"mentor", "narrow", "resume", "passing", "meeting"});
    p.variances.mentor = readVariance(v.at("mentor"), true);
    p.variances.narrow = readVariance(v.at("narrow"), true);
    p.variances.resume = readVariance(v.at("resume"), true);
    p.variances.passing = readVariance(v.at("passing"), true);
    p.variances.meeting = readVariance(v.at("meeting"), false);
  }
  {
    const YamlValue t = doc.at("thresholds");
    t.allowOnly({"keep_mass", "wait_mass", "deviate_mass", "passing_mass", "meeting_mass"});
    p.thresholds.keep_mass = readMass(t.at("keep_mass"));
    p.thresholds.wait_mass = readMass(t.at("wait_mass"));
    p.thresholds.deviate_mass = readMass(t.at("deviate_mass"));
    p.thresholds.passing_mass = readMass(t.at("passing_mass"));
    p.thresholds.meeting_mass = readMass(t.at("meeting_mass"));
    if (!(p.thresholds.keep_mass < p.thresholds.wait_mass && p.thresholds.wait_mass <= p.thresholds.deviate_mass)) {
      t.at("wait_mass")
          .fail("keep_mass < wait_mass <= deviate_mass", std::to_string(p.thresholds.keep_mass) + ", " +
                                                             std::to_string(p.thresholds.wait_mass) + ", " +
                                                             std::to_string(p.thresholds.deviate_mass));
    }
  }
  {
    const YamlValue s = doc.at("speeds");
    s.allowOnly({"nominal_mps", "deviate_mps", "fetch_mps", "stop_fraction"});
    p.nominal_speed_mps = s.at("nominal_mps").asPositive();
    p.deviate_speed_mps = s.at("deviate_mps").asPositive();
    p.fetch_speed_mps = s.at("fetch_mps").asPositive();
    const YamlValue f = s.at("stop_fraction");
    p.stop_speed_fraction = f.asNonNegative();
    if (p.stop_speed_fraction >= 1.0) f.fail("a fraction in [0, 1)", f.describe());
  }
  {
    const YamlValue s = doc.at("perception");
    s.allowOnly({"moving_mps", "closing_mps", "narrow_clearance_m", "passing_heading_deg", "passing_lateral_m",
                 "fov_half_deg", "trend_window_s"});
    p.moving_mps = s.at("moving_mps").asPositive();
    p.closing_mps = s.at("closing_mps").asNonNegative();
    p.narrow_clearance_m = s.at("narrow_clearance_m").asNonNegative();
    p.passing_heading_deg = s.at("passing_heading_deg").asPositive();
    p.passing_lateral_m = s.at("passing_lateral_m").asPositive();
    p.fov_half_deg = s.at("fov_half_deg").asPositive();
    p.trend_window_s = s.at("trend_window_s").asPositive();
  }
  {
    const YamlValue s = doc.at("reengagement");
    s.allowOnly({"prediction_horizon_s", "prediction_step_s", "side_offset_m", "side_ahead_m", "front_offset_m",
                 "exit_offset_m", "with_person_m", "side_dead_band_m", "goal_ahead_deg", "chord_check_from_m",
                 "chord_clearance_m"});
    p.prediction_horizon_s = s.at("prediction_horizon_s").asPositive();
    p.prediction_step_s = s.at("prediction_step_s").asPositive();
    // Bounded work: predictions cost horizon / step steps per decision.
    if (p.prediction_horizon_s > 60.0)
      s.at("prediction_horizon_s").fail("a horizon in (0, 60] s", s.at("prediction_horizon_s").describe());
    if (p.prediction_step_s < 0.01 || p.prediction_step_s > p.prediction_horizon_s)
      s.at("prediction_step_s").fail("a step in [0.01, prediction_horizon_s] s", s.at("prediction_step_s").describe());
    p.side_offset_m = s.at("side_offset_m").asPositive();
    p.side_ahead_m = s.at("side_ahead_m").asDouble();
    p.front_offset_m = s.at("front_offset_m").asPositive();
    p.exit_offset_m = s.at("exit_offset_m").asPositive();
    p.with_person_m = s.at("with_person_m").asPositive();
    if (auto x = s.find("side_dead_band_m")) p.side_dead_band_m = x->asNonNegative();
    if (auto x = s.find("goal_ahead_deg")) {
      p.goal_ahead_deg = x->asNonNegative();
      if (p.goal_ahead_deg > 180.0) x->fail("an angle in [0, 180] degrees", x->describe());
    }
    if (auto x = s.find("chord_check_from_m")) p.chord_check_from_m = x->asNonNegative();
    if (auto x = s.find("chord_clearance_m")) p.chord_clearance_m = x->asNonNegative();
  }
  if (auto s = doc.find("driving")) {
    s->allowOnly({"fetch_near_m", "in_the_way_cos", "in_the_way_gap_m", "chase_stop_m"});
    if (auto x = s->find("fetch_near_m")) p.fetch_near_m = x->asNonNegative();
    if (auto x = s->find("in_the_way_cos")) {
      p.in_the_way_cos = x->asDouble();
      if (p.in_the_way_cos < -1.0 || p.in_the_way_cos > 1.0) x->fail("a cosine in [-1, 1]", x->describe());
    }
    if (auto x = s->find("in_the_way_gap_m")) p.in_the_way_gap_m = x->asNonNegative();
    if (auto x = s->find("chase_stop_m")) p.chase_stop_m = x->asNonNegative();
  }
  {
    const YamlValue s = doc.at("search");
    s.allowOnly({"last_seen_radius_m"});
    p.last_seen_radius_m = s.at("last_seen_radius_m").asPositive();
  }
  if (auto s = doc.find("tracking")) params::readYaml(*s, p.tracking);
  IssueCollector issues;
  const YamlValue list = doc.at("transitions");
  if (!list.isSequence() || list.size() == 0) list.fail("a non-empty list of transitions", list.describe());
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YamlValue e = list[i];
    e.allowOnly({"from", "to", "trigger", "hold_s", "after_s", "reason"});
    Transition t;
    const auto state = [&](const char* key) {
      const YamlValue v = e.at(key);
      const auto s = guideStateFromString(v.asString());
      if (!s) issues.add(v.issue("a state (" + joined(kStateNames) + ")", v.describe()));
      return s.value_or(GuideState::kGuide);
    };
    t.from = state("from");
    t.to = state("to");
    const YamlValue tr = e.at("trigger");
    const auto trig = triggerFromString(tr.asString());
    if (!trig) issues.add(tr.issue("a trigger (" + joined(kTriggerNames) + ")", tr.describe()));
    t.trigger = trig.value_or(Trigger::kAlways);
    if (auto h = e.find("hold_s")) t.hold_s = h->asNonNegative();
    if (auto a = e.find("after_s")) t.after_s = a->asNonNegative();
    t.reason = e.at("reason").asString();
    if (t.from == GuideState::kBreak || t.from == GuideState::kDone) {
      issues.add(e.at("from").issue("a non-final state (break and done end the run)", e.at("from").describe()));
    }
    p.transitions.push_back(t);
  }
  issues.throwIfAny();
  for (GuideState s :
       {GuideState::kGuide, GuideState::kSlow, GuideState::kWait, GuideState::kDeviate, GuideState::kSearch}) {
    const bool out = std::any_of(p.transitions.begin(), p.transitions.end(),
                                 [&](const Transition& t) { return t.from == s && t.to != s; });
    if (!out) list.fail(std::string("a transition out of state '") + toString(s) + "'", "none");
  }
  return p;
}

GuideParams loadGuideParams(const std::filesystem::path& path) { return guideParamsFromYaml(loadYamlFile(path)); }

GuideParams defaultGuideParams() { return loadGuideParams(dataDir() / "guide" / "guide.yaml"); }

StateMachine::StateMachine(GuideParams params, GuideState initial, double t0)
    : params_(std::move(params)), state_(initial), entered_(t0) {
  history_.push_back({t0, initial, "start: joint commitment established"});
}

std::optional<StateChange> StateMachine::update(double t, const TriggerValues& tv) {
  for (int i = 0; i < kTriggerCount; ++i) {
    if (tv.value[i] && !was_true_[i]) true_since_[i] = t;
    was_true_[i] = tv.value[i];
  }
  if (state_ == GuideState::kBreak || state_ == GuideState::kDone) return std::nullopt;
  for (const Transition* tr : params_.from(state_)) {
    const int k = static_cast<int>(tr->trigger);
    if (!tv.value[k]) continue;
    const double since =
        tr->trigger == Trigger::kDisengaged ? tv.disengaged_since_s : std::max(true_since_[k], entered_);
    if (t - since + 1e-9 < tr->hold_s) continue;
    if (t - entered_ + 1e-9 < tr->after_s) continue;
    state_ = tr->to;
    entered_ = t;
    StateChange c{t, tr->to, tr->reason};
    history_.push_back(c);
    return c;
  }
  return std::nullopt;
}

}  // namespace manava::guide
