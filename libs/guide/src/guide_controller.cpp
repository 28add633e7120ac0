#include "manava/guide/guide_controller.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace manava::guide {
namespace {

using navigation::PersonState;
using navigation::RobotCommand;
using navigation::SimEvent;
using navigation::WorldView;

double nowMs() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::vector<Vec2> planRoute(navigation::SocialPlanner& planner, const WorldView& view, const Vec2& from, const Vec2& to,
                            int skip_person, std::vector<double>& plan_ms) {
  navigation::PlanRequest rq;
  rq.start_M = from;
  rq.start_velocity_M = view.robot.velocity();
  rq.goal_M = to;
  for (std::size_t i = 0; i < view.people.size(); ++i) {
    if (static_cast<int>(i) != skip_person && view.visible[i]) rq.people.push_back(view.people[i]);
  }
  const double t0 = nowMs();
  // Deterministic runs: no wall-clock cut-off.
  navigation::PlanResult r = planner.plan(rq, Deadline::never());
  if (!r.ok() || r.wait || r.path_M.size() < 2) {  // waiting is no route: the shortest one
    navigation::ShortestPlanner shortest(view.known_map, view.structure, planner.rules().robot.radius_m,
                                         navigation::ShortestParams{.wall_margin_m = 0.0});
    r = shortest.plan(rq, Deadline::never());
  }
  plan_ms.push_back(nowMs() - t0);
  if (r.path_M.size() < 2) return {from, to};
  return r.path_M;
}

/// Vertex spacing of the search path (the planner's and the deviation paths are already this dense).
constexpr double kSearchPathStepM = 0.1;

/// The polyline with points inserted so that no segment is longer than `step_m`.
std::vector<Vec2> resample(const std::vector<Vec2>& path, double step_m) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i > 0) {
      const Vec2 d = path[i] - path[i - 1];
      const int n = static_cast<int>(std::ceil(d.norm() / step_m));
      for (int k = 1; k < n; ++k) out.push_back(path[i - 1] + d * (static_cast<double>(k) / n));
    }
    out.push_back(path[i]);
  }
  return out;
}

}  // namespace

RobotCommand trackPath(navigation::PathTracker& tracker, const navigation::RobotState& r, double v) {
  if (tracker.path().empty()) return {0.0, 0.0};
  return tracker.command(r, tracker.path().back(), v);
}

// ---------------------------------------------------------------------------------------------

GuideController::GuideController(GuideParams params, navigation::RuleSet rules, int person)
    : params_(std::move(params)), rules_(std::move(rules)), person_(person), follower_(params_.tracking) {}

void GuideController::reset(const WorldView& view, const Vec2& goal) {
  goal_ = goal;
  planner_ = std::make_unique<navigation::SocialPlanner>(view.known_map, view.structure, rules_);
  shortest_ = std::make_unique<navigation::ShortestPlanner>(view.known_map, view.structure, rules_.robot.radius_m,
                                                            navigation::ShortestParams{.wall_margin_m = 0.0});
  search_ = std::make_unique<navigation::GridSearch>(view.known_map, view.structure);
  sm_ = std::make_unique<StateMachine>(params_, GuideState::kGuide, view.t_s);
  belief_.clear();
  deviations_.clear();
  d_hist_.clear();
  meet_hist_.clear();
  planToGoal(view);
  route_ = follower_.path();
  if (person_ < static_cast<int>(view.people.size())) {
    last_seen_ = view.people[static_cast<std::size_t>(person_)];
  }
}

void GuideController::planToGoal(const WorldView& view) {
  follower_.setPath(planRoute(*planner_, view, view.robot.p_M, goal_, person_, plan_ms_));
  fetch_from_ = 0;
}

