// Robot controllers for the simulator: the socially-aware robot (plan + Algorithm .3 checks +
// replanning) and the thesis's baselines in the same harness — plain shortest path, Voronoi
// path, and the purely reactive robot (PRR, spec §10.3) that replans only when a point
// collision is predicted, treating people as obstacles.
#pragma once

#include <memory>
#include <optional>

#include "manava/navigation/crowd_planner.h"
#include "manava/navigation/simulator.h"
#include "manava/navigation/social_planner.h"

namespace manava::navigation {

/// Local safety layer of the social robot, after the dynamic window approach (Fox, Burgard and
/// Thrun 1997) with time to collision: admissible (v, w) commands are sampled, each rolled out at
/// constant command (accelerations limited) against the people's linear prediction and the known
/// walls. The tracking command passes unchanged when its rollout keeps `comfort_gap_m`; otherwise
/// the cheapest admissible sample (closest to the tracking command, larger gaps preferred) is
/// taken; when no sample is admissible the one that is not itself driving into the person at
/// contact, then whose contact comes latest, then with the largest final gap, is taken — stopping, swerving or backing
/// off from a person who walks at the robot (replayed people do not react). Gaps are body to body: centre distance
/// minus both radii.
struct SafetyParams {
  bool enabled = true;            ///< the social robot only; baselines keep the plain stop rule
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
  // Crowd terms: people do not always react (replayed tracks), so the robot itself keeps out of
  // their predicted personal space and passes them on the conventional side.
  bool social = true;              ///< score rollouts by the discomfort they would cause
  double entry_discount = 0.5;     ///< an entry at the horizon weighs (1 - this) of an immediate one
  double inside_cost_per_s = 2.0;  ///< cost per second in the personal space of someone already inside it
  double wrong_side_weight = 1.0;  ///< multiplies the W7..W10 weight of a predicted wrong-side pass
  double side_step_turn_s = 0.8;   ///< side-step candidates turn this long, then go straight
  double progress_weight = 1.0;    ///< cost per metre of progress lost against the tracking command
  double carrot_m = 2.0;           ///< progress is measured towards the path point this far ahead
};

/// Crowd mode timing and search settings. When it switches on and off and what people cost are
/// rules (RuleSet::crowd, data/navigation/rules.yaml).
struct CrowdParams {
  double replan_s = 0.3;  ///< space–time search period
  CrowdPlannerParams planner;
};

/// Timing and tracking settings of the controllers.
struct ControllerParams {
  double check_period_s = 0.2;  ///< how often the path is checked against people
  double min_replan_interval_s = 0.5;
  double lookahead_m = 0.5;         ///< pure-pursuit lookahead
  double turn_gain = 2.5;           ///< w = gain * heading error
  double deviation_replan_m = 0.6;  ///< replan when the robot is this far off its path
  double reactive_horizon_s = 4.0;  ///< PRR: look-ahead for point collisions
  double reactive_collision_margin_m = 0.1;
  double safety_stop_margin_m =
      0.1;  ///< baselines: stop when a person's body is this close ahead (the social robot uses `safety`)
  double plan_deadline_s = 0.5;
  SafetyParams safety;  ///< local safety layer (social robot)
  CrowdParams crowd;    ///< crowd mode (social robot)
};

/// One controller class for the four planners (PlannerKind), so every robot in a comparison
/// shares tracking and obstacle handling and differs in how it plans; the social robot adds the
/// SafetyParams layer, the baselines keep the plain stop for a body ahead.
class NavigationController : public RobotController {
 public:
  NavigationController(PlannerKind kind, const RuleSet& rules, ControllerParams params = {}, std::uint64_t seed = 1);

  void reset(const WorldView& view, const Vec2& goal_M) override;
  RobotCommand control(const WorldView& view, std::vector<SimEvent>& events) override;
  const std::vector<double>& planTimesMs() const override { return plan_ms_; }
  const std::vector<Vec2>& currentPath() const override { return path_; }

  /// Results of every planning call (for the CLI's events and SVG).
  const std::vector<PlanResult>& plans() const { return plans_; }
  int replans() const { return replans_; }

 private:
  void replan(const WorldView& view, const std::string& reason, std::vector<SimEvent>& events, bool with_people);
  std::vector<PersonState> visiblePeople(const WorldView& view) const;
  std::vector<Vec2> remainingPath(const WorldView& view) const;
  bool reactiveCollisionPredicted(const WorldView& view) const;
  bool pathBlocked(const WorldView& view) const;
  RobotCommand follow(const WorldView& view);
  /// Crowd mode: enters/leaves it (events, a social replan on leaving); true while in it.
  bool updateCrowdMode(const WorldView& view, std::vector<SimEvent>& events);
  RobotCommand followCrowdPlan(const WorldView& view);
  RobotCommand safetyFilter(const WorldView& view, const RobotCommand& desired, const Vec2& carrot_M) const;

  PlannerKind kind_;
  RuleSet rules_;
  ControllerParams params_;
  std::uint64_t seed_;
  std::unique_ptr<SocialPlanner> planner_;
  std::unique_ptr<CrowdPlanner> crowd_;
  bool in_crowd_ = false;
  CrowdPlan crowd_plan_;
  double crowd_planned_at_ = -1e9;
  Vec2 goal_ = Vec2::Zero();
  std::vector<Vec2> path_;
  std::size_t progress_ = 0;
  double last_check_ = -1e9;
  double last_replan_ = -1e9;
  bool waiting_ = false;
  int replans_ = 0;
  std::vector<double> plan_ms_;
  std::vector<PlanResult> plans_;
  std::vector<SimEvent> pending_;
};

}  // namespace manava::navigation
