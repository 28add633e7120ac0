// The social robot's local safety layer (SafetyParams): sampled (v, w) commands rolled out
// against the people's linear prediction and the walls; see controllers.h.
#include <algorithm>
#include <cmath>
#include <limits>

#include "manava/navigation/controllers.h"

namespace manava::navigation {

namespace {

struct Rollout {
  double collision_s = std::numeric_limits<double>::infinity();  ///< first time a gap < contact
  double min_gap_m = std::numeric_limits<double>::infinity();
  double end_gap_m = std::numeric_limits<double>::infinity();  ///< smallest gap at the last step
  bool robot_closing = false;  ///< at the first contact the robot itself moves towards that person
  bool hits_wall = false;
};

}  // namespace

RobotCommand NavigationController::safetyFilter(const WorldView& view, const RobotCommand& desired) const {
  const SafetyParams& P = params_.safety;
  const RobotParams& rp = rules_.robot;
  const RobotState& r0 = view.robot;
  struct Near {
    Vec2 p, v;
    double radius;
  };
  std::vector<Near> near;
  for (std::size_t i = 0; i < view.people.size(); ++i) {
    if (!view.visible[i]) continue;
    const PersonState& h = view.people[i];
    if ((h.p_M - r0.p_M).norm() - h.radius_m - rp.radius_m > P.activation_gap_m) continue;
    near.push_back({h.p_M, h.v_M, h.radius_m});
  }
  if (near.empty()) return desired;
  const double wall_limit = 0.9 * rp.radius_m;
  const double clear0 = view.structure.clearance(view.known_map, r0.p_M);
  const int steps = std::max(1, static_cast<int>(std::lround(P.horizon_s / P.rollout_dt_s)));
  auto rollout = [&](const RobotCommand& c, bool check_walls) {
    Rollout out;
    Vec2 p = r0.p_M;
    double th = r0.theta_rad, v = r0.v_mps;
    const double w = std::clamp(c.w_rps, -rp.max_turn_rate_rps, rp.max_turn_rate_rps);
    const double dv = rp.max_accel_mps2 * P.rollout_dt_s;
    for (int k = 1; k <= steps; ++k) {
      const double t = k * P.rollout_dt_s;
      v += std::clamp(c.v_mps - v, -dv, dv);
      const double mid = th + 0.5 * w * P.rollout_dt_s;
      p += v * P.rollout_dt_s * Vec2(std::cos(mid), std::sin(mid));
      th += w * P.rollout_dt_s;
      double gap = std::numeric_limits<double>::infinity();
      const Near* closest = nullptr;
      for (const Near& h : near) {
        const double g = (p - (h.p + t * h.v)).norm() - h.radius - rp.radius_m;
        if (g < gap) {
          gap = g;
          closest = &h;
        }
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
    return out;
  };
  const Rollout keep = rollout(desired, false);
  if (!std::isfinite(keep.collision_s) && keep.min_gap_m >= P.comfort_gap_m) return desired;

  // Candidates: the tracking command, forward speeds × turn rates, stop, and backing off.
  std::vector<RobotCommand> cands{desired};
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
      cands.push_back({v, w});
    }
    cands.push_back({v, desired.w_rps});
  }
  double best_cost = std::numeric_limits<double>::infinity();
  RobotCommand best = desired;
  // Fallback order: not driving into the person at contact, then the latest contact, then the
  // largest final gap.
  bool fb_closing = true;
  double fb_time = -1.0, fb_gap = -std::numeric_limits<double>::infinity();
  RobotCommand fallback{0.0, 0.0};
  for (std::size_t i = 0; i < cands.size(); ++i) {
    const RobotCommand& c = cands[i];
    const Rollout ro = i == 0 ? keep : rollout(c, true);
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
    const double cost = std::abs(c.v_mps - desired.v_mps) + P.turn_weight * std::abs(c.w_rps - desired.w_rps) +
                        P.gap_weight * std::max(0.0, P.comfort_gap_m - ro.min_gap_m);
    if (cost < best_cost) {
      best_cost = cost;
      best = c;
    }
  }
  if (std::isfinite(best_cost)) return best;
  return fb_time >= 0.0 ? fallback : RobotCommand{0.0, 0.0};
}

}  // namespace manava::navigation
