// Space–time A* of the crowd planner (see crowd_planner.h). Nodes are (position, layer); a layer
// is one step of step_s. g is travel time plus people costs; h is the distance to go at the top
// speed (a lower bound of the remaining time), so the heuristic is consistent and the first node
// popped at the horizon is the cheapest there.
#include "manava/navigation/crowd_planner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "manava/core/deadline.h"
#include "manava/navigation/social_cost.h"

namespace manava::navigation {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kGoalReachedM = 0.3;
constexpr int kSubsteps = 4;  ///< samples per step: 0.125 s, so walkers cannot tunnel through the robot
}  // namespace

Vec2 CrowdPlan::firstVelocity() const {
  if (p_M.size() < 2) return Vec2::Zero();
  return (p_M[1] - p_M[0]) / std::max(1e-9, t_s[1] - t_s[0]);
}

CrowdPlanner::CrowdPlanner(const OccupancyGrid& grid, const Structure& structure, const RuleSet& rules,
                           CrowdPlannerParams params)
    : grid_(grid), structure_(structure), rules_(rules), params_(std::move(params)), model_(rules_) {}

int CrowdPlanner::slot(const Vec2& p, int layer) const {
  const Vec2 d = (p - origin_) / params_.cell_m;
  const int x = static_cast<int>(std::floor(d.x())), y = static_cast<int>(std::floor(d.y()));
  if (x < 0 || y < 0 || x >= side_cells_ || y >= side_cells_) return -1;
  return (layer * side_cells_ + y) * side_cells_ + x;
}

double CrowdPlanner::stepCost(const Vec2& a, const Vec2& b, int layer, double heading) const {
  const CrowdPlannerParams& P = params_;
  const CrowdRules& C = rules_.crowd;
  const ProximityParams& prox = rules_.proximity;
  const double rr = rules_.robot.radius_m;
  const double dt = P.step_s / kSubsteps;
  const std::size_t n = people_.size();
  // What depends on the sub-step time only: trust in the prediction and the grown regions.
  struct Sub {
    double trust;
    RegionShape personal, social;
  };
  std::array<Sub, kSubsteps + 1> sub;
  for (int s = 1; s <= kSubsteps; ++s) {
    const double t = (layer * kSubsteps + s) * dt;
    const double grow = C.prediction_growth_mps * t;
    // The social region grows like the personal one, or a path that keeps out of the grown
    // personal region would pass outside the social one and never learn its side.
    sub[static_cast<std::size_t>(s)] = {1.0 - P.uncertainty_discount * std::min(1.0, t / P.horizon_s),
                                        prox.personal.grown(grow, grow, grow, grow),
                                        prox.social.grown(grow, grow, grow, grow)};
  }
  const Vec2 mid = 0.5 * (a + b);
  const double half_step = 0.5 * (b - a).norm();
  double cost = 0.0;
  for (const std::size_t j : near_) {
    const Person& h = people_[j];
    const Vec2* track = &predicted_[static_cast<std::size_t>(layer * kSubsteps) * n + j];  // stride n
    // Quick reject: no region of this person reaches the step's segment (positions at both ends
    // of the step bound the motion of both).
    const Vec2& h1 = track[kSubsteps * n];
    const double reach = reach_m_ + half_step + 0.5 * (h1 - track[0]).norm();
    if ((mid - 0.5 * (track[0] + h1)).squaredNorm() > reach * reach) continue;
    const double contact = h.radius + rr + P.contact_gap_m;
    Vec2 q_prev = Vec2::Zero();
    for (int s = 0; s <= kSubsteps; ++s) {
      const Vec2 d = a + (static_cast<double>(s) / kSubsteps) * (b - a) - track[static_cast<std::size_t>(s) * n];
      const Vec2 q(h.cos_h * d.x() + h.sin_h * d.y(), -h.sin_h * d.x() + h.cos_h * d.y());
      if (s > 0) {
        if (d.squaredNorm() < contact * contact) return -1.0;
        const Sub& u = sub[static_cast<std::size_t>(s)];
        cost += u.trust * dt * model_.occupancyRate(q, u.personal);
        // III: the model's pass rule against the grown social region.
        if (h.moving && SocialCostModel::passed(q_prev, q, u.social) &&
            model_.judgePass(q_prev, q, heading, h.heading).wrongSide())
          cost += u.trust * model_.crowdWrongSideCost();
      }
      q_prev = q;
    }
  }
  return cost;
}

