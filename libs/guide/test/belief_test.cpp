// Belief about joint commitment: hand-computed Mahalanobis distances, χ² thresholds, the
// person-frame convention and the thesis's sign pitfall (spec ch06 §11.3–§11.4).
#include "manava/guide/belief.h"

#include <gtest/gtest.h>

#include <cmath>

namespace manava::guide {
namespace {

const VarianceSet kMentor{3.5, 1.75, 2.0 * kPi / 3.0, 1.0};

TEST(Belief, RobotStraightAheadIsPurelyAlongTheAxis) {
  // Person at (1, 1) heading +y; robot 2 m ahead of it, same speed: D1 = 4/3.5, Δθ = 0.
  const BeliefSample s = evaluateBelief({1.0, 3.0}, 0.7, {1.0, 1.0}, kPi / 2, 0.7, kMentor);
  EXPECT_NEAR(s.u_m, 2.0, 1e-12);
  EXPECT_NEAR(s.v_m, 0.0, 1e-12);
  EXPECT_NEAR(s.angle_rad, 0.0, 1e-12);
  EXPECT_NEAR(s.d1, 4.0 / 3.5, 1e-12);
  EXPECT_NEAR(s.d2, 0.0, 1e-12);
}

TEST(Belief, RobotBesideAddsTheAngleTerm) {
  // Robot 1 m to the person's left, person heading 0: D1 = 1/1.75, Δθ = π/2, D2 = (π/2)²/(2π/3) = 3π/8.
  const BeliefSample s = evaluateBelief({0.0, 1.0}, 0.5, {0.0, 0.0}, 0.0, 0.5, kMentor);
  EXPECT_NEAR(s.v_m, 1.0, 1e-12);
  EXPECT_NEAR(s.angle_rad, kPi / 2, 1e-12);
  EXPECT_NEAR(s.d1, 1.0 / 1.75, 1e-12);
  EXPECT_NEAR(s.d2, 3.0 * kPi / 8.0, 1e-12);
}

TEST(Belief, RobotDirectlyBehindIsOutsideTheNoDeviationRegion) {
  // Δθ = π alone gives π²/(2π/3) = 1.5π = 4.712 > 3.357 (spec §11.4 worked illustration).
  const BeliefSample s = evaluateBelief({-0.01, 0.0}, 0.0, {0.0, 0.0}, 0.0, 0.0, kMentor);
  EXPECT_NEAR(std::abs(s.angle_rad), kPi, 1e-12);
  EXPECT_NEAR(s.d2, 1.5 * kPi, 1e-9);
  EXPECT_EQ(classify(s.distance2(), BeliefThresholds{}), Band::kOutside);
}

TEST(Belief, SpeedDifferenceTerm) {
  // Person stopped, robot at 1 m/s, robot 1 m ahead: D = 1/3.5 + 1/1.
  const BeliefSample s = evaluateBelief({1.0, 0.0}, 1.0, {0.0, 0.0}, 0.0, 0.0, kMentor);
  EXPECT_NEAR(s.distance2(), 1.0 / 3.5 + 1.0, 1e-12);
}

TEST(Belief, PersonFrameConventionAvoidsTheSignPitfall) {
  // Spec §11.3: θ = 0.5 rad, unit offset along +θ. In the person's frame that is straight ahead:
  // D1 = 1/σx² = 0.2857. The printed closed form (b = sin2θ/(4σy²) − sin2θ/(4σx²)) gives 0.488.
  const double th = 0.5;
  const Vec2 offset(std::cos(th), std::sin(th));
  const BeliefSample s = evaluateBelief(offset, 0.0, Vec2::Zero(), th, 0.0, kMentor);
  EXPECT_NEAR(s.d1, 1.0 / 3.5, 1e-12);
  const auto printed = [&](const Vec2& d) {
    const double a = std::cos(th) * std::cos(th) / 7.0 + std::sin(th) * std::sin(th) / 3.5;
    const double b = std::sin(2 * th) / (4 * 1.75) - std::sin(2 * th) / (4 * 3.5);
    const double c = std::sin(th) * std::sin(th) / 7.0 + std::cos(th) * std::cos(th) / 3.5;
    return 2.0 * (a * d.x() * d.x() + 2 * b * d.x() * d.y() + c * d.y() * d.y());
  };
  EXPECT_NEAR(printed(offset), 0.488, 5e-4);
  // The printed form is the person-frame value for the mirrored angle −θ ...
  const Vec2 mirrored(std::cos(-th), std::sin(-th));
  EXPECT_NEAR(printed(mirrored), 1.0 / 3.5, 1e-12);
  // ... and the sign-corrected closed form agrees with the person-frame value everywhere.
  for (double a = -3.0; a <= 3.0; a += 0.37) {
    const Vec2 d = 1.7 * Vec2(std::cos(a), std::sin(a)) + Vec2(0.2, -0.4);
    const BeliefSample q = evaluateBelief(d, 0.0, Vec2::Zero(), th, 0.0, kMentor);
    EXPECT_NEAR(closedFormD1(d, th, 3.5, 1.75), q.d1, 1e-12) << a;
  }
}

TEST(ChiSquared, ThresholdsOfTheSpec) {
  EXPECT_NEAR(chiSquaredQuantile(0.50, 4), 3.357, 1e-3);  // the thesis's 3.36
  EXPECT_NEAR(chiSquaredQuantile(0.35, 4), 2.470, 1e-3);
  EXPECT_NEAR(chiSquaredQuantile(0.45, 4), 3.047, 1e-3);
  EXPECT_NEAR(chiSquaredQuantile(0.55, 4), 3.687, 1e-3);
  EXPECT_NEAR(chiSquaredQuantile(0.30, 3), 1.424, 1e-3);
  EXPECT_NEAR(chiSquaredQuantile(0.50, 2), 2.0 * std::log(2.0), 1e-9);  // closed form: 2 ln 2
}

TEST(ChiSquared, CdfIsTheInverseOfTheQuantile) {
  for (int dof = 1; dof <= 6; ++dof) {
    for (double p : {0.05, 0.3, 0.5, 0.9, 0.99}) EXPECT_NEAR(chiSquaredCdf(chiSquaredQuantile(p, dof), dof), p, 1e-9);
  }
  EXPECT_THROW(chiSquaredCdf(1.0, 7), std::invalid_argument);
  EXPECT_THROW(chiSquaredQuantile(1.0, 4), std::invalid_argument);
}

TEST(Bands, StraightAheadDistancesOfTheWorkedIllustration) {
  // Equal speeds, robot ahead at d: keep below 2.94 m, slow to 3.27 m, wait to 3.43 m.
  const BeliefThresholds t;
  const auto at = [&](double d) { return classify(d * d / 3.5, t); };
  EXPECT_EQ(at(2.90), Band::kKeep);
  EXPECT_EQ(at(3.00), Band::kSlow);
  EXPECT_EQ(at(3.30), Band::kWait);
  EXPECT_EQ(at(3.50), Band::kOutside);
}

TEST(Bands, SpeedScaleIsLinearAcrossTheSlowBand) {
  const BeliefThresholds t;
  EXPECT_DOUBLE_EQ(speedScale(1.0, t), 1.0);
  EXPECT_DOUBLE_EQ(speedScale(t.keep(), t), 1.0);
  EXPECT_NEAR(speedScale(0.5 * (t.keep() + t.wait()), t), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(speedScale(t.wait(), t), 0.0);
  EXPECT_DOUBLE_EQ(speedScale(10.0, t), 0.0);
}

TEST(Belief, DensityMatchesTheFormula) {
  const BeliefSample s = evaluateBelief({1.0, 0.5}, 0.5, {0.0, 0.0}, 0.0, 0.8, kMentor);
  const double det = 3.5 * 1.75 * (2.0 * kPi / 3.0) * 1.0;
  EXPECT_NEAR(beliefDensity(s, kMentor), std::exp(-0.5 * s.distance2()) / std::sqrt(std::pow(2 * kPi, 4) * det), 1e-15);
}

}  // namespace
}  // namespace manava::guide
