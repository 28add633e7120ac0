// The motion-status state machine of §5.4.1 (Fig 5.16, reconstruction A21): a change is a
// frame-to-frame difference of the smoothed value beyond a noise threshold; MOVING is asserted only
// after changes went on for t3, NOT_MOVING only after non-changes went on for t2.
#pragma once

#include <deque>

#include "manava/core/math.h"

namespace manava::situation {

enum class MotionState { kNotMoving, kChanged, kMoving };

/// One tracked quantity: a position (per-axis threshold, m) or an orientation (angle, rad).
class MotionTracker {
 public:
  enum class Quantity { kPosition, kOrientation };
  MotionTracker() = default;
  MotionTracker(Quantity q, double threshold, double t2, double t3, int smoothing);

  /// Feeds the value at time t. @returns true when the asserted state (moving or not) flipped.
  bool stepPosition(double t, const Vec3& p);
  bool stepOrientation(double t, const Mat3& r);
  bool moving() const { return state_ == MotionState::kMoving; }
  MotionState state() const { return state_; }
  /// False when feeding the same value again could not change anything (skippable).
  bool active() const { return state_ != MotionState::kNotMoving || !settled_; }

 private:
  bool step(double t, const Eigen::Vector4d& v);
  Eigen::Vector4d smoothed() const;
  Quantity q_ = Quantity::kPosition;
  double threshold_ = 0.01, t2_ = 1.0, t3_ = 1.0;
  int smoothing_ = 1;
  std::deque<Eigen::Vector4d> window_;  ///< xyz (w unused) or a quaternion (x, y, z, w)
  Eigen::Vector4d last_ = Eigen::Vector4d::Zero();
  bool has_last_ = false, settled_ = false;
  MotionState state_ = MotionState::kNotMoving;
  double change_start_ = 0.0, still_start_ = 0.0;
  bool in_change_run_ = false, in_still_run_ = false;
};

}  // namespace manava::situation
