#include "manava/core/math.h"

#include <gtest/gtest.h>

namespace manava {
namespace {

TEST(Math, RpyRoundTrip) {
  const Vec3 rpy(0.3, -0.4, 2.0);
  const Mat3 r = rotationFromRpy(rpy.x(), rpy.y(), rpy.z());
  EXPECT_TRUE(rpyFromRotation(r).isApprox(rpy, 1e-12));
}

TEST(Math, YawRotatesXIntoY) {
  const Pose p = makePose(Vec3(1, 2, 3), Vec3(0, 0, deg2rad(90)));
  const Vec3 q = p * Vec3(1, 0, 0);
  EXPECT_NEAR(q.x(), 1.0, 1e-12);
  EXPECT_NEAR(q.y(), 3.0, 1e-12);
  EXPECT_NEAR(q.z(), 3.0, 1e-12);
}

TEST(Math, WrapAngle) {
  EXPECT_NEAR(wrapAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(-kPi / 2 - 2 * kPi), -kPi / 2, 1e-12);
}

TEST(Math, AabbOverlapAndContain) {
  Aabb a;
  EXPECT_TRUE(a.empty());
  a.extend(Vec3(0, 0, 0));
  a.extend(Vec3(1, 1, 1));
  Aabb b;
  b.extend(Vec3(0.5, 0.5, 0.5));
  b.extend(Vec3(2, 2, 2));
  EXPECT_TRUE(a.overlaps(b));
  EXPECT_TRUE(a.contains(Vec3(0.2, 0.9, 1.0)));
  EXPECT_FALSE(a.contains(Vec3(1.2, 0.9, 1.0)));
}

}  // namespace
}  // namespace manava
