// C²-continuous interpolation through milestones (thesis §6.2.8 "Hermite cubic polynomial with
// continuity of velocity and acceleration"; spec ch06 §9.5): a chord-length cubic spline.
#pragma once

#include <vector>

#include "manava/core/math.h"

namespace manava::navigation {

/// Piecewise cubic through points, parameterized by cumulative chord length. Each piece is a cubic
/// Hermite segment whose end tangents come from the C² (tridiagonal) system, so position, velocity
/// and acceleration are continuous at every interior milestone. Ends are natural (zero second
/// derivative) unless a start tangent is given (clamped, e.g. the robot's current heading).
class CubicSpline2 {
 public:
  /// @throws std::invalid_argument for fewer than 2 points or repeated consecutive points.
  CubicSpline2(const std::vector<Vec2>& points, const Vec2* start_tangent = nullptr);

  double length() const { return knots_.back(); }  ///< parameter range [0, length()] (chord length, metres)
  Vec2 position(double s) const;
  Vec2 derivative(double s) const;
  Vec2 secondDerivative(double s) const;
  /// Points every `step_m` of parameter, last point included.
  std::vector<Vec2> sample(double step_m) const;

 private:
  std::size_t piece(double s) const;
  std::vector<double> knots_;
  std::vector<Vec2> p_;
  std::vector<Vec2> m_;  ///< first derivatives at the knots
};

}  // namespace manava::navigation
