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

std::vector<std::string> GuideParams::validate() const {
  std::vector<std::string> bad = params::validate(*this);
  const auto n = [](double x) { return params::detail::formatNumber(x); };
  if (!(thresholds.keep_mass < thresholds.wait_mass && thresholds.wait_mass <= thresholds.deviate_mass))
    bad.push_back("thresholds: expected keep_mass < wait_mass <= deviate_mass, got " + n(thresholds.keep_mass) + ", " +
                  n(thresholds.wait_mass) + ", " + n(thresholds.deviate_mass));
  if (prediction_step_s > prediction_horizon_s)
    bad.push_back("reengagement.prediction_step_s: expected a step <= prediction_horizon_s (" +
                  n(prediction_horizon_s) + "), got " + n(prediction_step_s));
  return bad;
}

nlohmann::json guideParamsJson(const GuideParams& p) {
  nlohmann::json j = params::toJson(p);
  j["transitions"] = nlohmann::json::array();
  for (const Transition& t : p.transitions) {
    j["transitions"].push_back({{"from", toString(t.from)},
                                {"to", toString(t.to)},
                                {"trigger", toString(t.trigger)},
                                {"hold_s", t.hold_s},
                                {"after_s", t.after_s},
                                {"reason", t.reason}});
  }
  return j;
}

GuideParams guideParamsFromYaml(const YamlValue& doc) {
  GuideParams p;
  {
    // The field list plus `transitions`, a list read below.
    IssueCollector numbers;
    params::detail::readFieldList(
        doc,
        [&](auto&& visit) {
          GuideParams::fields(p, visit);
          visit("transitions", p, params::alias([](const YamlValue&, GuideParams&, IssueCollector&) {}));
        },
        numbers);
    numbers.throwIfAny();
  }
  const auto n = [](double x) { return params::detail::formatNumber(x); };
  const BeliefThresholds& m = p.thresholds;
  if (!(m.keep_mass < m.wait_mass && m.wait_mass <= m.deviate_mass)) {
    const YamlValue t = doc.at("thresholds");
    const YamlValue at = t.find("wait_mass") ? t.at("wait_mass") : t;
    at.fail("keep_mass < wait_mass <= deviate_mass", n(m.keep_mass) + ", " + n(m.wait_mass) + ", " + n(m.deviate_mass));
  }
  if (p.prediction_step_s > p.prediction_horizon_s) {
    const YamlValue r = doc.at("reengagement");
    const YamlValue at = r.find("prediction_step_s") ? r.at("prediction_step_s") : r;
    at.fail("a step in [0.01, prediction_horizon_s] s", at.describe());
  }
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