void GuideController::planSearch(const WorldView& view) {
  navigation::SearchRequest rq;
  rq.start_M = view.robot.p_M;
  rq.goal_M = last_seen_.p_M;
  rq.inflation_m = rules_.robot.radius_m;
  searches_.emplace_back(view.t_s, last_seen_.p_M);
  const double t0 = nowMs();
  navigation::SearchResult r = search_->search(rq);
  // The last seen place may sit in a doorway or by a wall: pull it toward the robot until reachable.
  const Vec2 back = view.robot.p_M - last_seen_.p_M;
  for (double f = 0.1; r.status == navigation::SearchStatus::kGoalBlocked && f < 1.0; f += 0.1) {
    rq.goal_M = last_seen_.p_M + f * back;
    r = search_->search(rq);
  }
  plan_ms_.push_back(nowMs() - t0);
  // The string-pulled path has long straight segments; PathFollower tracks progress by the
  // nearest vertex, so on a 1.7 m segment it would steer back to the first vertex once 0.5 m
  // past it and dither short of the last seen place (a doorway). Resample it densely.
  follower_.setPath(r.status == navigation::SearchStatus::kFound
                        ? resample(search_->shortcut(r.path_M, rules_.robot.radius_m), kSearchPathStepM)
                        : std::vector<Vec2>{view.robot.p_M});
  fetch_from_ = 0;
}

void GuideController::planDeviation(const WorldView& view) {
  const double t0 = nowMs();
  const double radius = rules_.robot.radius_m;
  DeviationRecord rec;
  rec.t_s = view.t_s;
  rec.meet = predictMeetingPoint(last_seen_, view.robot.p_M, params_.deviate_speed_mps, *search_, params_, radius);
  navigation::PlanRequest rq;
  rq.start_M = rec.meet.p_M;
  rq.goal_M = goal_;
  const navigation::PlanResult route = shortest_->plan(rq, Deadline::never());
  rec.intermediate_goal_M = intermediateGoal(
      view.known_map, rec.meet.p_M, route.path_M.size() >= 2 ? route.path_M : std::vector<Vec2>{rec.meet.p_M, goal_});
  rec.plan = deviationPoints(view.robot.p_M, rec.meet, rec.intermediate_goal_M, params_, *search_, radius);

  std::vector<Vec2> pts{view.robot.p_M};
  for (const Vec2& p : rec.plan.points_M) {
    if ((p - pts.back()).norm() > 0.3) pts.push_back(p);
  }
  std::vector<Vec2> path;
  if (pts.size() >= 2) {
    const Vec2 v0 = view.robot.v_mps > 0.1 ? view.robot.velocity()
                                           : Vec2(std::cos(view.robot.theta_rad), std::sin(view.robot.theta_rad));
    Vec2 end_dir = rec.intermediate_goal_M - pts.back();
    if (end_dir.norm() < 1e-6) end_dir = pts.back() - pts[pts.size() - 2];
    const ClampedBSpline spline(pts, v0, end_dir);
    path = spline.sample(0.05);
    rec.final_heading = spline.derivative(1.0).normalized();
    bool free = true;
    for (std::size_t i = 1; i < path.size() && free; i += 4) free = search_->lineFree(path[i], path[i], 0.8 * radius);
    if (!free) {
      // The smooth curve clips a wall: go through the same points on the A* path instead.
      path.clear();
      for (std::size_t k = 1; k < pts.size(); ++k) {
        navigation::SearchRequest sr;
        sr.start_M = pts[k - 1];
        sr.goal_M = pts[k];
        sr.inflation_m = radius;
        const auto r = search_->search(sr);
        if (r.status != navigation::SearchStatus::kFound) continue;
        const auto piece = search_->shortcut(r.path_M, radius);
        path.insert(path.end(), piece.begin(), piece.end());
      }
      if (path.size() >= 2) rec.final_heading = (path.back() - path[path.size() - 2]).normalized();
    }
  }
  if (path.empty()) path = {view.robot.p_M, rec.meet.p_M};
  rec.path_M = path;
  fetch_from_ = path.size() - 1;
  // After the last deviation point: continue toward the goal (human-fetching part).
  rq.start_M = path.back();
  const navigation::PlanResult tail = shortest_->plan(rq, Deadline::never());
  for (std::size_t i = 1; i < tail.path_M.size(); ++i) path.push_back(tail.path_M[i]);
  follower_.setPath(path);
  plan_ms_.push_back(nowMs() - t0);
  deviations_.push_back(std::move(rec));
}

