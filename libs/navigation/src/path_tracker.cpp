#include "manava/navigation/path_tracker.h"

#include <algorithm>
#include <cmath>

namespace manava::navigation {

void PathTracker::setPath(std::vector<Vec2> path_M) {
  path_ = std::move(path_M);
  progress_ = 0;
}

Vec2 PathTracker::pointAhead(const Vec2& p, double distance_m) const {
  std::size_t i = progress_;
  while (i + 1 < path_.size() && (path_[i] - p).norm() < distance_m) ++i;
  return path_.empty() ? p : path_[std::min(i, path_.size() - 1)];
}

std::vector<Vec2> PathTracker::remaining(const Vec2& p, const Vec2& goal) const {
  std::vector<Vec2> rest{p};
  for (std::size_t i = progress_ + 1; i < path_.size(); ++i) rest.push_back(path_[i]);
  if (rest.size() < 2) rest.push_back(goal);
  return rest;
}

RobotCommand PathTracker::command(const RobotState& robot, const Vec2& goal, double nominal) {
  if (path_.empty()) return {};
  const Vec2 p = robot.p_M;
  // Progress: nearest path sample within a window ahead (monotone, so loops are not skipped).
  std::size_t best = progress_;
  double best_d = 1e18;
  const std::size_t end = std::min(path_.size(), progress_ + static_cast<std::size_t>(params_.progress_window));
  for (std::size_t i = progress_; i < end; ++i) {
    const double d = (path_[i] - p).norm();
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  progress_ = best;
  const Vec2 target = pointAhead(p, params_.lookahead_m);
  if (params_.stop_within_m > 0.0 && (target - p).norm() < params_.stop_within_m) return {};
  const double err = wrapAngle(std::atan2(target.y() - p.y(), target.x() - p.x()) - robot.theta_rad);
  RobotCommand cmd;
  cmd.w_rps = params_.turn_gain * err;
  const double to_goal = (goal - p).norm();
  if (params_.approach_speed_per_m > 0.0)
    nominal = std::min(nominal, std::max(params_.approach_min_mps, params_.approach_speed_per_m * to_goal));
  cmd.v_mps = nominal * std::max(0.0, std::cos(err)) *
              std::min(1.0, to_goal / params_.slow_down_m + params_.min_speed_fraction);
  if (std::abs(err) > params_.turn_in_place_rad) cmd.v_mps = nominal * params_.turn_speed_fraction;
  return cmd;
}

}  // namespace manava::navigation
