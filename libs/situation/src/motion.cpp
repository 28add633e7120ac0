// Motion-status state machine (see motion.h).
#include "manava/situation/motion.h"

#include <cmath>

namespace manava::situation {

MotionTracker::MotionTracker(Quantity q, double threshold, double t2, double t3, int smoothing)
    : q_(q), threshold_(threshold), t2_(t2), t3_(t3), smoothing_(smoothing < 1 ? 1 : smoothing) {}

bool MotionTracker::stepPosition(double t, const Vec3& p) { return step(t, Eigen::Vector4d(p.x(), p.y(), p.z(), 0.0)); }

bool MotionTracker::stepOrientation(double t, const Mat3& r) {
  Quat qt(r);
  // Keep every sample in the hemisphere of the window's first one, so the mean is meaningful.
  if (!window_.empty() && window_.front().dot(Eigen::Vector4d(qt.x(), qt.y(), qt.z(), qt.w())) < 0) qt.coeffs() *= -1;
  return step(t, Eigen::Vector4d(qt.x(), qt.y(), qt.z(), qt.w()));
}

Eigen::Vector4d MotionTracker::smoothed() const {
  Eigen::Vector4d m = Eigen::Vector4d::Zero();
  for (const auto& v : window_) m += v;
  m /= static_cast<double>(window_.size());
  if (q_ == Quantity::kOrientation) m.normalize();
  return m;
}

bool MotionTracker::step(double t, const Eigen::Vector4d& v) {
  window_.push_back(v);
  while (static_cast<int>(window_.size()) > smoothing_) window_.pop_front();
  settled_ = static_cast<int>(window_.size()) == smoothing_;
  for (const auto& w : window_) settled_ = settled_ && w == v;
  const Eigen::Vector4d s = smoothed();
  bool changed = false;
  if (has_last_) {
    if (q_ == Quantity::kPosition) {
      changed = (s.head<3>() - last_.head<3>()).cwiseAbs().maxCoeff() > threshold_;
    } else {
      const double c = std::min(1.0, std::abs(s.dot(last_)));
      changed = 2.0 * std::acos(c) > threshold_;
    }
  }
  last_ = s;
  has_last_ = true;
  const bool was_moving = moving();
  if (changed) {
    in_still_run_ = false;
    if (!in_change_run_) {
      in_change_run_ = true;
      change_start_ = t;
    }
    if (state_ == MotionState::kNotMoving) state_ = MotionState::kChanged;
    if (state_ == MotionState::kChanged && t - change_start_ >= t3_ - 1e-9) state_ = MotionState::kMoving;
  } else {
    in_change_run_ = false;
    if (!in_still_run_) {
      in_still_run_ = true;
      still_start_ = t;
    }
    if (state_ == MotionState::kChanged) state_ = MotionState::kNotMoving;  // a change that did not last
    if (state_ == MotionState::kMoving && t - still_start_ >= t2_ - 1e-9) state_ = MotionState::kNotMoving;
  }
  return was_moving != moving();
}

}  // namespace manava::situation
