// The social robot's local planner (SafetyParams): sampled commands rolled out against the
// people's linear prediction and the walls, scored by the discomfort they would cause (entries
// into personal space, passes on the wrong side, small gaps), by progress towards a point ahead
// on the path and by closeness to the tracking command; see safety.h.
#include "manava/navigation/safety.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "manava/navigation/social_cost.h"

namespace manava::navigation {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A person near the robot, with the heading frame the metrics use (spec §10.3).
struct Near {
  Vec2 p, v;
  double radius;
  double cos_h, sin_h;
  bool moving;
  bool inside0;  ///< the robot is in their personal space already
  double heading;
  Vec2 local(const Vec2& d) const { return {cos_h * d.x() + sin_h * d.y(), -sin_h * d.x() + cos_h * d.y()}; }
};

struct Rollout {
  double collision_s = kInf;  ///< first time a gap < contact
  double min_gap_m = kInf;
  double end_gap_m = kInf;     ///< smallest gap at the last step
  bool robot_closing = false;  ///< at the first contact the robot itself moves towards that person
  bool hits_wall = false;
  double social = 0.0;  ///< predicted discomfort (weighted entries, wrong-side passes, time inside)
  Vec2 end_p = Vec2::Zero();
};

/// A sampled command: (v, w) with the turn held for `turn_s`, then straight.
struct Candidate {
  RobotCommand c;
  double turn_s;
};

/// Everything a rollout reads, fixed for one control step; `prev_q`, `entered` and `passed` are
/// per-person scratch reused across candidates.
struct RolloutContext {
  const SafetyParams& P;
  const RuleSet& rules;
  const SocialCostModel& model;
  const WorldView& view;
  std::vector<Near> near;
  double clear0 = 0.0;  ///< clearance at the robot now
  bool narrow = false;  ///< thesis weights: narrow passage or open space
  std::vector<Vec2> prev_q;
  std::vector<std::uint8_t> entered, passed;
};

std::vector<Near> nearPeople(const WorldView& view, const SocialCostModel& model, double activation_gap_m) {
  const RuleSet& rules = model.rules();
  const double moving = rules.groups.moving_speed_mps;
  std::vector<Near> near;
  for (std::size_t i = 0; i < view.people.size(); ++i) {
    if (!view.visible[i]) continue;
    const PersonState& h = view.people[i];
    if ((h.p_M - view.robot.p_M).norm() - h.radius_m - rules.robot.radius_m > activation_gap_m) continue;
    const double hd = h.heading(moving);
    near.push_back({h.p_M, h.v_M, h.radius_m, std::cos(hd), std::sin(hd), h.moving(moving),
                    model.inPersonalSpace(h.toLocal(view.robot.p_M, moving)), hd});
  }
  return near;
}

/// Discomfort of the rollout's robot position p (heading th) at time t for person j: a first
/// entry into personal space, time inside for someone already close, a wrong-side pass (the
/// SocialCostModel's regions, front cone, pass rule and weights, as the metrics score them).
double socialCost(RolloutContext& x, std::size_t j, const Vec2& p, double th, double t) {
  const SafetyParams& P = x.P;
  const SocialCostModel& model = x.model;
  const Near& h = x.near[j];
  const double later = 1.0 - P.entry_discount * t / P.horizon_s;  // nearer events are surer
  const Vec2 q = h.local(p - (h.p + t * h.v));
  double cost = 0.0;
  const bool inside = model.inPersonalSpace(q);
  if (inside && h.inside0) {
    cost += P.inside_cost_per_s * P.rollout_dt_s;  // already in: get out soon
  } else if (inside && !x.entered[j]) {
    x.entered[j] = 1;
    cost += later * model.entryWeight(model.inFront(q), x.narrow);
  }
  const Vec2& pq = x.prev_q[j];
  if (h.moving && !x.passed[j] && model.passed(pq, q)) {
    x.passed[j] = 1;
    const PassJudgement pass = model.judgePass(pq, q, th, h.heading);
    if (pass.wrongSide()) cost += P.wrong_side_weight * later * model.wrongSideWeight(pass.robot_behind, x.narrow);
  }
  x.prev_q[j] = q;
  return cost;
}

/// Rolls a candidate out for SafetyParams::horizon_s (accelerations limited).
Rollout rollOut(RolloutContext& x, const Candidate& cand, bool check_walls) {
  const SafetyParams& P = x.P;
  const RobotParams& rp = x.rules.robot;
  const RobotState& r0 = x.view.robot;
  Rollout out;
  const std::size_t n = x.near.size();
  x.entered.assign(n, 0);
  x.passed.assign(n, 0);
  x.prev_q.resize(n);
  for (std::size_t j = 0; j < n; ++j) x.prev_q[j] = x.near[j].local(r0.p_M - x.near[j].p);
  Vec2 p = r0.p_M;
  double th = r0.theta_rad, v = r0.v_mps;
  const double w = std::clamp(cand.c.w_rps, -rp.max_turn_rate_rps, rp.max_turn_rate_rps);
  const double dv = rp.max_accel_mps2 * P.rollout_dt_s;
  const int steps = std::max(1, static_cast<int>(std::lround(P.horizon_s / P.rollout_dt_s)));
  for (int k = 1; k <= steps; ++k) {
    const double t = k * P.rollout_dt_s;
    const double wk = t <= cand.turn_s + 1e-9 ? w : 0.0;
    v += std::clamp(cand.c.v_mps - v, -dv, dv);
    const double mid = th + 0.5 * wk * P.rollout_dt_s;
    p += v * P.rollout_dt_s * Vec2(std::cos(mid), std::sin(mid));
    th += wk * P.rollout_dt_s;
    double gap = kInf;
    const Near* closest = nullptr;
    for (std::size_t j = 0; j < n; ++j) {
      const double g = (p - (x.near[j].p + t * x.near[j].v)).norm() - x.near[j].radius - rp.radius_m;
      if (g < gap) {
        gap = g;
        closest = &x.near[j];
      }
      if (P.social) out.social += socialCost(x, j, p, th, t);
    }
    out.min_gap_m = std::min(out.min_gap_m, gap);
    if (gap < P.contact_gap_m && !std::isfinite(out.collision_s)) {
      out.collision_s = t;
      const Vec2 to_person = (closest->p + t * closest->v) - p;
      const Vec2 vel = v * Vec2(std::cos(th), std::sin(th));
      out.robot_closing = to_person.norm() > 1e-9 && vel.dot(to_person.normalized()) > P.closing_speed_mps;
    }
    if (k == steps) out.end_gap_m = gap;
    if (check_walls && t <= P.wall_horizon_s + 1e-9) {
      const double cl = x.view.structure.clearance(x.view.known_map, p);
      if (cl < 0.9 * rp.radius_m && cl < x.clear0 - 1e-3) out.hits_wall = true;
    }
  }
  out.end_p = p;
  return out;
}

/// The tracking command first, then forward speeds × turn rates (held, or turned for a while then
/// straight: a side step), stop, and backing off.
std::vector<Candidate> candidates(const SafetyParams& P, const RobotParams& rp, const RobotCommand& desired) {
  std::vector<Candidate> cands{{desired, P.horizon_s}};
  const double v_top = rp.max_speed_mps;  // evading may use the full speed
  const double rev = std::min(P.reverse_speed_mps, rp.max_reverse_speed_mps);
  std::vector<double> speeds;
  for (int i = 0; i < P.speed_samples; ++i) speeds.push_back(v_top * i / std::max(1, P.speed_samples - 1));
  if (rev > 0.0) {
    speeds.push_back(-rev);
    speeds.push_back(-0.5 * rev);
  }
  for (double v : speeds) {
    for (int j = 0; j < P.turn_samples; ++j) {
      const double w = rp.max_turn_rate_rps * (2.0 * j / std::max(1, P.turn_samples - 1) - 1.0);
      cands.push_back({{v, w}, P.horizon_s});
      if (P.social && w != 0.0) cands.push_back({{v, w}, P.side_step_turn_s});
    }
    cands.push_back({{v, desired.w_rps}, P.horizon_s});
  }
  return cands;
}

}  // namespace

