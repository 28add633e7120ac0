// Belief about the joint commitment of guiding (thesis §6.4.3–§6.4.4; spec ch06 §11.3–§11.4):
// a 4-variate Gaussian over X = (robot x, robot y, robot angle about the person's axis, robot
// speed) centred on the person, evaluated through the squared Mahalanobis distance D = D1 + D2
// and compared with χ² percentiles.
//
// Frame convention: everything is computed in the person's frame H (x forward along the
// person's heading, y to the person's left). The thesis's closed form (6.5)–(6.6) with the
// printed sign of b orients σx at −θ (spec §11.3 pitfall); rotating the offset into H first
// avoids the pitfall by construction, and D1 = u²/σx² + v²/σy² with σx along the person's axis.
#pragma once

#include <string>

#include "manava/core/math.h"
#include "manava/core/params.h"
#include "manava/navigation/people.h"

namespace manava::guide {

/// One diagonal covariance (σx², σy², σΔθ², σs²): metres², metres², rad², (m/s)².
/// σx is along the person's axis, σy lateral.
struct VarianceSet {
  double var_x = 3.5;
  double var_y = 1.75;
  double var_angle = 2.0 * kPi / 3.0;
  double var_speed = 1.0;

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("var_x", p.var_x, params::positive());
    v("var_y", p.var_y, params::positive());
    v("var_angle", p.var_angle, params::positive());
    v("var_speed", p.var_speed, params::positive());
  }
};

/// The named variance sets of the guide (spec §11.4, §11.9), loaded from data/guide/guide.yaml.
struct VarianceSets {
  VarianceSet mentor{3.5, 1.75, 2.0 * kPi / 3.0, 1.0};  ///< guiding (thesis)
  VarianceSet narrow{3.5, 1.75, kPi, 1.0};              ///< passage too narrow for side by side (thesis)
  VarianceSet resume{3.5, 1.75, kPi / 2.0, 0.5};        ///< returning from wait (thesis)
  VarianceSet passing{2.5, 1.25, 5.0 * kPi / 6.0,
                      1.0};  ///< person passing the other way (angle: thesis; distances tightened: ours)
  VarianceSet meeting{3.5, 1.75, 2.0 * kPi / 3.0, 1.0};  ///< P(P_meet), 3-D (speed unused; spec §11.9 INTERP)

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("mentor", p.mentor);
    v("narrow", p.narrow);
    v("resume", p.resume);
    v("passing", p.passing);
    v("meeting", p.meeting);
  }
};

/// The robot as seen from the person, and the two parts of the squared Mahalanobis distance.
struct BeliefSample {
  double u_m = 0.0;             ///< robot position along the person's axis (frame H)
  double v_m = 0.0;             ///< robot position to the person's left (frame H)
  double angle_rad = 0.0;       ///< Δθ = atan2(v, u) ∈ (−π, π]: 0 = straight ahead of the person
  double speed_diff_mps = 0.0;  ///< S_r − S_h
  double d1 = 0.0;              ///< positional part u²/σx² + v²/σy²
  double d2 = 0.0;              ///< Δθ²/σΔθ² + (S_r − S_h)²/σs²
  double distance2() const { return d1 + d2; }
};

/// The robot's position, speed and the person's state (position, heading, speed), frame M.
/// `person_heading_rad` is the direction of motion when moving, else the facing direction.
BeliefSample evaluateBelief(const Vec2& robot_p_M, double robot_speed_mps, const Vec2& person_p_M,
                            double person_heading_rad, double person_speed_mps, const VarianceSet& var);

/// Convenience overload on a tracked person.
BeliefSample evaluateBelief(const Vec2& robot_p_M, double robot_speed_mps, const navigation::PersonState& person,
                            const VarianceSet& var, double moving_mps = 0.2);

/// The same positional quantity as the thesis's closed form (6.5)–(6.6), with θ measured the way
/// it must be for σx to lie along the person's heading (b with the opposite sign of the print).
/// Kept for the cross-check test; evaluateBelief is what the guide uses.
double closedFormD1(const Vec2& offset_M, double theta_rad, double var_x, double var_y);

/// The density (6.3) for reference (the guide only uses the distance).
double beliefDensity(const BeliefSample& s, const VarianceSet& var);

/// CDF of the χ² distribution with `dof` ∈ {1, …, 6} degrees of freedom (closed forms).
double chiSquaredCdf(double x, int dof);
/// Quantile: the x with chiSquaredCdf(x, dof) = p, p ∈ (0, 1) (bisection to 1e-12).
double chiSquaredQuantile(double p, int dof);

/// The speed/decision band of a 4-D distance against the guide thresholds.
enum class Band { kKeep, kSlow, kWait, kOutside };
const char* toString(Band b);

/// Thresholds as "top p %" probability masses (spec §11.4) and their χ² values.
struct BeliefThresholds {
  double keep_mass = 0.35;     ///< keep speed inside
  double wait_mass = 0.45;     ///< slow proportionally between keep and wait; stop beyond
  double deviate_mass = 0.50;  ///< no deviation inside (the thesis's 3.36)
  double passing_mass = 0.55;  ///< Case III supportive inside
  double meeting_mass = 0.30;  ///< Case I supportive inside (3-D)
  double keep() const { return chiSquaredQuantile(keep_mass, 4); }
  double wait() const { return chiSquaredQuantile(wait_mass, 4); }
  double deviate() const { return chiSquaredQuantile(deviate_mass, 4); }
  double passing() const { return chiSquaredQuantile(passing_mass, 4); }
  double meeting() const { return chiSquaredQuantile(meeting_mass, 3); }

  /// Masses in (0, 1); keep < wait <= deviate is GuideParams::validate()'s.
  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    const params::Check mass = params::range(0, 1, true, true);
    v("keep_mass", p.keep_mass, mass);
    v("wait_mass", p.wait_mass, mass);
    v("deviate_mass", p.deviate_mass, mass);
    v("passing_mass", p.passing_mass, mass);
    v("meeting_mass", p.meeting_mass, mass);
  }
};

Band classify(double distance2, const BeliefThresholds& t);

/// Speed scale of the mentor state: 1 in the keep band, linear to 0 across the slow band, 0 beyond.
double speedScale(double distance2, const BeliefThresholds& t);

}  // namespace manava::guide
