#include "manava/navigation/controllers.h"

#include <algorithm>
#include <cmath>

#include "path_util.h"

namespace manava::navigation {

ControllerParams loadControllerParams(const std::filesystem::path& path) {
  return params::readYamlFile<ControllerParams>(path);
}

ControllerProfile ControllerProfile::of(PlannerKind kind) {
  ControllerProfile p;
  switch (kind) {
    case PlannerKind::kSocial:
      p.global = Global::kSocial;
      p.plan_with_people = p.replan_on_conflict = p.crowd_mode = p.social_terms = true;
      p.local = Local::kSafetyFilter;
      break;
    case PlannerKind::kPredictive: p.local = Local::kSafetyFilter; break;
    case PlannerKind::kDwa: p.local = Local::kDwa; break;
    case PlannerKind::kSocialForce: p.local = Local::kSocialForce; break;
    case PlannerKind::kReactive: p.plan_with_people = p.people_as_obstacles = p.replan_on_point_collision = true; break;
    case PlannerKind::kVoronoi: p.global = Global::kVoronoi; break;
    case PlannerKind::kShortest: break;
  }
  return p;
}

NavigationController::NavigationController(PlannerKind kind, const RuleSet& rules, ControllerParams params)
    : kind_(kind),
      profile_(ControllerProfile::of(kind)),
      rules_(rules),
      params_(params),
      safety_(rules,
              [&] {
                SafetyParams s = params.safety;
                s.social = s.social && ControllerProfile::of(kind).social_terms;
                return s;
              }()),
      dwa_(rules, params.dwa),
      social_force_(rules, params.social_force),
      tracker_(params.tracker) {}

std::vector<PersonState> NavigationController::visiblePeople(const WorldView& view) const {
  std::vector<PersonState> out;
  for (std::size_t i = 0; i < view.people.size(); ++i) {
    if (view.visible[i]) out.push_back(view.people[i]);
  }
  return out;
}

std::vector<Vec2> NavigationController::remainingPath(const WorldView& view) const {
  return tracker_.remaining(view.robot.p_M, goal_);
}

PlanResult NavigationController::planOnce(const WorldView& view, const PlanRequest& req) {
  const Deadline dl = Deadline::in(params_.plan_deadline_s);
  if (!profile_.people_as_obstacles || req.people.empty()) return planner_->plan(req, dl);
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
  PlanResult r = shortest_->plan(req, dl, &blocked);
  if (!r.ok()) r = shortest_->plan(req, dl);  // boxed in: keep the shortest path
  return r;
}

void NavigationController::replan(const WorldView& view, const std::string& reason, std::vector<SimEvent>& events,
                                  bool with_people) {
  PlanRequest req;
  req.start_M = view.robot.p_M;
  req.start_velocity_M = view.robot.velocity();
  req.start_heading_rad = view.robot.theta_rad;
  req.goal_M = goal_;
  if (with_people && profile_.plan_with_people) req.people = visiblePeople(view);
  PlanResult r = planOnce(view, req);
  plan_ms_.push_back(r.plan_ms);
  if (!reason.empty()) {
    ++replans_;
    events.push_back({view.t_s, "replan", reason, -1, "", 0.0});
  }
  for (const PlanEvent& e : r.events) {
    if (e.type == "replan") continue;  // the controller's own replan event already counts it
    events.push_back({view.t_s, e.type, e.reason, e.person, e.side, e.distance_m});
  }
  if (!r.ok()) events.push_back({view.t_s, "plan_failed", std::string(toString(r.status)), -1, "", 0.0});
  waiting_ = r.ok() && r.wait;
  if (r.ok() && !r.path_M.empty()) tracker_.setPath(r.path_M);
  last_replan_ = view.t_s;
  plans_.push_back(std::move(r));
}

void NavigationController::reset(const WorldView& view, const Vec2& goal) {
  shortest_ =
      std::make_unique<ShortestPlanner>(view.known_map, view.structure, rules_.robot.radius_m, params_.shortest);
  social_ = nullptr;
  switch (profile_.global) {
    case ControllerProfile::Global::kSocial: {
      auto sp = std::make_unique<SocialPlanner>(view.known_map, view.structure, rules_);
      social_ = sp.get();
      planner_ = std::move(sp);
      break;
    }
    case ControllerProfile::Global::kVoronoi:
      planner_ = std::make_unique<VoronoiPlanner>(view.known_map, view.structure, rules_.robot.radius_m);
      break;
    case ControllerProfile::Global::kShortest:
      planner_ =
          std::make_unique<ShortestPlanner>(view.known_map, view.structure, rules_.robot.radius_m, params_.shortest);
      break;
  }
  if (profile_.crowd_mode)
    crowd_ = std::make_unique<CrowdPlanner>(view.known_map, view.structure, rules_, params_.crowd.planner);
  in_crowd_ = false;
  crowd_planned_at_ = -1e9;
  goal_ = goal;
  tracker_.clear();
  plan_ms_.clear();
  plans_.clear();
  replans_ = 0;
  pending_.clear();
  // The first plan sees people only for the social robot (the PRR starts from the map's path).
  replan(view, "", pending_, profile_.replan_on_conflict);  // its events are reported at the first step
}

bool NavigationController::gaveUp() const {
  if (plans_.empty() || !tracker_.path().empty() || in_crowd_) return false;
  const Status s = plans_.back().status;
  return s == Status::kInvalidStart || s == Status::kInvalidGoal || s == Status::kInfeasible;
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
  const std::vector<Vec2>& path = tracker_.path();
  for (std::size_t i = tracker_.progress(); i < path.size(); i += 2) {
    if (view.structure.clearance(view.known_map, path[i]) < rules_.robot.radius_m) return true;
  }
  return false;
}

RobotCommand NavigationController::control(const WorldView& view, std::vector<SimEvent>& events) {
  events.insert(events.end(), pending_.begin(), pending_.end());
  pending_.clear();
  if (view.map_changed && pathBlocked(view)) replan(view, "obstacle", events, profile_.replan_on_conflict);
  if (updateCrowdMode(view, events)) return followCrowdPlan(view);
  if (view.t_s - last_check_ >= params_.check_period_s - 1e-9) {
    last_check_ = view.t_s;
    const bool may_replan = view.t_s - last_replan_ >= params_.min_replan_interval_s - 1e-9;
    if (profile_.replan_on_conflict && may_replan) {
      const Conflict c = social_->firstConflict(remainingPath(view), visiblePeople(view));
      if (c.kind != Conflict::Kind::kNone || waiting_) {
        const char* why = c.kind == Conflict::Kind::kNone
                              ? "wait"
                              : (c.group                                    ? "group"
                                 : c.kind == Conflict::Kind::kPersonalSpace ? "personal_space"
                                                                            : "wrong_side");
        replan(view, why, events, true);
      }
    } else if (profile_.replan_on_point_collision && may_replan && reactiveCollisionPredicted(view)) {
      replan(view, "collision_predicted", events, true);
    }
    const std::vector<Vec2>& path = tracker_.path();
    if (!path.empty() && may_replan && tracker_.progress() < path.size() &&
        (path[tracker_.progress()] - view.robot.p_M).norm() > params_.deviation_replan_m) {
      replan(view, "deviation", events, true);
    }
  }
  return follow(view);
}

RobotCommand NavigationController::stopForBodyAhead(const WorldView& view, RobotCommand cmd) const {
  const Vec2 p = view.robot.p_M;
  const Vec2 fwd(std::cos(view.robot.theta_rad), std::sin(view.robot.theta_rad));
  for (std::size_t i = 0; i < view.people.size(); ++i) {
    if (!view.visible[i]) continue;
    const Vec2 d = view.people[i].p_M - p;
    const double gap = d.norm() - view.people[i].radius_m - rules_.robot.radius_m;
    if (gap < params_.safety_stop_margin_m + 0.3 * view.robot.v_mps && d.dot(fwd) > 0.3 * d.norm()) cmd.v_mps = 0.0;
  }
  return cmd;
}

RobotCommand NavigationController::follow(const WorldView& view) {
  if (tracker_.path().empty()) return {};
  RobotCommand cmd = tracker_.command(view.robot, goal_, rules_.robot.nominal_speed_mps);
  if (waiting_) cmd.v_mps = 0.0;
  const Vec2& p = view.robot.p_M;
  switch (profile_.local) {
    case ControllerProfile::Local::kSafetyFilter:
      if (params_.safety.enabled) return safety_.filter(view, cmd, tracker_.pointAhead(p, params_.safety.carrot_m));
      break;
    case ControllerProfile::Local::kDwa: return dwa_.command(view, tracker_.pointAhead(p, params_.carrot_m));
    case ControllerProfile::Local::kSocialForce:
      return social_force_.command(view, tracker_.pointAhead(p, params_.carrot_m));
    case ControllerProfile::Local::kStopAhead: break;
  }
  return stopForBodyAhead(view, cmd);
}

bool NavigationController::updateCrowdMode(const WorldView& view, std::vector<SimEvent>& events) {
  const CrowdRules& C = rules_.crowd;
  if (!profile_.crowd_mode || !C.enabled) return false;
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
    const bool field = social_ && std::isfinite(social_->distanceToGoal(goal_));
    const auto to_go = [&](const Vec2& p) { return field ? social_->distanceToGoal(p) : (goal_ - p).norm(); };
    crowd_plan_ = crowd_->plan(view.robot.p_M, view.robot.theta_rad, view.robot.v_mps, visiblePeople(view), to_go,
                               Deadline::in(params_.plan_deadline_s));
    crowd_planned_at_ = view.t_s;
    plan_ms_.push_back(crowd_plan_.plan_ms);
  }
  return in_crowd_;
}

RobotCommand NavigationController::followCrowdPlan(const WorldView& view) {
  const CrowdPlan& cp = crowd_plan_;
  const bool filter = params_.safety.enabled;
  if (cp.p_M.size() < 2) return filter ? safety_.filter(view, {0.0, 0.0}, goal_) : RobotCommand{0.0, 0.0};
  const double step = params_.crowd.planner.step_s;
  const auto k =
      std::min(cp.p_M.size() - 2, static_cast<std::size_t>(std::max(0.0, (view.t_s - crowd_planned_at_) / step)));
  const Vec2 u = (cp.p_M[k + 1] - cp.p_M[k]) / step;
  RobotCommand cmd;
  if (u.norm() > 0.05) {
    const double err = wrapAngle(std::atan2(u.y(), u.x()) - view.robot.theta_rad);
    cmd.w_rps = params_.tracker.turn_gain * err;
    cmd.v_mps = std::abs(err) > params_.tracker.turn_in_place_rad ? 0.0 : u.norm() * std::max(0.0, std::cos(err));
  }
  const Vec2 carrot = cp.p_M[std::min(cp.p_M.size() - 1, k + 4)];
  return filter ? safety_.filter(view, cmd, carrot) : cmd;
}

}  // namespace manava::navigation