RobotCommand SafetyFilter::filter(const WorldView& view, const RobotCommand& desired, const Vec2& carrot_M) const {
  const SafetyParams& P = params_;
  RolloutContext x{P, rules_, model_, view, nearPeople(view, model_, P.activation_gap_m), 0.0, false, {}, {}, {}};
  if (x.near.empty()) return desired;
  x.clear0 = view.structure.clearance(view.known_map, view.robot.p_M);
  x.narrow = 2.0 * x.clear0 < rules_.structure.narrow_width_m;
  const std::vector<Candidate> cands = candidates(P, rules_.robot, desired);
  const Rollout keep = rollOut(x, cands[0], false);
  if (!std::isfinite(keep.collision_s) && keep.min_gap_m >= P.comfort_gap_m && keep.social <= 0.0) return desired;

  // Progress lost against the tracking command, towards a point ahead on the path (no reward for
  // going faster than tracking: evasion, not haste).
  const Vec2& p0 = view.robot.p_M;
  const double keep_progress = (carrot_M - p0).norm() - (carrot_M - keep.end_p).norm();
  double best_cost = kInf;
  RobotCommand best = desired;
  // Fallback order: not driving into the person at contact, then the latest contact, then the
  // largest final gap.
  bool fb_closing = true;
  double fb_time = -1.0, fb_gap = -kInf;
  RobotCommand fallback{0.0, 0.0};
  for (std::size_t i = 0; i < cands.size(); ++i) {
    const RobotCommand& c = cands[i].c;
    const Rollout ro = i == 0 ? keep : rollOut(x, cands[i], true);
    if (ro.hits_wall) continue;
    if (std::isfinite(ro.collision_s)) {
      const double tc = std::round(ro.collision_s / P.rollout_dt_s);
      const bool better =
          fb_time < 0.0 || (fb_closing && !ro.robot_closing) ||
          (fb_closing == ro.robot_closing && (tc > fb_time || (tc == fb_time && ro.end_gap_m > fb_gap)));
      if (better) {
        fb_closing = ro.robot_closing;
        fb_time = tc;
        fb_gap = ro.end_gap_m;
        fallback = c;
      }
      continue;
    }
    const double lost = keep_progress - ((carrot_M - p0).norm() - (carrot_M - ro.end_p).norm());
    const double cost = std::abs(c.v_mps - desired.v_mps) + P.turn_weight * std::abs(c.w_rps - desired.w_rps) +
                        P.gap_weight * std::max(0.0, P.comfort_gap_m - ro.min_gap_m) + ro.social +
                        (P.social ? P.progress_weight * std::max(0.0, lost) : 0.0);
    if (cost < best_cost) {
      best_cost = cost;
      best = c;
    }
  }
  if (std::isfinite(best_cost)) return best;
  return fb_time >= 0.0 ? fallback : RobotCommand{0.0, 0.0};
}

}  // namespace manava::navigation
