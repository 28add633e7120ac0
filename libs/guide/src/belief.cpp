#include "manava/guide/belief.h"

#include <cmath>
#include <stdexcept>

namespace manava::guide {

BeliefSample evaluateBelief(const Vec2& robot_p_M, double robot_speed_mps, const Vec2& person_p_M,
                            double person_heading_rad, double person_speed_mps, const VarianceSet& var) {
  const Vec2 d = robot_p_M - person_p_M;
  const double c = std::cos(person_heading_rad);
  const double s = std::sin(person_heading_rad);
  BeliefSample out;
  out.u_m = d.x() * c + d.y() * s;
  out.v_m = -d.x() * s + d.y() * c;
  out.angle_rad = (out.u_m == 0.0 && out.v_m == 0.0) ? 0.0 : std::atan2(out.v_m, out.u_m);
  out.speed_diff_mps = robot_speed_mps - person_speed_mps;
  out.d1 = out.u_m * out.u_m / var.var_x + out.v_m * out.v_m / var.var_y;
  out.d2 = out.angle_rad * out.angle_rad / var.var_angle + out.speed_diff_mps * out.speed_diff_mps / var.var_speed;
  return out;
}

BeliefSample evaluateBelief(const Vec2& robot_p_M, double robot_speed_mps, const navigation::PersonState& person,
                            const VarianceSet& var, double moving_mps) {
  return evaluateBelief(robot_p_M, robot_speed_mps, person.p_M, person.heading(moving_mps), person.v_M.norm(), var);
}

double closedFormD1(const Vec2& offset_M, double theta, double var_x, double var_y) {
  const double a = std::cos(theta) * std::cos(theta) / (2 * var_x) + std::sin(theta) * std::sin(theta) / (2 * var_y);
  const double b = std::sin(2 * theta) / (4 * var_x) - std::sin(2 * theta) / (4 * var_y);
  const double cc = std::sin(theta) * std::sin(theta) / (2 * var_x) + std::cos(theta) * std::cos(theta) / (2 * var_y);
  const double dx = offset_M.x();
  const double dy = offset_M.y();
  return 2.0 * (a * dx * dx + 2.0 * b * dx * dy + cc * dy * dy);
}

double beliefDensity(const BeliefSample& s, const VarianceSet& v) {
  const double det = v.var_x * v.var_y * v.var_angle * v.var_speed;
  return std::exp(-0.5 * s.distance2()) / std::sqrt(std::pow(2.0 * kPi, 4) * det);
}

double chiSquaredCdf(double x, int dof) {
  if (x <= 0.0) return 0.0;
  const double h = 0.5 * x;
  switch (dof) {
    case 1: return std::erf(std::sqrt(h));
    case 2: return 1.0 - std::exp(-h);
    case 3: return std::erf(std::sqrt(h)) - std::sqrt(2.0 * x / kPi) * std::exp(-h);
    case 4: return 1.0 - std::exp(-h) * (1.0 + h);
    case 5: return std::erf(std::sqrt(h)) - std::sqrt(2.0 * x / kPi) * std::exp(-h) * (1.0 + x / 3.0);
    case 6: return 1.0 - std::exp(-h) * (1.0 + h + 0.5 * h * h);
    default: throw std::invalid_argument("chiSquaredCdf: dof must be 1..6");
  }
}

double chiSquaredQuantile(double p, int dof) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("chiSquaredQuantile: p must be in (0, 1)");
  double lo = 0.0;
  double hi = 1.0;
  while (chiSquaredCdf(hi, dof) < p) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12; ++i) {
    const double mid = 0.5 * (lo + hi);
    (chiSquaredCdf(mid, dof) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

const char* toString(Band b) {
  switch (b) {
    case Band::kKeep: return "keep";
    case Band::kSlow: return "slow";
    case Band::kWait: return "wait";
    case Band::kOutside: return "outside";
  }
  return "?";
}

Band classify(double d, const BeliefThresholds& t) {
  if (d < t.keep()) return Band::kKeep;
  if (d < t.wait()) return Band::kSlow;
  if (d < t.deviate()) return Band::kWait;
  return Band::kOutside;
}

double speedScale(double d, const BeliefThresholds& t) {
  const double k = t.keep();
  const double w = t.wait();
  if (d <= k) return 1.0;
  if (d >= w) return 0.0;
  return (w - d) / (w - k);
}

}  // namespace manava::guide
