// The C² chord-length spline: continuity at knots and a hand-solved three-point case.
#include "manava/navigation/spline.h"

#include <gtest/gtest.h>

#include <cmath>

namespace manava::navigation {
namespace {

TEST(Spline, ThreePointArchMatchesHandSolvedTangents) {
  // Knots at chord lengths 0, √2, 2√2. With natural ends the tridiagonal system (rows
  // 2m0+m1 = 3d0; m0+4m1+m2 = 3(d0+d1); m1+2m2 = 3d1, d0 = (1,1)/√2, d1 = (1,-1)/√2) solves to
  // m0 = (1, 1.5)/√2, m1 = (1, 0)/√2, m2 = (1, -1.5)/√2.
  const CubicSpline2 s({{0, 0}, {1, 1}, {2, 0}});
  const double r2 = std::sqrt(2.0);
  EXPECT_NEAR(s.length(), 2 * r2, 1e-12);
  EXPECT_NEAR((s.derivative(0.0) - Vec2(1, 1.5) / r2).norm(), 0.0, 1e-12);
  EXPECT_NEAR((s.derivative(r2) - Vec2(1, 0) / r2).norm(), 0.0, 1e-12);
  EXPECT_NEAR((s.derivative(2 * r2) - Vec2(1, -1.5) / r2).norm(), 0.0, 1e-12);
  // Interpolates the points, natural (zero curvature) ends.
  EXPECT_NEAR((s.position(r2) - Vec2(1, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(s.secondDerivative(0.0).norm(), 0.0, 1e-9);
  EXPECT_NEAR(s.secondDerivative(2 * r2).norm(), 0.0, 1e-9);
  // Symmetric about x = 1.
  for (double u : {0.3, 0.7, 1.1}) {
    const Vec2 a = s.position(u), b = s.position(2 * r2 - u);
    EXPECT_NEAR(a.x() + b.x(), 2.0, 1e-12);
    EXPECT_NEAR(a.y(), b.y(), 1e-12);
  }
}

TEST(Spline, PositionVelocityAccelerationContinuousAtEveryKnot) {
  const std::vector<Vec2> pts{{0, 0}, {2, 0.5}, {2.5, 2}, {4, 2.2}, {6, 0.3}, {6.2, 0.1}};
  const Vec2 tangent(1.0, -1.0);
  for (const Vec2* t : {static_cast<const Vec2*>(nullptr), &tangent}) {
    const CubicSpline2 s(pts, t);
    double knot = 0.0;
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
      knot += (pts[i] - pts[i - 1]).norm();
      const double e = 1e-7;
      EXPECT_NEAR((s.position(knot) - pts[i]).norm(), 0.0, 1e-12) << "knot " << i;
      EXPECT_NEAR((s.position(knot - e) - s.position(knot + e)).norm(), 0.0, 1e-6);
      EXPECT_NEAR((s.derivative(knot - e) - s.derivative(knot + e)).norm(), 0.0, 1e-5) << "C1 at knot " << i;
      EXPECT_NEAR((s.secondDerivative(knot - e) - s.secondDerivative(knot + e)).norm(), 0.0, 1e-4)
          << "C2 at knot " << i;
    }
  }
  // The clamped start follows the given heading (unit tangent).
  const CubicSpline2 c(pts, &tangent);
  EXPECT_NEAR((c.derivative(0.0) - tangent.normalized()).norm(), 0.0, 1e-12);
}

TEST(Spline, DerivativesMatchFiniteDifferencesInsidePieces) {
  const CubicSpline2 s({{0, 0}, {1, 2}, {3, 1}, {4, 4}});
  for (double u = 0.2; u < s.length() - 0.2; u += 0.37) {
    const double h = 1e-5;
    const Vec2 fd1 = (s.position(u + h) - s.position(u - h)) / (2 * h);
    const Vec2 fd2 = (s.derivative(u + h) - s.derivative(u - h)) / (2 * h);
    EXPECT_NEAR((fd1 - s.derivative(u)).norm(), 0.0, 1e-6) << u;
    EXPECT_NEAR((fd2 - s.secondDerivative(u)).norm(), 0.0, 1e-5) << u;
  }
}

TEST(Spline, RejectsDegenerateInput) {
  EXPECT_THROW(CubicSpline2({{1, 1}}), std::invalid_argument);
  EXPECT_THROW(CubicSpline2({{0, 0}, {1, 1}, {1, 1}}), std::invalid_argument);
}

}  // namespace
}  // namespace manava::navigation