int CrowdPlanner::prepare(const Vec2& start_M, const std::vector<PersonState>& people) {
  const CrowdPlannerParams& P = params_;
  const double moving = rules_.groups.moving_speed_mps;
  people_.clear();
  for (const PersonState& h : people) {
    if ((h.p_M - start_M).norm() > P.people_range_m) continue;
    const double hd = h.heading(moving);
    people_.push_back({h.p_M, h.v_M, h.radius_m, std::cos(hd), std::sin(hd), h.moving(moving), hd});
  }
  const int layers = std::max(1, static_cast<int>(std::lround(P.horizon_s / P.step_s)));
  // Every person's predicted position at every sub-step, and how far any of their regions reach.
  const std::size_t np = people_.size();
  predicted_.resize(static_cast<std::size_t>(layers * kSubsteps + 1) * np);
  for (int k = 0; k <= layers * kSubsteps; ++k) {
    for (std::size_t j = 0; j < np; ++j) {
      predicted_[static_cast<std::size_t>(k) * np + j] = people_[j].p + (k * P.step_s / kSubsteps) * people_[j].v;
    }
  }
  const RegionShape& so = rules_.proximity.social;
  const RegionShape& pe = rules_.proximity.personal;
  const double grown_personal =
      std::max({pe.front_m, pe.back_m, pe.left_m, pe.right_m}) + rules_.crowd.prediction_growth_mps * P.horizon_s;
  reach_m_ = std::max({so.front_m, so.back_m, so.left_m, so.right_m, grown_personal}) + rules_.robot.radius_m;
  // Slots of (cell, layer), stamped with the call's generation instead of cleared.
  side_cells_ = static_cast<int>(std::ceil(2.0 * P.window_m / P.cell_m));
  origin_ = start_M - Vec2::Constant(P.window_m);
  const std::size_t slots = static_cast<std::size_t>(side_cells_) * side_cells_ * (layers + 1);
  if (best_g_.size() != slots) {
    best_g_.assign(slots, kInf);
    stamp_.assign(slots, 0);
    generation_ = 0;
  }
  if (++generation_ == 0) {  // wrapped: every stamp is stale again
    std::fill(stamp_.begin(), stamp_.end(), 0);
    generation_ = 1;
  }
  v_top_ = std::max(rules_.robot.max_speed_mps, *std::max_element(P.speeds_mps.begin(), P.speeds_mps.end()));
  nodes_.clear();
  open_.clear();
  return layers;
}

bool CrowdPlanner::worse(int a, int b) const {
  const Node& x = nodes_[static_cast<std::size_t>(a)];
  const Node& y = nodes_[static_cast<std::size_t>(b)];
  return x.f != y.f ? x.f > y.f : (x.layer != y.layer ? x.layer < y.layer : a > b);
}

void CrowdPlanner::push(int parent, const Vec2& p, double heading, double speed, double extra,
                        const DistanceToGo& to_go) {
  const Node& n = nodes_[static_cast<std::size_t>(parent)];
  const int s = slot(p, n.layer + 1);
  if (s < 0) return;
  const double g = n.g + params_.step_s + extra;
  const auto si = static_cast<std::size_t>(s);
  if (stamp_[si] == generation_ && best_g_[si] <= g) return;
  const double h = params_.heuristic_weight * to_go(p) / v_top_;
  if (!std::isfinite(h)) return;
  stamp_[si] = generation_;
  best_g_[si] = g;
  const int layer = n.layer + 1;  // n is invalid once nodes_ grows
  nodes_.push_back({p, g, g + h, heading, static_cast<float>(speed), layer, parent});
  open_.push_back(static_cast<int>(nodes_.size()) - 1);
  std::push_heap(open_.begin(), open_.end(), [this](int a, int b) { return worse(a, b); });
}

void CrowdPlanner::expand(int i, const DistanceToGo& to_go) {
  const CrowdPlannerParams& P = params_;
  const Node n = nodes_[static_cast<std::size_t>(i)];
  const std::size_t np = people_.size();
  const double clearance = rules_.robot.radius_m + 0.05;
  // People who can matter to any step out of this node (their regions reach its children).
  near_.clear();
  const double reach = reach_m_ + v_top_ * P.step_s;
  for (std::size_t j = 0; j < np; ++j) {
    const Vec2& h0 = predicted_[static_cast<std::size_t>(n.layer * kSubsteps) * np + j];
    const Vec2& h1 = predicted_[static_cast<std::size_t>((n.layer + 1) * kSubsteps) * np + j];
    const double r = reach + 0.5 * (h1 - h0).norm();
    if ((n.p - 0.5 * (h0 + h1)).squaredNorm() <= r * r) near_.push_back(j);
  }
  // A child whose slot already holds a cheaper node than this one's lower bound needs no cost.
  const auto dominated = [&](const Vec2& p) {
    const int s = slot(p, n.layer + 1);
    return s < 0 || (stamp_[static_cast<std::size_t>(s)] == generation_ &&
                     best_g_[static_cast<std::size_t>(s)] <= n.g + P.step_s);
  };
  // Wait in place.
  const double wait = dominated(n.p) ? -1.0 : stepCost(n.p, n.p, n.layer, n.heading);
  if (wait >= 0.0) push(i, n.p, n.heading, 0.0, wait, to_go);
  for (int k = 0; k < P.headings; ++k) {
    const double dir = wrapAngle(2.0 * kPi * k / P.headings);
    const double turn = std::abs(wrapAngle(dir - n.heading));
    if (n.speed > 0.1 && turn > P.max_turn_rad) continue;  // a moving unicycle cannot reverse in one step
    const Vec2 u(std::cos(dir), std::sin(dir));
    for (double v : P.speeds_mps) {
      const Vec2 p = n.p + v * P.step_s * u;
      if (dominated(p) || structure_.clearance(grid_, p) < clearance ||
          structure_.clearance(grid_, 0.5 * (n.p + p)) < clearance)
        continue;
      const double c = stepCost(n.p, p, n.layer, dir);
      if (c < 0.0) continue;
      const double retreat = std::max(0.0, to_go(p) - to_go(n.p));
      push(i, p, dir, v,
           c + P.turn_cost_per_rad * turn + P.retreat_cost_per_m * retreat + P.distance_cost_per_m * v * P.step_s,
           to_go);
    }
  }
}