void GuideController::onEnter(const StateChange& c, const WorldView& view, GuideState from) {
  switch (c.state) {
    case GuideState::kGuide:
      if (from == GuideState::kDeviate || from == GuideState::kSearch) {
        if (!deviations_.empty() && deviations_.back().reengaged_t_s < 0 && from == GuideState::kDeviate) {
          deviations_.back().reengaged_t_s = view.t_s;
          deviations_.back().person_at_reengage_M = last_seen_.p_M;
        }
        planToGoal(view);
      } else if (from == GuideState::kWait && follower_.path().empty()) {
        planToGoal(view);
      }
      break;
    case GuideState::kDeviate: planDeviation(view); break;
    case GuideState::kSearch: planSearch(view); break;
    default: break;
  }
  if (from == GuideState::kGuide || from == GuideState::kSlow) disengaged_since_ = view.t_s;
}

double GuideController::trendValue(const std::deque<std::pair<double, double>>& h, double t) const {
  for (auto it = h.rbegin(); it != h.rend(); ++it) {
    if (it->first <= t - params_.trend_window_s + 1e-9) return it->second;
  }
  return h.empty() ? 0.0 : h.front().second;
}

RobotCommand GuideController::control(const WorldView& view, std::vector<SimEvent>& events) {
  const double t = view.t_s;
  const auto& robot = view.robot;
  const std::size_t pi = static_cast<std::size_t>(person_);
  const bool visible = pi < view.people.size() && view.visible[pi];
  if (visible) {
    last_seen_ = view.people[pi];
  }
  const PersonState& h = last_seen_;
  const double moving = params_.moving_mps;
  const bool narrow = view.structure.clearance(view.known_map, robot.p_M) < params_.narrow_clearance_m;
  const double heading_diff = wrapAngle(h.heading(moving) - robot.theta_rad);
  BeliefSample ctx_probe = evaluateBelief(robot.p_M, robot.v_mps, h, params_.variances.mentor, moving);
  const bool passing = h.moving(moving) && std::abs(heading_diff) > deg2rad(params_.passing_heading_deg) &&
                       std::abs(ctx_probe.v_m) < params_.passing_lateral_m;
  const VarianceSet& ctx_set = passing  ? params_.variances.passing
                               : narrow ? params_.variances.narrow
                                        : params_.variances.mentor;
  VarianceSet resume_set = params_.variances.resume;
  if (narrow) resume_set.var_angle = std::max(resume_set.var_angle, params_.variances.narrow.var_angle);
  const BeliefSample ctx = evaluateBelief(robot.p_M, robot.v_mps, h, ctx_set, moving);
  const double d = ctx.distance2();
  const double d_mentor = ctx_probe.distance2();
  // The resume test asks whether the belief would stay inside at the speed the robot resumes
  // with (nominal), not at standstill: otherwise stopping alone pulls D back inside (hysteresis).
  const double d_resume =
      evaluateBelief(robot.p_M, std::max(robot.v_mps, params_.nominal_speed_mps), h, resume_set, moving).distance2();
  const double d_passing = evaluateBelief(robot.p_M, robot.v_mps, h, params_.variances.passing, moving).distance2();
  d_hist_.emplace_back(t, d);
  while (d_hist_.size() > 50) d_hist_.pop_front();

  const BeliefThresholds& th = params_.thresholds;
  const GuideState state = sm_->state();
  const Vec2 to_robot = robot.p_M - h.p_M;
  TriggerValues tv;
  tv[Trigger::kAlways] = true;
  tv[Trigger::kInKeepBand] = visible && d < th.keep();
  tv[Trigger::kInSlowBand] = visible && d >= th.keep() && d < th.wait();
  tv[Trigger::kBeliefStop] = visible && (d >= th.wait() || speedScale(d, th) < params_.stop_speed_fraction);
  // Resume: the tightened belief at the resume speed is inside 45 % (the person walks on with the
  // robot), or a standing person is already inside the keep region (it waits for the robot).
  // A standing person already inside the keep region is waiting for the robot.
  const bool standing_by = !h.moving(moving) && d < th.keep();
  tv[Trigger::kResumeOk] = visible && (d_resume < th.wait() || standing_by);
  const double closing = to_robot.norm() > 1e-6 ? h.v_M.dot(to_robot.normalized()) : 0.0;
  // Leave-taking: outside the no-deviation region (the passing set and its 55 % region while the
  // person passes the other way, spec §11.9 Case III), walking, not coming back, and moving off
  // the robot's route (or already far from it).
  const auto& route = follower_.path().empty() ? route_ : follower_.path();
  double off_route = 1e9;
  Vec2 normal = Vec2::Zero();
  for (const Vec2& q : route) {
    const double dq = (h.p_M - q).norm();
    if (dq < off_route) {
      off_route = dq;
      normal = dq > 1e-6 ? Vec2((h.p_M - q) / dq) : Vec2::Zero();
    }
  }
  const bool leaving_route = h.v_M.dot(normal) > params_.closing_mps || off_route > params_.passing_lateral_m;
  const bool outside = passing ? d_passing >= th.passing() : d_mentor >= th.deviate();
  tv[Trigger::kLeaveTaking] = visible && outside && h.moving(moving) && closing < params_.closing_mps && leaving_route;
  tv[Trigger::kPersonLost] = !visible;
  tv[Trigger::kPersonSeen] = visible;
  tv[Trigger::kReengaged] = visible && d < th.wait();
  std::string activity;
  if (state == GuideState::kDeviate && !deviations_.empty()) {
    const MeetingPoint& meet = deviations_.back().meet;
    const auto pred =
        predictPerson(h, view.known_map, view.structure, params_.prediction_horizon_s, params_.prediction_step_s);
    Vec2 nearest = pred.front();
    for (const Vec2& q : pred) {
      if ((q - meet.p_M).norm() < (nearest - meet.p_M).norm()) nearest = q;
    }
    const double dm = meetingDistance(meet, nearest, params_.variances.meeting);
    meet_hist_.emplace_back(t, dm);
    while (meet_hist_.size() > 50) meet_hist_.pop_front();
    ActivityInput in;
    in.d_context = d;
    in.d_context_before = trendValue(d_hist_, t);
    in.d_passing = d_passing;
    in.d_meeting = dm;
    in.d_meeting_before = trendValue(meet_hist_, t);
    in.robot_angle_rad = ctx.angle_rad;
    in.heading_diff_rad = heading_diff;
    in.lateral_m = ctx.v_m;
    in.person_moving = h.moving(moving);
    const ActivityResult a = classifyActivity(in, params_);
    tv[Trigger::kSuspending] = visible && a.activity == Activity::kSuspending;
    activity = std::string(toString(a.activity)) + "/case" + std::to_string(static_cast<int>(a.which));
  } else {
    meet_hist_.clear();
  }
  tv[Trigger::kAtLastSeen] = !visible && state == GuideState::kSearch &&
                             ((robot.p_M - last_seen_.p_M).norm() < params_.last_seen_radius_m ||
                              follower_.finished(robot.p_M, params_.last_seen_radius_m));
  tv[Trigger::kDisengaged] = state != GuideState::kGuide && state != GuideState::kSlow;
  tv.disengaged_since_s = disengaged_since_;
  tv[Trigger::kGoalReached] = (robot.p_M - goal_).norm() <= params_.goal_tolerance_m;

  if (const auto change = sm_->update(t, tv)) {
    onEnter(*change, view, state);
    events.push_back({t, std::string("guide_") + toString(change->state), change->reason, h.id, "", to_robot.norm()});
  }
  const GuideState now = sm_->state();
  belief_.push_back({t, now,
                     passing  ? "passing"
                     : narrow ? "narrow"
                              : "mentor",
                     ctx, d_mentor, d_resume, classify(d, th), visible, activity});

  // Commands per state.
  double v = 0.0;
  switch (now) {
    case GuideState::kGuide:
    case GuideState::kSlow: v = params_.nominal_speed_mps * speedScale(d, th); break;
    case GuideState::kDeviate:
      v = follower_.progress() + 1 < fetch_from_ ? params_.deviate_speed_mps : params_.fetch_speed_mps;
      if (visible && to_robot.norm() < params_.fetch_near_m) v = std::min(v, params_.fetch_speed_mps);
      break;
    case GuideState::kSearch:
      // At the end of the search path: stand and look (no dithering around the end point).
      v = follower_.finished(robot.p_M, params_.last_seen_radius_m) ? 0.0 : params_.nominal_speed_mps;
      break;
    default: v = 0.0;
  }
  if (v <= 0.0) return {0.0, 0.0};
  RobotCommand cmd = trackPath(follower_, robot, v);
  // Never drive into the guided person.
  if (visible) {
    const Vec2 fwd(std::cos(robot.theta_rad), std::sin(robot.theta_rad));
    const Vec2 rel = h.p_M - robot.p_M;
    // Only a person in the way (within about ±45° ahead) stops the robot; one beside it does not.
    if (rel.dot(fwd) > params_.in_the_way_cos * rel.norm() &&
        rel.norm() < rules_.robot.radius_m + h.radius_m + params_.in_the_way_gap_m)
      cmd.v_mps = 0.0;
  }
  return cmd;
}

