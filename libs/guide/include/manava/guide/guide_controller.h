// The social robot guide as a navigation::RobotController (thesis §6.4; spec ch06 §11.12), and
// the two baselines of the benchmark in the same harness: wait-and-move (stops whenever the
// person is not right behind) and follow-the-person (chases the person whenever it is not close).
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "manava/guide/belief.h"
#include "manava/guide/reengage.h"
#include "manava/guide/state_machine.h"
#include "manava/navigation/grid_search.h"
#include "manava/navigation/path_tracker.h"
#include "manava/navigation/simulator.h"
#include "manava/navigation/social_planner.h"

namespace manava::guide {

/// One sample of the belief trace (every control cycle).
struct BeliefRecord {
  double t_s = 0.0;
  GuideState state = GuideState::kGuide;
  std::string variance_set;  ///< mentor | narrow | passing
  BeliefSample sample;       ///< with the context set
  double d_mentor = 0.0;     ///< with the mentor set (leave-taking test)
  double d_resume = 0.0;
  Band band = Band::kKeep;
  bool visible = true;
  std::string activity;  ///< while deviating: "supportive" / "suspending" (with the case), else ""
};

/// One deviation decision with everything that produced it.
struct DeviationRecord {
  double t_s = 0.0;
  MeetingPoint meet;
  Vec2 intermediate_goal_M = Vec2::Zero();
  DeviationPlan plan;
  std::vector<Vec2> path_M;            ///< the B-spline samples (robot → last deviation point)
  Vec2 final_heading = Vec2::UnitX();  ///< path direction at the last deviation point
  double reengaged_t_s = -1.0;         ///< when this deviation ended in guide (-1: it did not)
  Vec2 person_at_reengage_M = Vec2::Zero();
};

/// The guide and its baselines drive with the navigation layer's PathTracker, configured by
/// GuideParams::tracking; `speed_mps` is the speed wanted now, the goal of the slow-down is the
/// path's end.
navigation::RobotCommand trackPath(navigation::PathTracker& tracker, const navigation::RobotState& robot,
                                   double speed_mps);

class GuideController : public navigation::RobotController {
 public:
  /// `person` indexes the guided person in the simulation's people list.
  GuideController(GuideParams params, navigation::RuleSet rules, int person = 0);

  void reset(const navigation::WorldView& view, const Vec2& goal_M) override;
  navigation::RobotCommand control(const navigation::WorldView& view,
                                   std::vector<navigation::SimEvent>& events) override;
  const std::vector<double>& planTimesMs() const override { return plan_ms_; }
  const std::vector<Vec2>& currentPath() const override { return follower_.path(); }

  GuideState state() const { return sm_ ? sm_->state() : GuideState::kGuide; }
  bool finished() const { return state() == GuideState::kBreak || state() == GuideState::kDone; }
  const std::vector<StateChange>& states() const { return sm_->history(); }
  const std::vector<BeliefRecord>& belief() const { return belief_; }
  const std::vector<DeviationRecord>& deviations() const { return deviations_; }
  const std::vector<Vec2>& initialRoute() const { return route_; }
  /// Per search: (time, the last seen place it drove to).
  const std::vector<std::pair<double, Vec2>>& searches() const { return searches_; }
  const GuideParams& params() const { return params_; }

 private:
  void planToGoal(const navigation::WorldView& view);
  void planDeviation(const navigation::WorldView& view);
  void planSearch(const navigation::WorldView& view);
  void onEnter(const StateChange& c, const navigation::WorldView& view, GuideState from);
  double trendValue(const std::deque<std::pair<double, double>>& h, double t) const;

  GuideParams params_;
  navigation::RuleSet rules_;
  int person_;
  Vec2 goal_ = Vec2::Zero();
  std::unique_ptr<navigation::SocialPlanner> planner_;
  std::unique_ptr<navigation::ShortestPlanner> shortest_;  ///< at the robot radius, no wall margin
  std::unique_ptr<navigation::GridSearch> search_;
  std::unique_ptr<StateMachine> sm_;
  navigation::PathTracker follower_;
  std::size_t fetch_from_ = 0;  ///< path index of the last deviation point
  std::vector<Vec2> route_;
  navigation::PersonState last_seen_;
  double disengaged_since_ = 0.0;
  std::deque<std::pair<double, double>> d_hist_;
  std::deque<std::pair<double, double>> meet_hist_;
  std::vector<BeliefRecord> belief_;
  std::vector<DeviationRecord> deviations_;
  std::vector<std::pair<double, Vec2>> searches_;
  std::vector<double> plan_ms_;
};

/// Baseline: the stop-and-wait guide. Follows the planned route at the nominal speed while the
/// person is right behind (in the robot's rear half-plane within `behind_m`), else stops.
class WaitAndMoveController : public navigation::RobotController {
 public:
  WaitAndMoveController(GuideParams params, navigation::RuleSet rules, int person = 0, double behind_m = 2.0);
  void reset(const navigation::WorldView& view, const Vec2& goal_M) override;
  navigation::RobotCommand control(const navigation::WorldView& view,
                                   std::vector<navigation::SimEvent>& events) override;
  const std::vector<double>& planTimesMs() const override { return plan_ms_; }
  const std::vector<Vec2>& currentPath() const override { return follower_.path(); }
  int stops() const { return stops_; }

 private:
  GuideParams params_;
  navigation::RuleSet rules_;
  int person_;
  double behind_m_;
  navigation::PathTracker follower_;
  bool moving_ = true;
  int stops_ = 0;
  std::vector<double> plan_ms_;
};

/// Baseline: the chasing guide. Follows the route while the person is within `close_m`; otherwise
/// drives to the person (or to where it was last seen) until within `close_m`, then replans to
/// the goal. Each chase is one deviation.
class FollowPersonController : public navigation::RobotController {
 public:
  FollowPersonController(GuideParams params, navigation::RuleSet rules, int person = 0, double close_m = 2.5);
  void reset(const navigation::WorldView& view, const Vec2& goal_M) override;
  navigation::RobotCommand control(const navigation::WorldView& view,
                                   std::vector<navigation::SimEvent>& events) override;
  const std::vector<double>& planTimesMs() const override { return plan_ms_; }
  const std::vector<Vec2>& currentPath() const override { return follower_.path(); }
  /// Start times of the chases.
  const std::vector<double>& chases() const { return chases_; }

 private:
  void replan(const navigation::WorldView& view, const Vec2& to);
  GuideParams params_;
  navigation::RuleSet rules_;
  int person_;
  double close_m_;
  Vec2 goal_ = Vec2::Zero();
  std::unique_ptr<navigation::SocialPlanner> planner_;
  std::unique_ptr<navigation::ShortestPlanner> shortest_;  ///< at the robot radius, no wall margin
  navigation::PathTracker follower_;
  bool chasing_ = false;
  double last_plan_ = -1e9;
  Vec2 last_seen_ = Vec2::Zero();
  std::vector<double> chases_;
  std::vector<double> plan_ms_;
};

}  // namespace manava::guide
