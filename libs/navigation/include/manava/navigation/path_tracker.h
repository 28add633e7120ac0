// Pure-pursuit path tracking, a public component shared by every robot of the navigation layer
// (and reusable by the guide): monotone progress along the path, a lookahead target, a turn rate
// proportional to the heading error, turning in place when the error is large, slowing down near
// the goal.
#pragma once

#include <cstddef>
#include <vector>

#include "manava/core/math.h"
#include "manava/core/params.h"
#include "manava/navigation/simulator.h"

namespace manava::navigation {

struct PathTrackerParams {
  double lookahead_m = 0.5;         ///< pure-pursuit lookahead
  double turn_gain = 2.5;           ///< w = gain * heading error
  double turn_in_place_rad = 1.0;   ///< heading errors beyond this turn in place (v = 0)
  double slow_down_m = 0.6;         ///< speed scales down linearly within this distance of the goal
  double min_speed_fraction = 0.2;  ///< ... but not below this share of the nominal speed
  int progress_window = 60;         ///< samples searched ahead for the nearest one (no loop skipping)
  /// Share of the speed kept beyond turn_in_place_rad (0: turn in place; the guide keeps 0.1 so
  /// that the person it leads sees it move on).
  double turn_speed_fraction = 0.0;
  /// > 0: the speed is also capped at this many m/s per metre left to the goal, but not below
  /// approach_min_mps (the guide's arrival profile; 0 keeps only the linear slow-down above).
  double approach_speed_per_m = 0.0;
  double approach_min_mps = 0.0;
  double stop_within_m = 0.0;  ///< a lookahead point nearer than this stops the robot (0: never)

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    using namespace params;
    v("lookahead_m", p.lookahead_m, positive());
    v("turn_gain", p.turn_gain, positive());
    v("turn_in_place_deg", p.turn_in_place_rad, degrees(between(1, 180)));
    v("slow_down_m", p.slow_down_m, positive());
    v("min_speed_fraction", p.min_speed_fraction, fraction());
    v("progress_window", p.progress_window, between(1, 100000));
    v("turn_speed_fraction", p.turn_speed_fraction, fraction());
    v("approach_speed_per_m", p.approach_speed_per_m, nonNegative());
    v("approach_min_mps", p.approach_min_mps, nonNegative());
    v("stop_within_m", p.stop_within_m, nonNegative());
  }
};

class PathTracker {
 public:
  explicit PathTracker(PathTrackerParams params = {}) : params_(params) {}

  /// A new path (progress restarts at its first sample).
  void setPath(std::vector<Vec2> path_M);
  void clear() { setPath({}); }
  const std::vector<Vec2>& path() const { return path_; }
  std::size_t progress() const { return progress_; }
  /// No path, or p_M within `tolerance_m` of its last point.
  bool finished(const Vec2& p_M, double tolerance_m) const {
    return path_.empty() || (p_M - path_.back()).norm() < tolerance_m;
  }

  /// The command towards the lookahead point at `nominal_mps` (zero without a path); advances
  /// the progress. `goal_M` sets the slow-down.
  RobotCommand command(const RobotState& robot, const Vec2& goal_M, double nominal_mps);
  /// The path point at least `distance_m` from p_M ahead of the progress (the last one if none).
  Vec2 pointAhead(const Vec2& p_M, double distance_m) const;
  /// The robot's position followed by the rest of the path after the progress.
  std::vector<Vec2> remaining(const Vec2& p_M, const Vec2& goal_M) const;

  const PathTrackerParams& params() const { return params_; }

 private:
  PathTrackerParams params_;
  std::vector<Vec2> path_;
  std::size_t progress_ = 0;
};

}  // namespace manava::navigation
