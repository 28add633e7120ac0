// The public PathTracker in its two profiles: the navigation robots' (turn in place, linear
// slow-down near the goal) and the guide's (creep on while turning, speed capped by the distance
// left, stop at the end), each command checked against its closed form.
#include "manava/navigation/path_tracker.h"

#include <gtest/gtest.h>

#include <cmath>

namespace manava::navigation {
namespace {

/// A straight path along +x from (0, 0) to (length, 0), a sample every 5 cm.
std::vector<Vec2> straight(double length) {
  std::vector<Vec2> p;
  for (int i = 0; i * 0.05 <= length + 1e-9; ++i) p.emplace_back(i * 0.05, 0.0);
  return p;
}

PathTrackerParams guideProfile() {
  return {.lookahead_m = 0.5,
          .turn_gain = 2.5,
          .turn_in_place_rad = deg2rad(60.0),
          .slow_down_m = 0.6,
          .min_speed_fraction = 1.0,
          .progress_window = 60,
          .turn_speed_fraction = 0.1,
          .approach_speed_per_m = 1.0,
          .approach_min_mps = 0.15,
          .stop_within_m = 0.05};
}

TEST(PathTracker, NavigationProfileTurnsInPlaceAndSlowsLinearly) {
  PathTracker t;
  t.setPath(straight(10.0));
  const Vec2 goal(10.0, 0.0);
  // On the path, facing along it: full speed far from the goal, no turn.
  RobotCommand c = t.command({{1.0, 0.0}, 0.0}, goal, 0.7);
  EXPECT_DOUBLE_EQ(c.v_mps, 0.7);
  EXPECT_DOUBLE_EQ(c.w_rps, 0.0);
  // Facing 90° off: turn in place at gain × error.
  c = t.command({{1.0, 0.0}, kPi / 2}, goal, 0.7);
  EXPECT_DOUBLE_EQ(c.v_mps, 0.0);
  EXPECT_NEAR(c.w_rps, -2.5 * kPi / 2, 1e-9);
  // 0.3 m before the goal of a 1 m path: 0.7 × min(1, 0.3 / 0.6 + 0.2) = 0.49.
  t.setPath(straight(1.0));
  c = t.command({{0.7, 0.0}, 0.0}, {1.0, 0.0}, 0.7);
  EXPECT_NEAR(c.v_mps, 0.7 * 0.7, 1e-9);
}

TEST(PathTracker, GuideProfileCreepsWhileTurningAndCapsTheApproach) {
  PathTracker t(guideProfile());
  t.setPath(straight(10.0));
  const Vec2 goal(10.0, 0.0);
  // 30° off (below 60°): v = 0.7 cos 30°.
  RobotCommand c = t.command({{1.0, 0.0}, deg2rad(30.0)}, goal, 0.7);
  EXPECT_NEAR(c.v_mps, 0.7 * std::cos(deg2rad(30.0)), 1e-12);
  // 90° off: it keeps 10 % of its speed instead of stopping.
  c = t.command({{1.0, 0.0}, kPi / 2}, goal, 0.7);
  EXPECT_NEAR(c.v_mps, 0.07, 1e-12);
  // 0.4 m before the end of a 1 m path: the speed is capped at 0.4 m/s (1 m/s per metre left) …
  const Vec2 end(1.0, 0.0);
  t.setPath(straight(1.0));
  c = t.command({{0.6, 0.0}, 0.0}, end, 0.7);
  EXPECT_NEAR(c.v_mps, 0.4, 1e-9);
  // … but not below 0.15 m/s.
  c = t.command({{0.9, 0.0}, 0.0}, end, 0.7);
  EXPECT_NEAR(c.v_mps, 0.15, 1e-9);
  // At the last sample: the lookahead point is under 5 cm away, so it stops.
  c = t.command({{1.0, 0.0}, 0.0}, end, 0.7);
  EXPECT_EQ(c.v_mps, 0.0);
  EXPECT_EQ(c.w_rps, 0.0);
  EXPECT_TRUE(t.finished({0.9, 0.0}, 0.25));
  EXPECT_FALSE(t.finished({0.5, 0.0}, 0.25));
}

}  // namespace
}  // namespace manava::navigation
