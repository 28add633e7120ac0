#include "manava/navigation/local_planners.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace manava::navigation {

RobotCommand DwaPlanner::command(const WorldView& view, const Vec2& carrot) const {
  const DwaParams& P = params_;
  const RobotParams& rp = rules_.robot;
  const RobotState& r0 = view.robot;
  std::vector<const PersonState*> near;
  for (std::size_t i = 0; i < view.people.size(); ++i) {
    if (view.visible[i] && (view.people[i].p_M - r0.p_M).norm() < P.people_range_m) near.push_back(&view.people[i]);
  }
  const double clear0 = view.structure.clearance(view.known_map, r0.p_M);
  const double dv = rp.max_accel_mps2 * P.window_s;
  const double v_lo = std::max(0.0, r0.v_mps - dv), v_hi = std::min(rp.max_speed_mps, r0.v_mps + dv);
  const int steps = std::max(1, static_cast<int>(std::lround(P.horizon_s / P.rollout_dt_s)));
  double best = -std::numeric_limits<double>::infinity();
  RobotCommand out{0.0, 0.0};
  for (int i = 0; i < P.speed_samples; ++i) {
    const double v = v_lo + (v_hi - v_lo) * i / std::max(1, P.speed_samples - 1);
    for (int j = 0; j < P.turn_samples; ++j) {
      // Turn rates spaced quadratically: fine near straight ahead (small heading corrections
      // over a 2 s rollout), coarse at the limits.
      const double u = 2.0 * j / std::max(1, P.turn_samples - 1) - 1.0;
      const double w = rp.max_turn_rate_rps * u * std::abs(u);
      Vec2 p = r0.p_M;
      double th = r0.theta_rad, min_gap = P.clearance_cap_m;
      bool ok = true;
      for (int k = 1; k <= steps && ok; ++k) {
        const double t = k * P.rollout_dt_s;
        p +=
            v * P.rollout_dt_s * Vec2(std::cos(th + 0.5 * w * P.rollout_dt_s), std::sin(th + 0.5 * w * P.rollout_dt_s));
        th += w * P.rollout_dt_s;
        for (const PersonState* h : near) {
          const double gap = (p - h->predict(t)).norm() - h->radius_m - rp.radius_m;
          min_gap = std::min(min_gap, gap);
          if (gap < P.contact_gap_m) ok = false;
        }
        // Walls: a body gap below the contact gap is inadmissible unless the robot started that
        // close and does not get closer (so it can leave a wall it stands by).
        const double wall_gap = view.structure.clearance(view.known_map, p) - rp.radius_m;
        if (wall_gap < P.contact_gap_m && wall_gap < clear0 - rp.radius_m - 1e-3) ok = false;
        min_gap = std::min(min_gap, std::max(0.0, wall_gap));
      }
      // Admissible: it can stop before the nearest contact at the robot's deceleration.
      if (!ok || v > std::sqrt(2.0 * rp.max_accel_mps2 * std::max(0.0, min_gap))) continue;
      // Progress towards the carrot over the rollout (normalised to [-1, 1]) plus the end
      // heading's alignment with it: standing still never beats moving towards it.
      const Vec2 to = carrot - p;
      const double progress = ((carrot - r0.p_M).norm() - to.norm()) / (rp.max_speed_mps * P.horizon_s);
      const double align = to.norm() < 1e-6 ? 1.0 : 0.5 * (1.0 + std::cos(wrapAngle(std::atan2(to.y(), to.x()) - th)));
      const double heading = 0.5 * align + progress;
      const double score = P.heading_weight * heading + P.clearance_weight * (min_gap / P.clearance_cap_m) +
                           P.velocity_weight * (v / rp.max_speed_mps);
      if (score > best) {
        best = score;
        out = {v, w};
      }
    }
  }
  if (!std::isfinite(best)) {  // nothing admissible: stop and face the carrot
    const double err = wrapAngle(std::atan2(carrot.y() - r0.p_M.y(), carrot.x() - r0.p_M.x()) - r0.theta_rad);
    out = {0.0, std::clamp(2.0 * err, -rp.max_turn_rate_rps, rp.max_turn_rate_rps)};
  }
  return out;
}

RobotCommand SocialForceRobot::command(const WorldView& view, const Vec2& carrot) const {
  const SocialForceRobotParams& P = params_;
  const RobotParams& rp = rules_.robot;
  const RobotState& r0 = view.robot;
  const Vec2 v0 = r0.velocity();
  Vec2 f = Vec2::Zero();
  const Vec2 to = carrot - r0.p_M;
  if (to.norm() > 1e-6) f += (rp.nominal_speed_mps * to.normalized() - v0) / P.relaxation_s;
  for (std::size_t i = 0; i < view.people.size(); ++i) {
    if (!view.visible[i]) continue;
    const Vec2 d = r0.p_M - view.people[i].p_M;
    const double dist = d.norm();
    if (dist < 1e-9 || dist > P.people_range_m) continue;
    f += P.person_strength * std::exp((rp.radius_m + view.people[i].radius_m - dist) / P.person_range_m) * d / dist;
  }
  // Walls: along the distance-field gradient of the known map (central differences).
  const OccupancyGrid& g = view.known_map;
  const Cell c = g.cellAt(r0.p_M);
  if (g.inside({c.x - 1, c.y}) && g.inside({c.x + 1, c.y}) && g.inside({c.x, c.y - 1}) && g.inside({c.x, c.y + 1})) {
    const auto& dist = view.structure.field.dist_m;
    auto at = [&](int x, int y) { return static_cast<double>(dist[static_cast<std::size_t>(g.index({x, y}))]); };
    const Vec2 grad(at(c.x + 1, c.y) - at(c.x - 1, c.y), at(c.x, c.y + 1) - at(c.x, c.y - 1));
    const double here = at(c.x, c.y);
    if (grad.norm() > 1e-9 && here < 1.5)
      f += P.wall_strength * std::exp((rp.radius_m - here) / P.wall_range_m) * grad.normalized();
  }
  Vec2 v = v0 + view.dt_s * f;
  if (v.norm() > rp.max_speed_mps) v *= rp.max_speed_mps / v.norm();
  RobotCommand cmd;
  if (v.norm() < 0.02) return cmd;
  const double err = wrapAngle(std::atan2(v.y(), v.x()) - r0.theta_rad);
  cmd.w_rps = std::clamp(P.turn_gain * err, -rp.max_turn_rate_rps, rp.max_turn_rate_rps);
  cmd.v_mps = std::abs(err) > 1.0 ? 0.0 : v.norm() * std::max(0.0, std::cos(err));
  return cmd;
}

}  // namespace manava::navigation