CrowdPlan CrowdPlanner::plan(const Vec2& start_M, double heading_rad, double speed_mps,
                             const std::vector<PersonState>& people, const DistanceToGo& to_go,
                             const Deadline& deadline) {
  const Stopwatch watch;
  const int layers = prepare(start_M, people);
  double h0 = params_.heuristic_weight * to_go(start_M) / v_top_;
  if (!std::isfinite(h0)) h0 = 0.0;
  nodes_.push_back({start_M, 0.0, h0, heading_rad, static_cast<float>(speed_mps), 0, -1});
  open_.push_back(0);
  const auto cmp = [this](int a, int b) { return worse(a, b); };
  int result = -1, best = 0, expansions = 0;
  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), cmp);
    const int i = open_.back();
    open_.pop_back();
    const Node& n = nodes_[static_cast<std::size_t>(i)];
    if (n.layer > 0 && best_g_[static_cast<std::size_t>(slot(n.p, n.layer))] < n.g) continue;  // stale
    const Node& b = nodes_[static_cast<std::size_t>(best)];
    if (n.layer > b.layer || (n.layer == b.layer && n.f < b.f)) best = i;
    if (n.layer == layers || to_go(n.p) < kGoalReachedM) {
      result = i;
      break;
    }
    if (expansions >= params_.max_expansions || deadline.expired()) break;
    ++expansions;
    expand(i, to_go);
  }
  // The cheapest node at the horizon (or the goal); on a budget or deadline stop, the best of
  // the deepest layer reached.
  CrowdPlan out;
  const int end = result >= 0 ? result : best;
  out.expansions = expansions;
  if (result >= 0) {
    out.status = Status::kExact;
  } else if (end > 0) {
    out.status = Status::kApproximate;
    out.failures.push_back({"crowd",
                            expansions >= params_.max_expansions ? "max_expansions" : "deadline",
                            {{"expansions", expansions}, {"layer", nodes_[static_cast<std::size_t>(end)].layer}},
                            "stopped before the horizon: the best partial path is kept"});
  } else if (deadline.expired()) {
    out.status = Status::kTimeout;
    out.failures.push_back({"crowd", "deadline", {{"expansions", expansions}}, "the deadline passed before any step"});
  } else {
    out.status = Status::kInfeasible;
    out.failures.push_back(
        {"crowd", "contact_gap", {{"expansions", expansions}}, "every step from the start collides"});
  }
  for (int i = end; i >= 0; i = nodes_[static_cast<std::size_t>(i)].parent) {
    out.p_M.push_back(nodes_[static_cast<std::size_t>(i)].p);
    out.t_s.push_back(nodes_[static_cast<std::size_t>(i)].layer * params_.step_s);
  }
  std::reverse(out.p_M.begin(), out.p_M.end());
  std::reverse(out.t_s.begin(), out.t_s.end());
  out.cost = nodes_[static_cast<std::size_t>(end)].g;
  out.plan_ms = watch.elapsedMs();
  return out;
}

}  // namespace manava::navigation

namespace manava::navigation {

PlanResult CrowdPlanner::plan(const PlanRequest& req, const Deadline& deadline) {
  PlanResult out;
  if (deadline.expired()) {
    out.status = Status::kTimeout;
    out.failures.push_back({"start", "deadline", {}, "the deadline had passed before planning started"});
    return out;
  }
  const Outcome ends = checkEndpoints(grid_, req.start_M, req.goal_M);
  if (!ends.ok()) {
    out.status = ends.status;
    out.failures = ends.failures;
    return out;
  }
  const Vec2 goal = req.goal_M;
  const CrowdPlan cp = plan(
      req.start_M, req.start_heading_rad, req.start_velocity_M.norm(), req.people,
      [goal](const Vec2& p) { return (goal - p).norm(); }, deadline);
  out.status = cp.status;
  out.failures = cp.failures;
  out.plan_ms = cp.plan_ms;
  if (cp.ok()) {
    for (std::size_t i = 0; i < cp.p_M.size(); ++i) {
      if (i == 0 || (cp.p_M[i] - out.path_M.back()).norm() > 1e-9) out.path_M.push_back(cp.p_M[i]);
    }
    if (out.path_M.size() < 2) out.path_M.push_back(out.path_M.back());  // waiting in place
    out.milestones_M = out.path_M;
    out.length_m = polylineLength(out.path_M);
  }
  return out;
}

}  // namespace manava::navigation
