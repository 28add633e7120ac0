// The guide state machine as data (thesis §6.4.4–§6.4.9; spec ch06 §11.12): states, named
// triggers, and an ordered transition table read from data/guide/guide.yaml. The controller
// evaluates the triggers each cycle; the machine picks the first transition of the current state
// whose trigger has held for `hold_s` and whose state has lasted `after_s`.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "manava/core/params.h"
#include "manava/core/yaml_input.h"
#include "manava/guide/belief.h"
#include "manava/navigation/path_tracker.h"

namespace manava::guide {

/// Robot states. kGuide is the thesis's *mentor* state (the person in *follow*).
enum class GuideState { kGuide, kSlow, kWait, kDeviate, kSearch, kBreak, kDone };
inline constexpr int kGuideStateCount = 7;
const char* toString(GuideState s);
std::optional<GuideState> guideStateFromString(const std::string& s);

/// Conditions the controller evaluates every cycle (docs/guide.md lists their definitions).
enum class Trigger {
  kAlways,       ///< true (use with after_s for plain timeouts)
  kInKeepBand,   ///< D (context set) below the keep threshold
  kInSlowBand,   ///< D between keep and wait thresholds
  kBeliefStop,   ///< D at or beyond the wait threshold, or the slowed speed below the floor
  kResumeOk,     ///< D with the tightened resume set below the wait threshold
  kLeaveTaking,  ///< D (mentor set) beyond the deviation threshold, person walking, not closing in
  kPersonLost,   ///< the guided person is not visible
  kPersonSeen,   ///< the guided person is visible
  kReengaged,    ///< D (context set) below the wait threshold while deviating
  kSuspending,   ///< the person's activity is classified suspending (Case I/II/III)
  kAtLastSeen,   ///< searching: at the last seen place (or stuck) and the person still unseen
  kDisengaged,   ///< not guiding (wait/deviate/search); holds across those states
  kGoalReached,  ///< the robot is at the goal
};
inline constexpr int kTriggerCount = 13;
const char* toString(Trigger t);
std::optional<Trigger> triggerFromString(const std::string& s);

struct Transition {
  GuideState from = GuideState::kGuide;
  GuideState to = GuideState::kGuide;
  Trigger trigger = Trigger::kAlways;
  double hold_s = 0.0;   ///< the trigger must have held this long (since it became true, or since state entry)
  double after_s = 0.0;  ///< the state must have lasted this long
  std::string reason;    ///< recorded in states[] when taken
};

/// Every number of the guide (all documented in data/guide/guide.yaml and docs/guide.md).
struct GuideParams {
  VarianceSets variances;
  BeliefThresholds thresholds;
  double nominal_speed_mps = 0.7;
  double deviate_speed_mps = 0.9;      ///< human-reaching speed
  double fetch_speed_mps = 0.45;       ///< after the last deviation point (human-fetching)
  double stop_speed_fraction = 0.1;    ///< slow → wait when the belief scale falls below this
  double moving_mps = 0.2;             ///< a person slower than this is standing
  double closing_mps = 0.15;           ///< approach speed toward the robot that means "coming back"
  double narrow_clearance_m = 1.0;     ///< robot clearance below which the narrow set applies
  double passing_heading_deg = 135.0;  ///< Case III: heading difference beyond this
  double passing_lateral_m = 2.0;      ///< Case III: lateral offset below this
  double fov_half_deg = 90.0;          ///< Case II: robot within this angle of the person's heading
  double trend_window_s = 0.5;         ///< "decreasing" compares with the value this long ago
  double prediction_horizon_s = 8.0;   ///< meeting-point prediction horizon
  double prediction_step_s = 0.25;
  double side_offset_m = 1.1;       ///< P1/P2: lateral offset of the accompanying points
  double side_ahead_m = 0.4;        ///< P1/P2: how far ahead of the person
  double front_offset_m = 1.8;      ///< P0: front (following-region) point
  double exit_offset_m = 1.5;       ///< P3: exit point from the goal-side point toward P_IG
  double last_seen_radius_m = 0.6;  ///< search: "at the last seen place"
  double with_person_m = 3.5;       ///< goal reached *with* the person: person within this
  double goal_tolerance_m = 0.3;
  // Driving (guide.yaml `driving:`, optional; these are the defaults).
  double fetch_near_m = 1.2;       ///< deviating: within this of a visible person, fetch speed already
  double in_the_way_cos = 0.7;     ///< the guided person is "in the way" within acos(this) ≈ 45.6° ahead …
  double in_the_way_gap_m = 0.35;  ///< … and nearer than this body gap: the robot stops
  double chase_stop_m = 1.2;       ///< follow-person baseline: stops this near the person it chases
  // Deviation geometry (guide.yaml `reengagement:`, optional keys).
  double side_dead_band_m = 0.3;    ///< |lateral| below this is "on the axis" (the side falls back)
  double goal_ahead_deg = 30.0;     ///< P_IG within this of the person's heading: "straight ahead"
  double chord_check_from_m = 1.2;  ///< the first chord is checked for personal space beyond this
  double chord_clearance_m = 0.9;   ///< … and must keep this from the person at the meeting point
  /// How the guide tracks its path (guide.yaml `tracking:`, optional): slower than the robots of
  /// the navigation layer near the end, and it keeps creeping while it turns so the person sees
  /// it go on.
  navigation::PathTrackerParams tracking{.lookahead_m = 0.5,
                                         .turn_gain = 2.5,
                                         .turn_in_place_rad = deg2rad(60.0),
                                         .slow_down_m = 0.6,
                                         .min_speed_fraction = 1.0,
                                         .progress_window = 60,
                                         .turn_speed_fraction = 0.1,
                                         .approach_speed_per_m = 1.0,
                                         .approach_min_mps = 0.15,
                                         .stop_within_m = 0.05};
  std::vector<Transition> transitions;  ///< a list: read by guideParamsFromYaml, echoed by guideParamsJson