// ---------------------------------------------------------------------------------------------

WaitAndMoveController::WaitAndMoveController(GuideParams params, navigation::RuleSet rules, int person, double behind_m)
    : params_(std::move(params)),
      rules_(std::move(rules)),
      person_(person),
      behind_m_(behind_m),
      follower_(params_.tracking) {}

void WaitAndMoveController::reset(const WorldView& view, const Vec2& goal) {
  navigation::SocialPlanner planner(view.known_map, view.structure, rules_);
  follower_.setPath(planRoute(planner, view, view.robot.p_M, goal, person_, plan_ms_));
}

RobotCommand WaitAndMoveController::control(const WorldView& view, std::vector<SimEvent>& events) {
  const std::size_t pi = static_cast<std::size_t>(person_);
  bool behind = false;
  if (pi < view.people.size() && view.visible[pi]) {
    const Vec2 rel = view.people[pi].p_M - view.robot.p_M;
    const Vec2 fwd(std::cos(view.robot.theta_rad), std::sin(view.robot.theta_rad));
    behind = rel.norm() <= behind_m_ && rel.dot(fwd) <= 0.3;
  }
  if (behind != moving_) {
    moving_ = behind;
    if (!moving_) ++stops_;
    events.push_back({view.t_s, moving_ ? "baseline_move" : "baseline_wait", "person not right behind", -1, "", 0.0});
  }
  return moving_ ? trackPath(follower_, view.robot, params_.nominal_speed_mps) : RobotCommand{0.0, 0.0};
}

