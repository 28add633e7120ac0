#include "manava/navigation/behaviours.h"

#include <algorithm>
#include <cmath>

namespace manava::navigation {

void ScriptedBehaviour::step(const WorldView& view, PersonState& self, Rng& /*rng*/) {
  if (view.t_s < start_ || next_ >= waypoints_.size()) {
    self.v_M = Vec2::Zero();
    return;
  }
  double budget = speed_ * view.dt_s;
  Vec2 p = self.p_M;
  while (budget > 1e-12 && next_ < waypoints_.size()) {
    const Vec2 d = waypoints_[next_] - p;
    if (d.norm() <= budget) {
      budget -= d.norm();
      p = waypoints_[next_++];
    } else {
      p += budget * d.normalized();
      budget = 0.0;
    }
  }
  self.v_M = (p - self.p_M) / view.dt_s;
  if (self.v_M.norm() > 1e-6) self.facing_rad = std::atan2(self.v_M.y(), self.v_M.x());
  self.p_M = p;
}

void ReplayBehaviour::step(const WorldView& view, PersonState& self, Rng& /*rng*/) {
  const double t = view.t_s + view.dt_s;
  self.p_M = track_.positionAt(t);
  self.v_M = track_.velocityAt(t);
  if (self.v_M.norm() > 0.05) self.facing_rad = std::atan2(self.v_M.y(), self.v_M.x());
}

void SocialForceBehaviour::step(const WorldView& view, PersonState& self, Rng& rng) {
  const SocialForceParams& P = params_;
  while (next_ < goals_.size() && (goals_[next_] - self.p_M).norm() < 0.3) ++next_;
  Vec2 f = Vec2::Zero();
  if (next_ < goals_.size()) {
    const Vec2 desired = P.desired_speed_mps * (goals_[next_] - self.p_M).normalized();
    f += (desired - self.v_M) / P.relaxation_s;
  } else {
    f += -self.v_M / P.relaxation_s;  // arrived: stop
  }
  auto repulse = [&](const Vec2& other, double other_r, double a, double b) {
    const Vec2 d = self.p_M - other;
    const double dist = d.norm();
    if (dist < 1e-9 || dist > 5.0) return;
    f += a * std::exp((self.radius_m + other_r - dist) / b) * d / dist;
  };
  for (const PersonState& o : view.people) {
    if (o.id == self.id) continue;
    repulse(o.p_M, o.radius_m, P.person_strength, P.person_range_m);
  }
  repulse(view.robot.p_M, 0.3, P.robot_strength, P.robot_range_m);
  // Walls: push along the distance-field gradient of the true map (central differences).
  const OccupancyGrid& g = view.true_map;
  const Cell c = g.cellAt(self.p_M);
  if (g.inside({c.x - 1, c.y}) && g.inside({c.x + 1, c.y}) && g.inside({c.x, c.y - 1}) && g.inside({c.x, c.y + 1})) {
    const auto& d = view.structure.field.dist_m;
    auto at = [&](int x, int y) { return static_cast<double>(d[static_cast<std::size_t>(g.index({x, y}))]); };
    const double dist = at(c.x, c.y);
    const Vec2 grad(at(c.x + 1, c.y) - at(c.x - 1, c.y), at(c.x, c.y + 1) - at(c.x, c.y - 1));
    if (grad.norm() > 1e-9 && dist < 1.5)
      f += P.wall_strength * std::exp((self.radius_m - dist) / P.wall_range_m) * grad.normalized();
  }
  f += Vec2(rng.normal(0.0, P.noise_mps2), rng.normal(0.0, P.noise_mps2));
  Vec2 v = self.v_M + view.dt_s * f;
  const double vmax = P.max_speed_factor * P.desired_speed_mps;
  if (v.norm() > vmax) v *= vmax / v.norm();
  self.v_M = v;
  self.p_M += view.dt_s * v;
  if (v.norm() > 0.05) self.facing_rad = std::atan2(v.y(), v.x());
}

}  // namespace manava::navigation
