#include "manava/navigation/controllers.h"

#include <algorithm>
#include <cmath>

#include "path_util.h"

namespace manava::navigation {

NavigationController::NavigationController(PlannerKind kind, const RuleSet& rules, ControllerParams params,
                                           std::uint64_t seed)
    : kind_(kind), rules_(rules), params_(params), seed_(seed) {}

std::vector<PersonState> NavigationController::visiblePeople(const WorldView& view) const {
  std::vector<PersonState> out;
  for (std::size_t i = 0; i < view.people.size(); ++i) {
    if (view.visible[i]) out.push_back(view.people[i]);
  }
  return out;
}

std::vector<Vec2> NavigationController::remainingPath(const WorldView& view) const {
  std::vector<Vec2> rest{view.robot.p_M};
  for (std::size_t i = progress_ + 1; i < path_.size(); ++i) rest.push_back(path_[i]);
  if (rest.size() < 2) rest.push_back(goal_);
  return rest;
}

void NavigationController::replan(const WorldView& view, const std::string& reason, std::vector<SimEvent>& events,
                                  bool with_people) {
  PlanRequest req;
  req.start_M = view.robot.p_M;
  req.start_velocity_M = view.robot.velocity();
  req.goal_M = goal_;
  req.deadline = Deadline::in(params_.plan_deadline_s);
  req.seed = seed_;
  if (with_people) req.people = visiblePeople(view);
  PlanResult r;
  if (kind_ == PlannerKind::kSocial) {
    r = planner_->plan(req);
  } else if (kind_ == PlannerKind::kVoronoi) {
    r = planner_->planVoronoi(req);
  } else if (kind_ == PlannerKind::kReactive && with_people) {
    // PRR: people are obstacles at their current positions, inflated by both radii.
    std::vector<std::uint8_t> blocked(view.known_map.size(), 0);
    for (const PersonState& p : req.people) {
      const double rad = p.radius_m + rules_.robot.radius_m + params_.reactive_collision_margin_m;
      const Cell lo = view.known_map.cellAt(p.p_M - Vec2::Constant(rad));
      const Cell hi = view.known_map.cellAt(p.p_M + Vec2::Constant(rad));
      for (int y = lo.y; y <= hi.y; ++y) {
        for (int x = lo.x; x <= hi.x; ++x) {
          if (view.known_map.inside({x, y}) && (view.known_map.centre({x, y}) - p.p_M).norm() <= rad &&
              (view.known_map.centre({x, y}) - view.robot.p_M).norm() > rules_.robot.radius_m) {
            blocked[static_cast<std::size_t>(view.known_map.index({x, y}))] = 1;
          }
        }
      }
    }
    r = planner_->planShortest(req, &blocked);
    if (r.status != PlanStatus::kOk) r = planner_->planShortest(req);  // boxed in: keep the shortest path
  } else {
    r = planner_->planShortest(req);
  }
  plan_ms_.push_back(r.plan_ms);
  if (!reason.empty()) {
    ++replans_;
    events.push_back({view.t_s, "replan", reason, -1, "", 0.0});
  }
  for (const PlanEvent& e : r.events) {
    if (e.type == "replan") continue;  // the controller's own replan event already counts it
    events.push_back({view.t_s, e.type, e.reason, e.person, e.side, e.distance_m});
  }
  waiting_ = r.status == PlanStatus::kWait;
  if (r.status == PlanStatus::kOk || r.status == PlanStatus::kWait) {
    if (!r.path_M.empty()) {
      path_ = r.path_M;
      progress_ = 0;
    }
  }
  last_replan_ = view.t_s;
  plans_.push_back(std::move(r));
}

void NavigationController::reset(const WorldView& view, const Vec2& goal) {
  planner_ = std::make_unique<SocialPlanner>(view.known_map, view.structure, rules_);
  crowd_ = std::make_unique<CrowdPlanner>(view.known_map, view.structure, rules_, params_.crowd.planner);
  in_crowd_ = false;
  crowd_planned_at_ = -1e9;
  goal_ = goal;
  path_.clear();
  progress_ = 0;
  plan_ms_.clear();
  plans_.clear();
  replans_ = 0;
  pending_.clear();
  replan(view, "", pending_, kind_ == PlannerKind::kSocial);  // its events are reported at the first step
}

bool NavigationController::reactiveCollisionPredicted(const WorldView& view) const {
  const std::vector<Vec2> rest = remainingPath(view);
  const std::vector<double> arc = detail::cumulative(rest);
  const double v = rules_.robot.nominal_speed_mps;
  for (std::size_t i = 0; i < view.people.size(); ++i) {
    if (!view.visible[i]) continue;
    const PersonState& p = view.people[i];
    const double d = p.radius_m + rules_.robot.radius_m + params_.reactive_collision_margin_m;
    for (std::size_t k = 0; k < rest.size(); k += 2) {
      const double t = arc[k] / v;
      if (t > params_.reactive_horizon_s) break;
      if ((rest[k] - p.predict(t)).norm() < d) return true;
    }
  }
  return false;
}

bool NavigationController::pathBlocked(const WorldView& view) const {
  for (std::size_t i = progress_; i < path_.size(); i += 2) {
    if (view.structure.clearance(view.known_map, path_[i]) < rules_.robot.radius_m) return true;
  }
  return false;
}

RobotCommand NavigationController::control(const WorldView& view, std::vector<SimEvent>& events) {
  events.insert(events.end(), pending_.begin(), pending_.end());
  pending_.clear();
  if (view.map_changed && pathBlocked(view)) replan(view, "obstacle", events, kind_ == PlannerKind::kSocial);
  if (updateCrowdMode(view, events)) return followCrowdPlan(view);
  if (view.t_s - last_check_ >= params_.check_period_s - 1e-9) {
    last_check_ = view.t_s;
    const bool may_replan = view.t_s - last_replan_ >= params_.min_replan_interval_s - 1e-9;
    if (kind_ == PlannerKind::kSocial && may_replan) {
      const std::vector<PersonState> people = visiblePeople(view);
      const Conflict c = planner_->firstConflict(remainingPath(view), people);
      if (c.kind != Conflict::Kind::kNone || waiting_) {
        const char* why = c.kind == Conflict::Kind::kNone
                              ? "wait"
                              : (c.group                                    ? "group"
                                 : c.kind == Conflict::Kind::kPersonalSpace ? "personal_space"
                                                                            : "wrong_side");
        replan(view, why, events, true);
      }
    } else if (kind_ == PlannerKind::kReactive && may_replan && reactiveCollisionPredicted(view)) {
      replan(view, "collision_predicted", events, true);
    }
    if (!path_.empty() && may_replan && progress_ < path_.size() &&
        (path_[progress_] - view.robot.p_M).norm() > params_.deviation_replan_m) {
      replan(view, "deviation", events, kind_ == PlannerKind::kSocial || kind_ == PlannerKind::kReactive);
    }
  }
  return follow(view);
}

RobotCommand NavigationController::follow(const WorldView& view) {
  if (path_.empty()) return {};
  const Vec2 p = view.robot.p_M;
  // Progress: nearest path sample within a window ahead (monotone, so loops are not skipped).
  std::size_t best = progress_;
  double best_d = 1e18;
  for (std::size_t i = progress_; i < std::min(path_.size(), progress_ + 60); ++i) {
    const double d = (path_[i] - p).norm();
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  progress_ = best;
  std::size_t look = progress_;
  while (look + 1 < path_.size() && (path_[look] - p).norm() < params_.lookahead_m) ++look;
  const Vec2 target = path_[look];
  const double err = wrapAngle(std::atan2(target.y() - p.y(), target.x() - p.x()) - view.robot.theta_rad);
  RobotCommand cmd;
  cmd.w_rps = params_.turn_gain * err;
  const double to_goal = (goal_ - p).norm();
  cmd.v_mps = rules_.robot.nominal_speed_mps * std::max(0.0, std::cos(err)) * std::min(1.0, to_goal / 0.6 + 0.2);
  if (std::abs(err) > 1.0) cmd.v_mps = 0.0;  // turn in place first
  if (waiting_) cmd.v_mps = 0.0;
  if (kind_ == PlannerKind::kSocial && params_.safety.enabled) {
    std::size_t far = look;
    while (far + 1 < path_.size() && (path_[far] - p).norm() < params_.safety.carrot_m) ++far;
    return safetyFilter(view, cmd, path_[far]);
  }
  // Safety layer of the baselines: stop for a body right ahead.
  const Vec2 fwd(std::cos(view.robot.theta_rad), std::sin(view.robot.theta_rad));
  for (std::size_t i = 0; i < view.people.size(); ++i) {
    if (!view.visible[i]) continue;
    const Vec2 d = view.people[i].p_M - p;
    const double gap = d.norm() - view.people[i].radius_m - rules_.robot.radius_m;
    if (gap < params_.safety_stop_margin_m + 0.3 * view.robot.v_mps && d.dot(fwd) > 0.3 * d.norm()) cmd.v_mps = 0.0;
  }
  return cmd;
}

bool NavigationController::updateCrowdMode(const WorldView& view, std::vector<SimEvent>& events) {
  const CrowdRules& C = rules_.crowd;
  if (kind_ != PlannerKind::kSocial || !C.enabled) return false;
  int near = 0;
  for (std::size_t i = 0; i < view.people.size(); ++i) {
    if (view.visible[i] && (view.people[i].p_M - view.robot.p_M).norm() <= C.radius_m) ++near;
  }
  if (!in_crowd_ && near >= C.min_people) {
    in_crowd_ = true;
    crowd_planned_at_ = -1e9;
    events.push_back({view.t_s, "crowd", "enter", -1, "", static_cast<double>(near)});
  } else if (in_crowd_ && near < C.exit_people) {
    in_crowd_ = false;
    events.push_back({view.t_s, "crowd", "leave", -1, "", static_cast<double>(near)});
    replan(view, "crowd_left", events, true);
  }
  if (in_crowd_ && view.t_s - crowd_planned_at_ >= params_.crowd.replan_s - 1e-9) {
    // Distance to go from the social planner's cached goal field (walls included); straight-line
    // distance when that field is not there (e.g. a goal on the grid's outer ring).
    const bool field = std::isfinite(planner_->distanceToGoal(goal_));
    const auto to_go = [&](const Vec2& p) { return field ? planner_->distanceToGoal(p) : (goal_ - p).norm(); };
    crowd_plan_ = crowd_->plan(view.robot.p_M, view.robot.theta_rad, view.robot.v_mps, visiblePeople(view), to_go,
                               Deadline::in(params_.plan_deadline_s));
    crowd_planned_at_ = view.t_s;
    plan_ms_.push_back(crowd_plan_.plan_ms);
  }
  return in_crowd_;
}

RobotCommand NavigationController::followCrowdPlan(const WorldView& view) {
  const CrowdPlan& cp = crowd_plan_;
  if (cp.p_M.size() < 2) return safetyFilter(view, {0.0, 0.0}, goal_);
  const double step = params_.crowd.planner.step_s;
  const auto k =
      std::min(cp.p_M.size() - 2, static_cast<std::size_t>(std::max(0.0, (view.t_s - crowd_planned_at_) / step)));
  const Vec2 u = (cp.p_M[k + 1] - cp.p_M[k]) / step;
  RobotCommand cmd;
  if (u.norm() > 0.05) {
    const double err = wrapAngle(std::atan2(u.y(), u.x()) - view.robot.theta_rad);
    cmd.w_rps = params_.turn_gain * err;
    cmd.v_mps = std::abs(err) > 1.0 ? 0.0 : u.norm() * std::max(0.0, std::cos(err));
  }
  const Vec2 carrot = cp.p_M[std::min(cp.p_M.size() - 1, k + 4)];
  return params_.safety.enabled ? safetyFilter(view, cmd, carrot) : cmd;
}

}  // namespace manava::navigation
