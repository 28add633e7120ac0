// The social robot's local planner (SafetyParams): sampled commands rolled out against the
// people's linear prediction and the walls, scored by the discomfort they would cause (entries
// into personal space, passes on the wrong side, small gaps), by progress towards a point ahead
// on the path and by closeness to the tracking command; see controllers.h.
#include <algorithm>
#include <cmath>
#include <limits>

#include "manava/navigation/controllers.h"
#include "manava/navigation/metrics.h"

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

/// Per-person scratch of one rollout, reused across candidates.
struct Scratch {
  std::vector<Vec2> prev_q;
  std::vector<std::uint8_t> entered, passed;
  void reset(std::size_t n) {
    prev_q.assign(n, Vec2::Zero());
    entered.assign(n, 0);
    passed.assign(n, 0);
  }
};

}  // namespace

RobotCommand NavigationController::safetyFilter(const WorldView& view, const RobotCommand& desired,
                                                const Vec2& carrot_M) const {
  const SafetyParams& P = params_.safety;
  const RobotParams& rp = rules_.robot;
  const ProximityParams& prox = rules_.proximity;
  const auto& W = rules_.weights;
  const double moving = rules_.groups.moving_speed_mps;
  const RobotState& r0 = view.robot;
  std::vector<Near> near;
  for (std::size_t i = 0; i < view.people.size(); ++i) {
    if (!view.visible[i]) continue;
    const PersonState& h = view.people[i];
    if ((h.p_M - r0.p_M).norm() - h.radius_m - rp.radius_m > P.activation_gap_m) continue;
    const double hd = h.heading(moving);
    const Vec2 q = h.toLocal(r0.p_M, moving);
    const Zone z = prox.zoneOf(q);
    near.push_back({h.p_M, h.v_M, h.radius_m, std::cos(hd), std::sin(hd), h.moving(moving),
                    z == Zone::kIntimate || z == Zone::kPersonal, hd});
  }
  if (near.empty()) return desired;
  const double wall_limit = 0.9 * rp.radius_m;
  const double clear0 = view.structure.clearance(view.known_map, r0.p_M);
  const bool narrow = 2.0 * clear0 < rules_.structure.narrow_width_m;
  const double w_front = narrow ? W[2] : W[3], w_side = narrow ? W[0] : W[1];
  const double front_cos = std::cos(deg2rad(45.0));
  const int steps = std::max(1, static_cast<int>(std::lround(P.horizon_s / P.rollout_dt_s)));
  Scratch sc;
  auto rollout = [&](const Candidate& cand, bool check_walls) {
    Rollout out;
    sc.reset(near.size());
    for (std::size_t j = 0; j < near.size(); ++j) {
      const Vec2 d = r0.p_M - near[j].p;
      sc.prev_q[j] = {near[j].cos_h * d.x() + near[j].sin_h * d.y(), -near[j].sin_h * d.x() + near[j].cos_h * d.y()};
    }
    Vec2 p = r0.p_M;
    double th = r0.theta_rad, v = r0.v_mps;
    const double w = std::clamp(cand.c.w_rps, -rp.max_turn_rate_rps, rp.max_turn_rate_rps);
    const double dv = rp.max_accel_mps2 * P.rollout_dt_s;
    for (int k = 1; k <= steps; ++k) {
      const double t = k * P.rollout_dt_s;
      const double wk = t <= cand.turn_s + 1e-9 ? w : 0.0;
      v += std::clamp(cand.c.v_mps - v, -dv, dv);
      const double mid = th + 0.5 * wk * P.rollout_dt_s;
      p += v * P.rollout_dt_s * Vec2(std::cos(mid), std::sin(mid));
      th += wk * P.rollout_dt_s;
      const double later = 1.0 - P.entry_discount * t / P.horizon_s;  // nearer events are surer
      double gap = kInf;
      const Near* closest = nullptr;
      for (std::size_t j = 0; j < near.size(); ++j) {
        const Near& h = near[j];
        const Vec2 hp = h.p + t * h.v;
        const Vec2 d = p - hp;
        const double g = d.norm() - h.radius - rp.radius_m;
        if (g < gap) {
          gap = g;
          closest = &h;
        }
        if (!P.social) continue;
        const Vec2 q(h.cos_h * d.x() + h.sin_h * d.y(), -h.sin_h * d.x() + h.cos_h * d.y());
        const bool inside = prox.intimate.contains(q) || prox.personal.contains(q);
        if (inside && h.inside0) {
          out.social += P.inside_cost_per_s * P.rollout_dt_s;  // already in: get out soon
        } else if (inside && !sc.entered[j]) {
          sc.entered[j] = 1;
          const bool front = q.x() > 0 && q.x() >= front_cos * q.norm();
          out.social += later * (front ? w_front : w_side);
        }
        // A head-on pass or an overtaking on the wrong side (the metrics' rule, spec §10.3 III).
        const Vec2& pq = sc.prev_q[j];
        if (h.moving && !sc.passed[j] && (pq.x() > 0) != (q.x() > 0) &&
            (prox.social.contains(q) || prox.social.contains(pq))) {
          sc.passed[j] = 1;
          const EncounterKind kind = classifyEncounter(th, h.heading);
          if (kind != EncounterKind::kCrossing) {
            const bool behind = pq.x() < 0;
            const bool overtaken = !behind && kind == EncounterKind::kOvertaking;
            const double ideal = overtaken ? -rules_.sideSign() : rules_.sideSign();
            if ((q.y() >= 0 ? 1.0 : -1.0) != ideal)
              out.social += P.wrong_side_weight * later * (behind ? (narrow ? W[6] : W[7]) : (narrow ? W[8] : W[9]));
          }
        }
        sc.prev_q[j] = q;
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
        const double cl = view.structure.clearance(view.known_map, p);
        if (cl < wall_limit && cl < clear0 - 1e-3) out.hits_wall = true;
      }
    }
    out.end_p = p;
    return out;
  };
  const Candidate tracking{desired, P.horizon_s};
  const Rollout keep = rollout(tracking, false);
  if (!std::isfinite(keep.collision_s) && keep.min_gap_m >= P.comfort_gap_m && keep.social <= 0.0) return desired;

  // Candidates: the tracking command, forward speeds × turn rates (held, or turned for a while
  // then straight: a side step), stop, and backing off.
  std::vector<Candidate> cands{tracking};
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
  // Progress lost against the tracking command, towards a point ahead on the path (no reward for
  // going faster than tracking: evasion, not haste).
  const double keep_progress = (carrot_M - r0.p_M).norm() - (carrot_M - keep.end_p).norm();
  double best_cost = kInf;
  RobotCommand best = desired;
  // Fallback order: not driving into the person at contact, then the latest contact, then the
  // largest final gap.
  bool fb_closing = true;
  double fb_time = -1.0, fb_gap = -kInf;
  RobotCommand fallback{0.0, 0.0};
  for (std::size_t i = 0; i < cands.size(); ++i) {
    const RobotCommand& c = cands[i].c;
    const Rollout ro = i == 0 ? keep : rollout(cands[i], true);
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
    const double lost = keep_progress - ((carrot_M - r0.p_M).norm() - (carrot_M - ro.end_p).norm());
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
