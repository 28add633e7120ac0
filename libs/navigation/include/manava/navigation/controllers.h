// Robot controllers for the simulator: one thin NavigationController composed of a GlobalPlanner,
// a PathTracker, a local layer (the SafetyFilter or the plain stop for a body ahead) and, for the
// social robot, the crowd planner. What differs between the robots of a comparison is data — a
// ControllerProfile per PlannerKind — so every robot shares tracking and obstacle handling:
//   social      Alg. .1–.3 plan with people, conflict checks, safety filter with social terms, crowd mode
//   predictive  shortest path + the same safety filter without its social terms (fairest baseline)
//   reactive    PRR (spec §10.3): people are frozen obstacles, replans on a predicted point collision
//   dwa         shortest path + a dynamic-window local planner with people as moving obstacles
//   social_force  shortest path + the robot driven by the social-force model
//   shortest / voronoi  the path followed with only the stop for a body ahead
#pragma once

#include <filesystem>
#include <memory>
#include <optional>

#include "manava/core/params.h"
#include "manava/navigation/crowd_planner.h"
#include "manava/navigation/global_planner.h"
#include "manava/navigation/local_planners.h"
#include "manava/navigation/path_tracker.h"
#include "manava/navigation/safety.h"
#include "manava/navigation/simulator.h"
#include "manava/navigation/social_planner.h"

namespace manava::navigation {

/// Crowd mode timing and search settings. When it switches on and off and what people cost are
/// rules (RuleSet::crowd, data/navigation/rules.yaml).
struct CrowdParams {
  double replan_s = 0.3;  ///< space–time search period
  CrowdPlannerParams planner;

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("replan_s", p.replan_s, params::positive());
    v("planner", p.planner);
  }
};

/// Timing and tracking settings of the controllers.
struct ControllerParams {
  double check_period_s = 0.2;  ///< how often the path is checked against people
  double min_replan_interval_s = 0.5;
  PathTrackerParams tracker;        ///< pure pursuit
  double deviation_replan_m = 0.6;  ///< replan when the robot is this far off its path
  double reactive_horizon_s = 4.0;  ///< PRR: look-ahead for point collisions
  double reactive_collision_margin_m = 0.1;
  double safety_stop_margin_m = 0.1;  ///< robots without the safety filter: stop when a body is this close ahead
  double plan_deadline_s = 0.5;
  ShortestParams shortest;              ///< the shortest-path planner of the baselines
  DwaParams dwa;                        ///< the DWA baseline's local planner
  SocialForceRobotParams social_force;  ///< the social-force robot baseline
  double carrot_m = 1.5;                ///< DWA / social-force robot: they steer to the path point this far ahead
  SafetyParams safety;                  ///< local safety layer (social: with social terms; predictive: without)
  CrowdParams crowd;                    ///< crowd mode (social robot)

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    using namespace params;
    v("check_period_s", p.check_period_s, positive());
    v("min_replan_interval_s", p.min_replan_interval_s, nonNegative());
    v("tracker", p.tracker);
    v("deviation_replan_m", p.deviation_replan_m, positive());
    v("reactive_horizon_s", p.reactive_horizon_s, positive());
    v("reactive_collision_margin_m", p.reactive_collision_margin_m, nonNegative());
    v("safety_stop_margin_m", p.safety_stop_margin_m, nonNegative());
    v("plan_deadline_s", p.plan_deadline_s, between(0.001, 60.0));
    v("shortest", p.shortest);
    v("dwa", p.dwa);
    v("social_force", p.social_force);
    v("carrot_m", p.carrot_m, positive());
    v("safety", p.safety);
    v("crowd", p.crowd);
  }
};

/// Defaults overridden by a YAML file (strict: unknown keys and out-of-range values are
/// InputErrors with file, line and key); data/navigation/controller.yaml lists every key.
ControllerParams loadControllerParams(const std::filesystem::path& path);

/// What a robot does besides tracking its path (one per PlannerKind; see the file comment).
struct ControllerProfile {
  enum class Global { kSocial, kShortest, kVoronoi } global = Global::kShortest;
  bool plan_with_people = false;           ///< the global plan sees the visible people (Alg. .3)
  bool people_as_obstacles = false;        ///< PRR: people block cells where they stand now
  bool replan_on_conflict = false;         ///< Alg. .3 conflict check every check period
  bool replan_on_point_collision = false;  ///< PRR trigger
  bool crowd_mode = false;                 ///< the space–time crowd planner when people are dense
  /// The local layer: the stop for a body right ahead, the SafetyFilter, the DWA, or the robot
  /// driven by social force (the last two replace the pure-pursuit command).
  enum class Local { kStopAhead, kSafetyFilter, kDwa, kSocialForce } local = Local::kStopAhead;
  bool social_terms = false;  ///< the SafetyFilter scores predicted discomfort
  static ControllerProfile of(PlannerKind kind);
};

class NavigationController : public RobotController {
 public:
  NavigationController(PlannerKind kind, const RuleSet& rules, ControllerParams params = {});

  void reset(const WorldView& view, const Vec2& goal_M) override;
  RobotCommand control(const WorldView& view, std::vector<SimEvent>& events) override;
  const std::vector<double>& planTimesMs() const override { return plan_ms_; }
  const std::vector<Vec2>& currentPath() const override { return tracker_.path(); }
  /// The last plan found no path (invalid start / goal, infeasible) and there is none to follow.
  bool gaveUp() const override;

  /// Results of every planning call (for the CLI's events and SVG).
  const std::vector<PlanResult>& plans() const { return plans_; }
  int replans() const { return replans_; }
  const ControllerProfile& profile() const { return profile_; }

 private:
  void replan(const WorldView& view, const std::string& reason, std::vector<SimEvent>& events, bool with_people);
  PlanResult planOnce(const WorldView& view, const PlanRequest& req);
  std::vector<PersonState> visiblePeople(const WorldView& view) const;
  std::vector<Vec2> remainingPath(const WorldView& view) const;
  bool reactiveCollisionPredicted(const WorldView& view) const;
  bool pathBlocked(const WorldView& view) const;
  RobotCommand follow(const WorldView& view);
  RobotCommand stopForBodyAhead(const WorldView& view, RobotCommand cmd) const;
  /// Crowd mode: enters/leaves it (events, a social replan on leaving); true while in it.
  bool updateCrowdMode(const WorldView& view, std::vector<SimEvent>& events);
  RobotCommand followCrowdPlan(const WorldView& view);

  PlannerKind kind_;
  ControllerProfile profile_;
  RuleSet rules_;
  ControllerParams params_;
  std::unique_ptr<GlobalPlanner> planner_;
  SocialPlanner* social_ = nullptr;  ///< planner_ when it is the social planner (crowd distances)
  std::unique_ptr<ShortestPlanner> shortest_;
  std::unique_ptr<CrowdPlanner> crowd_;
  SafetyFilter safety_;
  DwaPlanner dwa_;
  SocialForceRobot social_force_;
  PathTracker tracker_;
  bool in_crowd_ = false;
  CrowdPlan crowd_plan_;
  double crowd_planned_at_ = -1e9;
  Vec2 goal_ = Vec2::Zero();
  double last_check_ = -1e9;
  double last_replan_ = -1e9;
  bool waiting_ = false;
  int replans_ = 0;
  std::vector<double> plan_ms_;
  std::vector<PlanResult> plans_;
  std::vector<SimEvent> pending_;
};

}  // namespace manava::navigation