FollowPersonController::FollowPersonController(GuideParams params, navigation::RuleSet rules, int person,
                                               double close_m)
    : params_(std::move(params)),
      rules_(std::move(rules)),
      person_(person),
      close_m_(close_m),
      follower_(params_.tracking) {}

void FollowPersonController::reset(const WorldView& view, const Vec2& goal) {
  goal_ = goal;
  planner_ = std::make_unique<navigation::SocialPlanner>(view.known_map, view.structure, rules_);
  shortest_ = std::make_unique<navigation::ShortestPlanner>(view.known_map, view.structure, rules_.robot.radius_m,
                                                            navigation::ShortestParams{.wall_margin_m = 0.0});
  replan(view, goal_);
  if (person_ < static_cast<int>(view.people.size())) last_seen_ = view.people[static_cast<std::size_t>(person_)].p_M;
}

void FollowPersonController::replan(const WorldView& view, const Vec2& to) {
  navigation::PlanRequest rq;
  rq.start_M = view.robot.p_M;
  rq.goal_M = to;
  const double t0 = nowMs();
  const navigation::PlanResult r = shortest_->plan(rq, Deadline::never());
  plan_ms_.push_back(nowMs() - t0);
  follower_.setPath(r.path_M.size() >= 2 ? r.path_M : std::vector<Vec2>{view.robot.p_M, to});
  last_plan_ = view.t_s;
}

RobotCommand FollowPersonController::control(const WorldView& view, std::vector<SimEvent>& events) {
  const std::size_t pi = static_cast<std::size_t>(person_);
  const bool visible = pi < view.people.size() && view.visible[pi];
  if (visible) last_seen_ = view.people[pi].p_M;
  const double dist = (last_seen_ - view.robot.p_M).norm();
  const bool close = visible && dist <= close_m_;
  if (!chasing_ && !close) {
    chasing_ = true;
    chases_.push_back(view.t_s);
    events.push_back({view.t_s, "baseline_chase", "person not close", -1, "", dist});
    replan(view, last_seen_);
  } else if (chasing_ && close && dist <= 0.8 * close_m_) {
    chasing_ = false;
    events.push_back({view.t_s, "baseline_resume", "person close again", -1, "", dist});
    replan(view, goal_);
  } else if (chasing_ && view.t_s - last_plan_ >= 1.0) {
    replan(view, last_seen_);
  }
  if (chasing_ && dist < params_.chase_stop_m) return {0.0, 0.0};
  return trackPath(follower_, view.robot, params_.nominal_speed_mps);
}

}  // namespace manava::guide
