// Two more local planners for fair baselines, each tracking the same global path (the shortest
// one) so the comparison isolates the local layer:
//  - DwaPlanner: the dynamic window approach (Fox, Burgard and Thrun 1997) in velocity space,
//    people as moving obstacles (linear prediction), the classic heading / clearance / velocity
//    objective; no social terms.
//  - SocialForceRobot: the robot driven like a social-force pedestrian (Helbing and Molnár 1995):
//    attraction to a point ahead on the path, exponential repulsion from people and walls.
#pragma once

#include "manava/core/params.h"
#include "manava/navigation/rules.h"
#include "manava/navigation/simulator.h"

namespace manava::navigation {

struct DwaParams {
  double window_s = 0.5;   ///< reachable velocities: current ± acceleration limit × this
  double horizon_s = 2.0;  ///< constant-command rollout
  double rollout_dt_s = 0.1;
  int speed_samples = 7;
  int turn_samples = 11;
  double heading_weight = 1.0;    ///< α: alignment with the carrot at the rollout's end (1 = straight at it)
  double clearance_weight = 0.6;  ///< β: smallest gap to people and walls, capped at clearance_cap_m
  double velocity_weight = 0.4;   ///< γ: forward speed / max speed
  double clearance_cap_m = 1.5;
  double contact_gap_m = 0.1;   ///< a rollout whose gap falls below this is inadmissible
  double people_range_m = 6.0;  ///< people farther than this are ignored

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    using namespace params;
    v("window_s", p.window_s, positive());
    v("horizon_s", p.horizon_s, positive());
    v("rollout_dt_s", p.rollout_dt_s, between(0.01, 1.0));
    v("speed_samples", p.speed_samples, between(2, 50));
    v("turn_samples", p.turn_samples, between(2, 50));
    v("heading_weight", p.heading_weight, nonNegative());
    v("clearance_weight", p.clearance_weight, nonNegative());
    v("velocity_weight", p.velocity_weight, nonNegative());
    v("clearance_cap_m", p.clearance_cap_m, positive());
    v("contact_gap_m", p.contact_gap_m, nonNegative());
    v("people_range_m", p.people_range_m, positive());
  }
};

class DwaPlanner {
 public:
  DwaPlanner(RuleSet rules, DwaParams params) : rules_(std::move(rules)), params_(params) {}
  /// The best admissible (v, w) towards `carrot_M`; stops (v = 0, turning in place towards the
  /// carrot) when nothing is admissible.
  RobotCommand command(const WorldView& view, const Vec2& carrot_M) const;

 private:
  RuleSet rules_;
  DwaParams params_;
};

struct SocialForceRobotParams {
  double relaxation_s = 0.5;
  double person_strength = 2.1;  ///< A, m/s² (SocialForceParams)
  double person_range_m = 0.3;   ///< B
  double wall_strength = 5.0;
  double wall_range_m = 0.15;
  double turn_gain = 2.5;  ///< heading control towards the resulting velocity
  double people_range_m = 5.0;

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    using namespace params;
    v("relaxation_s", p.relaxation_s, positive());
    v("person_strength", p.person_strength, nonNegative());
    v("person_range_m", p.person_range_m, positive());
    v("wall_strength", p.wall_strength, nonNegative());
    v("wall_range_m", p.wall_range_m, positive());
    v("turn_gain", p.turn_gain, positive());
    v("people_range_m", p.people_range_m, positive());
  }
};

class SocialForceRobot {
 public:
  SocialForceRobot(RuleSet rules, SocialForceRobotParams params) : rules_(std::move(rules)), params_(params) {}
  RobotCommand command(const WorldView& view, const Vec2& carrot_M) const;

 private:
  RuleSet rules_;
  SocialForceRobotParams params_;
};

}  // namespace manava::navigation