  /// Transitions leaving `s`, in file order.
  std::vector<const Transition*> from(GuideState s) const;

  /// guide.yaml's sections over the fields above (one list for the reader, the echo, the checks).
  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("variances", p.variances);
    v("thresholds", p.thresholds);
    v("speeds", p, params::section([](auto& p, auto&& v) {
        v("nominal_mps", p.nominal_speed_mps, params::positive());
        v("deviate_mps", p.deviate_speed_mps, params::positive());
        v("fetch_mps", p.fetch_speed_mps, params::positive());
        v("stop_fraction", p.stop_speed_fraction, params::halfOpen(params::fraction()));
      }));
    v("perception", p, params::section([](auto& p, auto&& v) {
        v("moving_mps", p.moving_mps, params::positive());
        v("closing_mps", p.closing_mps, params::nonNegative());
        v("narrow_clearance_m", p.narrow_clearance_m, params::nonNegative());
        v("passing_heading_deg", p.passing_heading_deg, params::range(0, 180, true));
        v("passing_lateral_m", p.passing_lateral_m, params::positive());
        v("fov_half_deg", p.fov_half_deg, params::range(0, 180, true));
        v("trend_window_s", p.trend_window_s, params::positive());
      }));
    // Bounded work: predictions cost horizon / step steps per decision.
    v("reengagement", p, params::section([](auto& p, auto&& v) {
        v("prediction_horizon_s", p.prediction_horizon_s, params::range(0, 60, true));
        v("prediction_step_s", p.prediction_step_s, params::between(0.01, 60));
        v("side_offset_m", p.side_offset_m, params::positive());
        v("side_ahead_m", p.side_ahead_m);
        v("front_offset_m", p.front_offset_m, params::positive());
        v("exit_offset_m", p.exit_offset_m, params::positive());
        v("with_person_m", p.with_person_m, params::positive());
        v("side_dead_band_m", p.side_dead_band_m, params::nonNegative());
        v("goal_ahead_deg", p.goal_ahead_deg, params::between(0, 180));
        v("chord_check_from_m", p.chord_check_from_m, params::nonNegative());
        v("chord_clearance_m", p.chord_clearance_m, params::nonNegative());
      }));
    v("search", p,
      params::section([](auto& p, auto&& v) { v("last_seen_radius_m", p.last_seen_radius_m, params::positive()); }));
    v("driving", p, params::section([](auto& p, auto&& v) {
        v("fetch_near_m", p.fetch_near_m, params::nonNegative());
        v("in_the_way_cos", p.in_the_way_cos, params::between(-1, 1));
        v("in_the_way_gap_m", p.in_the_way_gap_m, params::nonNegative());
        v("chase_stop_m", p.chase_stop_m, params::nonNegative());
      }));
    v("tracking", p.tracking);
  }
  /// params::validate plus the relations: keep_mass < wait_mass <= deviate_mass, and
  /// prediction_step_s <= prediction_horizon_s.
  std::vector<std::string> validate() const;
};

/// Strict loading: unknown keys, bad numbers, unknown states/triggers, a state without any way
/// out (except break/done), and thresholds out of order are InputErrors naming file, line, key.
GuideParams guideParamsFromYaml(const YamlValue& doc);
GuideParams loadGuideParams(const std::filesystem::path& path);
/// The bundled data/guide/guide.yaml.
GuideParams defaultGuideParams();
/// Every field under its guide.yaml key (params::toJson) plus `transitions`: reads back as a guide.yaml.
nlohmann::json guideParamsJson(const GuideParams& p);

/// Values of every trigger this cycle.
struct TriggerValues {
  std::array<bool, kTriggerCount> value{};
  double disengaged_since_s = 0.0;  ///< kDisengaged holds across states: since when
  bool& operator[](Trigger t) { return value[static_cast<int>(t)]; }
  bool operator[](Trigger t) const { return value[static_cast<int>(t)]; }
};

/// A taken transition, for the JSON `states[]`.
struct StateChange {
  double t_s = 0.0;
  GuideState state = GuideState::kGuide;
  std::string reason;
};

/// Runs the table. Hold times count from when a trigger became true, but not before the current
/// state was entered (so a trigger true in an earlier state does not fire at once), except
/// kDisengaged, which counts from `disengaged_since_s`.
class StateMachine {
 public:
  /// Keeps its own copy of `params` (a temporary may be passed; a later change to the caller's
  /// object does not reach a running machine).
  explicit StateMachine(GuideParams params, GuideState initial = GuideState::kGuide, double t0 = 0.0);

  /// Applies at most one transition at time t; returns it if one was taken.
  std::optional<StateChange> update(double t_s, const TriggerValues& triggers);

  GuideState state() const { return state_; }
  double enteredAt() const { return entered_; }
  const std::vector<StateChange>& history() const { return history_; }
  const GuideParams& params() const { return params_; }

 private:
  GuideParams params_;
  GuideState state_;
  double entered_;
  std::array<double, kTriggerCount> true_since_{};
  std::array<bool, kTriggerCount> was_true_{};
  std::vector<StateChange> history_;
};

}  // namespace manava::guide
