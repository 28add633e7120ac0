// The local safety layer, a public component: sampled (v, w) commands rolled out against the
// people's linear prediction and the known walls (after the dynamic window approach, Fox,
// Burgard and Thrun 1997, with time to collision). The social robot uses it with its social
// terms; the "predictive" baseline uses the very same filter with them switched off.
#pragma once

#include <utility>

#include "manava/core/params.h"
#include "manava/navigation/rules.h"
#include "manava/navigation/simulator.h"
#include "manava/navigation/social_cost.h"

namespace manava::navigation {

/// The tracking command passes unchanged when its rollout keeps `comfort_gap_m` (and, with the
/// social terms, causes no predicted discomfort); otherwise the cheapest admissible sample
/// (closest to the tracking command, larger gaps preferred) is taken; when no sample is
/// admissible the one that is not itself driving into the person at contact, then whose contact
/// comes latest, then with the largest final gap, is taken — stopping, swerving or backing off
/// from a person who walks at the robot (replayed people do not react). Gaps are body to body:
/// centre distance minus both radii.
struct SafetyParams {
  bool enabled = true;            ///< off: the robot keeps only the plain stop for a body ahead
  double activation_gap_m = 5.0;  ///< people farther (gap) than this are ignored
  double horizon_s = 3.0;         ///< rollout length against people
  double wall_horizon_s = 1.0;    ///< rollout length against walls (the path itself is collision-free)
  double rollout_dt_s = 0.1;
  double contact_gap_m = 0.1;      ///< a rollout collides when a gap falls below this
  double comfort_gap_m = 0.6;      ///< the tracking command is kept when its gaps stay above this
  int speed_samples = 6;           ///< forward speeds in [0, RobotParams::max_speed_mps]
  int turn_samples = 9;            ///< turn rates in [-max, max]
  double reverse_speed_mps = 0.3;  ///< backing-off speed (also limited by RobotParams::max_reverse_speed_mps)
  double turn_weight = 0.3;        ///< cost per rad/s of turn-rate change vs the tracking command
  double gap_weight = 3.0;         ///< cost per metre that the smallest gap lacks to comfort_gap_m
  double closing_speed_mps = 0.1;  ///< fallback: contacts where the robot closes faster than this rank last
  // Social terms: people do not always react (replayed tracks), so the robot itself keeps out of
  // their predicted personal space and passes them on the conventional side.
  bool social = true;              ///< score rollouts by the discomfort they would cause
  double entry_discount = 0.5;     ///< an entry at the horizon weighs (1 - this) of an immediate one
  double inside_cost_per_s = 2.0;  ///< cost per second in the personal space of someone already inside it
  double wrong_side_weight = 1.0;  ///< multiplies the wrong-side pass weight of the rules
  double side_step_turn_s = 0.8;   ///< side-step candidates turn this long, then go straight
  double progress_weight = 1.0;    ///< cost per metre of progress lost against the tracking command
  double carrot_m = 2.0;           ///< progress is measured towards the path point this far ahead

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    using namespace params;
    v("enabled", p.enabled);
    v("activation_gap_m", p.activation_gap_m, nonNegative());
    v("horizon_s", p.horizon_s, positive());
    v("wall_horizon_s", p.wall_horizon_s, positive());
    v("rollout_dt_s", p.rollout_dt_s, between(0.01, 1.0));
    v("contact_gap_m", p.contact_gap_m, nonNegative());
    v("comfort_gap_m", p.comfort_gap_m, nonNegative());
    v("speed_samples", p.speed_samples, between(2, 50));
    v("turn_samples", p.turn_samples, between(2, 50));
    v("reverse_speed_mps", p.reverse_speed_mps, nonNegative());
    v("turn_weight", p.turn_weight, nonNegative());
    v("gap_weight", p.gap_weight, nonNegative());
    v("closing_speed_mps", p.closing_speed_mps, nonNegative());
    v("social", p.social);
    v("entry_discount", p.entry_discount, fraction());
    v("inside_cost_per_s", p.inside_cost_per_s, nonNegative());
    v("wrong_side_weight", p.wrong_side_weight, nonNegative());
    v("side_step_turn_s", p.side_step_turn_s, nonNegative());
    v("progress_weight", p.progress_weight, nonNegative());
    v("carrot_m", p.carrot_m, positive());
  }
};

/// Stateless between calls (its scratch lives on the stack of filter()).
class SafetyFilter {
 public:
  SafetyFilter(RuleSet rules, SafetyParams params) : rules_(std::move(rules)), params_(params), model_(rules_) {}
  /// The command to send instead of `desired`; `carrot_M` is a point ahead on the path.
  RobotCommand filter(const WorldView& view, const RobotCommand& desired, const Vec2& carrot_M) const;
  const SafetyParams& params() const { return params_; }

 private:
  RuleSet rules_;
  SafetyParams params_;
  SocialCostModel model_;  ///< the people-cost rule shared with the crowd planner and the metrics
};

}  // namespace manava::navigation
