// Social metrics on hand-made trajectories: zone times, passes and their side, crossings of a
// flow (no side convention), the weighted discomfort weights, collision attribution.
#include "manava/navigation/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "manava/navigation/behaviours.h"

namespace manava::navigation {
namespace {

/// Open 20 m × 10 m box (clearance everywhere far above the 1.25 m narrow limit at y ≈ 4–6).
OccupancyGrid openBox() { return walledArea(20.0, 10.0); }

/// Straight motion from a at velocity v, sampled every 0.1 s for `duration` seconds.
std::vector<TrajectorySample> line(const Vec2& a, const Vec2& v, double duration, double facing) {
  std::vector<TrajectorySample> out;
  for (int k = 0; k * 0.1 <= duration + 1e-9; ++k) {
    out.push_back({k * 0.1, a + (k * 0.1) * v, v, v.norm() > 0 ? std::atan2(v.y(), v.x()) : facing, true});
  }
  return out;
}

SimResult runWith(std::vector<TrajectorySample> robot, std::vector<TrajectorySample> person) {
  SimResult r;
  r.success = true;
  r.time_s = robot.back().t_s;
  r.robot = std::move(robot);
  r.person_ids = {1};
  r.person_radii = {0.25};
  r.people = {std::move(person)};
  return r;
}

struct Fixture {
  OccupancyGrid map = openBox();
  Structure structure = buildStructure(map);
  RuleSet rules;
  Metrics compute(const SimResult& r) const {
    return computeMetrics(r, MetricsContext{map, structure, rules, 20.0, 0.1});
  }
};

TEST(Metrics, ZoneTimesOfAStraightPassInFrontOfAStandingPerson) {
  // Person at (10, 5) facing +y; the robot crosses 1.0 m in front of them at 1 m/s along x.
  // Personal region (front 1.2, side 0.7): |x - 10| <= 0.7 sqrt(1 - (1/1.2)²) = 0.387 m;
  // social (front 3.5, side 1.5): |x - 10| <= 1.5 sqrt(1 - (1/3.5)²) = 1.437 m. Samples every
  // 0.1 m: 7 inside personal (0.7 s), 29 inside social of which 22 not personal (2.2 s).
  Fixture f;
  const SimResult r = runWith(line({1, 6}, {1, 0}, 18, 0), line({10, 5}, {0, 0}, 18, kPi / 2));
  const Metrics m = f.compute(r);
  EXPECT_NEAR(m.personal_time_s, 0.7, 1e-9);
  EXPECT_NEAR(m.social_time_s, 2.2, 1e-9);
  EXPECT_EQ(m.intimate_time_s, 0.0);
  EXPECT_NEAR(m.min_person_distance_m.value(), 1.0, 1e-9);
  EXPECT_EQ(m.collisions, 0);
  // One entry into personal space, in front (16.7° off the heading), open space: W4 = 3.
  EXPECT_EQ(m.discomfort.physical, 1);
  EXPECT_DOUBLE_EQ(m.discomfort.weighted_physical, 3.0);
  EXPECT_DOUBLE_EQ(m.weighted_discomfort, 3.0);
  EXPECT_EQ(m.passes, 0);  // a standing person is not "passed" (only moving people)
}

TEST(Metrics, WeightsAreReadFromTheRuleSetByEventType) {
  Fixture f;
  f.rules.weights = {10, 20, 40, 30, 50, 60, 70, 80, 90, 100};
  const Metrics front = f.compute(runWith(line({1, 6}, {1, 0}, 18, 0), line({10, 5}, {0, 0}, 18, kPi / 2)));
  EXPECT_DOUBLE_EQ(front.weighted_discomfort, 30.0);  // I, front, open = W4
  // From behind, 0.5 m to the right of a person facing +y: the robot enters personal space at
  // the side/rear (I, side, open = W2) unseen, then comes into the 100° field of view while still
  // inside it (II, person standing = W6).
  const Metrics side = f.compute(runWith(line({10.5, 0.5}, {0, 1}, 9, 0), line({10, 5}, {0, 0}, 9, kPi / 2)));
  EXPECT_EQ(side.discomfort.physical, 1);
  EXPECT_DOUBLE_EQ(side.discomfort.weighted_physical, 20.0);
  EXPECT_EQ(side.discomfort.unexpected, 1);
  EXPECT_DOUBLE_EQ(side.discomfort.weighted_unexpected, 60.0);
  EXPECT_EQ(side.surprise_events, 1);
}

TEST(Metrics, HeadOnPassOnThePersonsLeftIsCorrect) {
  // Person walks -x along y = 5, so their left is -y; the robot walks +x along y = 4.
  Fixture f;
  const Metrics m = f.compute(runWith(line({2, 4}, {1, 0}, 12, 0), line({18, 5}, {-1, 0}, 12, kPi)));
  EXPECT_EQ(m.passes, 1);
  EXPECT_EQ(m.correct_side_passes, 1);
  EXPECT_NEAR(m.min_lateral_pass_m.value(), 1.0, 1e-9);
  EXPECT_EQ(m.personal_time_s, 0.0);
  EXPECT_DOUBLE_EQ(m.weighted_discomfort, 0.0);
}

TEST(Metrics, HeadOnPassOnThePersonsRightIsUnintuitive) {
  // The mirror image: the robot on y = 6 passes on the person's right, coming from their front,
  // in open space: III front open = W10 = 1.
  Fixture f;
  const Metrics m = f.compute(runWith(line({2, 6}, {1, 0}, 12, 0), line({18, 5}, {-1, 0}, 12, kPi)));
  EXPECT_EQ(m.passes, 1);
  EXPECT_EQ(m.correct_side_passes, 0);
  EXPECT_EQ(m.discomfort.unintuitive, 1);
  EXPECT_DOUBLE_EQ(m.discomfort.weighted_unintuitive, 1.0);
  // Left-hand traffic flips the ideal side.
  f.rules.traffic = TrafficSide::kLeft;
  const Metrics l = f.compute(runWith(line({2, 6}, {1, 0}, 12, 0), line({18, 5}, {-1, 0}, 12, kPi)));
  EXPECT_EQ(l.correct_side_passes, 1);
  EXPECT_DOUBLE_EQ(l.weighted_discomfort, 0.0);
}

TEST(Metrics, OvertakingOnTheRightFromBehindWeighsW8) {
  // Person walks +x at 0.5 m/s on y = 5; the robot at 1 m/s on y = 6 (the person's left is +y:
  // correct) and on y = 4 (their right: wrong, from behind, open: W8 = 3).
  Fixture f;
  const Metrics ok = f.compute(runWith(line({1, 6}, {1, 0}, 14, 0), line({5, 5}, {0.5, 0}, 14, 0)));
  EXPECT_EQ(ok.passes, 1);
  EXPECT_EQ(ok.correct_side_passes, 1);
  const Metrics bad = f.compute(runWith(line({1, 4}, {1, 0}, 14, 0), line({5, 5}, {0.5, 0}, 14, 0)));
  EXPECT_EQ(bad.passes, 1);
  EXPECT_EQ(bad.correct_side_passes, 0);
  EXPECT_DOUBLE_EQ(bad.discomfort.weighted_unintuitive, 3.0);
}

TEST(Metrics, OvertakingOnThePersonsRightIsWrongAndCountsAsAPass) {
  // Same direction (relative heading 0°): an overtaking. On the person's right (y = 4.2, inside
  // the 1.5 m social side) it is a pass, not a crossing, and a III event from behind (W8 = 3).
  Fixture f;
  const Metrics m = f.compute(runWith(line({1, 4.2}, {1, 0}, 14, 0), line({5, 5}, {0.5, 0}, 14, 0)));
  EXPECT_EQ(m.passes, 1);
  EXPECT_EQ(m.crossings, 0);
  EXPECT_EQ(m.correct_side_passes, 0);
  EXPECT_EQ(m.discomfort.unintuitive, 1);
  EXPECT_DOUBLE_EQ(m.discomfort.weighted_unintuitive, 3.0);
}

TEST(Metrics, APersonOvertakingTheRobotWantsTheRobotOnTheirRight) {
  // The person at 1.2 m/s overtakes the robot walking +x at 0.5 m/s. The overtaker passes on the
  // left of the one overtaken, so a robot keeping right (y = 4, the person's right) is correct; a
  // robot on the person's left (y = 6) is wrong, in front before the pass, open: W10 = 1.
  Fixture f;
  const Metrics ok = f.compute(runWith(line({6, 4}, {0.5, 0}, 14, 0), line({1, 5}, {1.2, 0}, 14, 0)));
  EXPECT_EQ(ok.passes, 1);
  EXPECT_EQ(ok.correct_side_passes, 1);
  EXPECT_DOUBLE_EQ(ok.discomfort.weighted_unintuitive, 0.0);
  const Metrics bad = f.compute(runWith(line({6, 6}, {0.5, 0}, 14, 0), line({1, 5}, {1.2, 0}, 14, 0)));
  EXPECT_EQ(bad.passes, 1);
  EXPECT_EQ(bad.correct_side_passes, 0);
  EXPECT_EQ(bad.discomfort.unintuitive, 1);
  EXPECT_DOUBLE_EQ(bad.discomfort.weighted_unintuitive, 1.0);
}

TEST(Metrics, CrossingAFlowIsNeitherAPassNorAWrongSideEvent) {
  // The person walks +x at 1 m/s from (7.5, 5); the robot walks +y at 1 m/s from (11, 0.5):
  // perpendicular headings (90°). At t = 3.5 s the person reaches x = 11 with the robot 1 m to
  // their right at (11, 4), inside the social region: the robot's x in the person's frame changes
  // sign, which used to count as a wrong-side pass from the front (III, W10 = 1).
  Fixture f;
  const SimResult r = runWith(line({11, 0.5}, {0, 1}, 8, 0), line({7.5, 5}, {1, 0}, 8, 0));
  const Metrics m = f.compute(r);
  EXPECT_EQ(m.crossings, 1);
  EXPECT_EQ(m.passes, 0);
  EXPECT_EQ(m.correct_side_passes, 0);
  EXPECT_EQ(m.discomfort.unintuitive, 0);
  EXPECT_DOUBLE_EQ(m.discomfort.weighted_unintuitive, 0.0);
  EXPECT_FALSE(m.min_lateral_pass_m.has_value());  // crossings are no passes: nothing to measure (null)
  // With a 90° pass threshold the same run is a (wrong-side) head-on pass again.
  const Metrics wide = computeMetrics(
      r, MetricsContext{f.map, f.structure, f.rules, 20.0, 0.1, EncounterParams{.pass_within_deg = 90.0}});
  EXPECT_EQ(wide.crossings, 0);
  EXPECT_EQ(wide.passes, 1);
  EXPECT_EQ(wide.correct_side_passes, 0);
  EXPECT_DOUBLE_EQ(wide.discomfort.weighted_unintuitive, 1.0);
}

TEST(Metrics, EncounterThresholdsAreInclusiveAtTheirBoundaries) {
  const EncounterParams p;  // 45° / 45°
  EXPECT_EQ(classifyEncounter(0.0, kPi, p), EncounterKind::kHeadOnPass);
  EXPECT_EQ(classifyEncounter(deg2rad(135.0), 0.0, p), EncounterKind::kHeadOnPass);   // boundary
  EXPECT_EQ(classifyEncounter(deg2rad(-135.0), 0.0, p), EncounterKind::kHeadOnPass);  // both sides
  EXPECT_EQ(classifyEncounter(deg2rad(134.9), 0.0, p), EncounterKind::kCrossing);
  EXPECT_EQ(classifyEncounter(deg2rad(45.0), 0.0, p), EncounterKind::kOvertaking);  // boundary
  EXPECT_EQ(classifyEncounter(deg2rad(-45.0), 0.0, p), EncounterKind::kOvertaking);
  EXPECT_EQ(classifyEncounter(deg2rad(45.1), 0.0, p), EncounterKind::kCrossing);
  EXPECT_EQ(classifyEncounter(deg2rad(90.0), 0.0, p), EncounterKind::kCrossing);
  // Wrap-around: 170° and -170° are 20° apart (same direction).
  EXPECT_EQ(classifyEncounter(deg2rad(170.0), deg2rad(-170.0), p), EncounterKind::kOvertaking);
  EXPECT_EQ(classifyEncounter(deg2rad(100.0), deg2rad(-100.0), p), EncounterKind::kHeadOnPass);  // 160°
  const EncounterParams narrow{.pass_within_deg = 10.0, .overtake_within_deg = 10.0};
  EXPECT_EQ(classifyEncounter(deg2rad(170.0), 0.0, narrow), EncounterKind::kHeadOnPass);
  EXPECT_EQ(classifyEncounter(deg2rad(169.0), 0.0, narrow), EncounterKind::kCrossing);
  EXPECT_EQ(classifyEncounter(deg2rad(10.0), 0.0, narrow), EncounterKind::kOvertaking);
  EXPECT_EQ(classifyEncounter(deg2rad(11.0), 0.0, narrow), EncounterKind::kCrossing);
}

TEST(Metrics, TrajectoriesJustInsideAndOutsideTheThresholds) {
  // The person walks -x at 1 m/s from (14, 5) (their left is -y); the robot heads 136° / 134° away
  // from the person's heading (44° / 46° off opposite) at 1 m/s and is at (10, 4), 1 m on the
  // person's left, when the person reaches x = 10 at t = 4 s.
  Fixture f;
  const auto run = [&](double rel_deg) {
    const double a = kPi - deg2rad(rel_deg);  // robot heading; |a - pi| = rel_deg
    const Vec2 v(std::cos(a), std::sin(a));
    return f.compute(runWith(line(Vec2(10, 4) - 4.0 * v, v, 8, 0), line({14, 5}, {-1, 0}, 8, kPi)));
  };
  const Metrics in = run(136.0);
  EXPECT_EQ(in.passes, 1);
  EXPECT_EQ(in.crossings, 0);
  EXPECT_EQ(in.correct_side_passes, 1);
  const Metrics out = run(134.0);
  EXPECT_EQ(out.passes, 0);
  EXPECT_EQ(out.crossings, 1);
  EXPECT_EQ(out.discomfort.unintuitive, 0);
}

TEST(Metrics, CollisionsAreAttributedToWhoClosedTheGap) {
  Fixture f;
  // The robot drives into a standing person: robot-caused.
  const Metrics drive = f.compute(runWith(line({2, 5}, {1, 0}, 10, 0), line({10, 5}, {0, 0}, 10, 0)));
  EXPECT_GE(drive.collisions, 1);
  EXPECT_EQ(drive.collisions_robot_caused, drive.collisions);
  // A person walks into the standing robot: person-caused.
  const Metrics walk = f.compute(runWith(line({10, 5}, {0, 0}, 10, 0), line({2, 5}, {1, 0}, 10, 0)));
  EXPECT_GE(walk.collisions, 1);
  EXPECT_EQ(walk.collisions_person_caused, walk.collisions);
  EXPECT_EQ(walk.collisions_robot_caused, 0);
}

TEST(Metrics, APersonAppearingOnTopOfTheRobotIsNeitherACollisionNorAnEntry) {
  // A replayed track starts at t = 3 s right where the robot stands (the edge of the recorded
  // area) and walks off: counted apart, not as a collision, and the robot never entered their
  // space. A second person appears 3 m away and then walks into the robot: a real collision.
  Fixture f;
  SimResult r = runWith(line({10, 5}, {0, 0}, 10, 0), line({10.2, 5}, {1, 0}, 10, 0));
  for (std::size_t k = 0; k < 30; ++k) r.people[0][k].active = false;
  for (std::size_t k = 30; k < r.people[0].size(); ++k) r.people[0][k].p_M = Vec2(10.2 + 0.1 * (k - 30.0), 5.0);
  const Metrics m = f.compute(r);
  EXPECT_EQ(m.collisions, 0);
  EXPECT_EQ(m.collisions_at_appearance, 1);
  EXPECT_EQ(m.discomfort.physical, 0);
  r.person_ids.push_back(2);
  r.person_radii.push_back(0.25);
  r.people.push_back(line({10, 8}, {0, -1}, 10, -kPi / 2));
  for (std::size_t k = 0; k < 10; ++k) r.people[1][k].active = false;
  const Metrics both = f.compute(r);
  EXPECT_EQ(both.collisions, 1);
  EXPECT_EQ(both.collisions_person_caused, 1);
  EXPECT_EQ(both.collisions_at_appearance, 1);
  EXPECT_GE(both.discomfort.physical, 1);
}

TEST(Metrics, PathRatioAndPlanTimes) {
  Fixture f;
  SimResult r = runWith(line({1, 1}, {1, 0}, 10, 0), line({15, 9}, {0, 0}, 10, 0));
  r.plan_ms = {1.0, 2.0, 3.0, 4.0, 10.0};
  const Metrics m = f.compute(r);
  EXPECT_NEAR(m.path_length_m, 10.0, 1e-9);
  EXPECT_NEAR(m.path_ratio.value(), 0.5, 1e-9);  // shortest given as 20 m
  EXPECT_DOUBLE_EQ(m.plan_ms_mean, 4.0);
  EXPECT_DOUBLE_EQ(m.plan_ms_max, 10.0);
  EXPECT_NEAR(m.plan_ms_p95, 4.0 + 0.8 * 6.0, 1e-12);  // linear interpolation between 4 and 10
  EXPECT_NEAR(m.mean_jerk_mps3, 0.0, 1e-6);
}

// SocNavBench counts a run that collided as failed: `success` needs the goal and no contact of
// any kind (appearance contacts included); `reached` keeps the goal alone.
TEST(Metrics, SuccessNeedsTheGoalAndNoContactReachedOnlyTheGoal) {
  Fixture f;
  // The robot drives through a standing person at (10, 1): a robot-caused contact.
  SimResult hit = runWith(line({1, 1}, {1, 0}, 18, 0), line({10, 1}, {0, 0}, 18, 0));
  const Metrics m = f.compute(hit);
  EXPECT_TRUE(m.reached);
  EXPECT_GE(m.collisions, 1);
  EXPECT_FALSE(m.success);
  // The same run 2 m beside the person: no contact, a success.
  const Metrics clear = f.compute(runWith(line({1, 3}, {1, 0}, 18, 0), line({10, 1}, {0, 0}, 18, 0)));
  EXPECT_TRUE(clear.reached);
  EXPECT_EQ(clear.collisions, 0);
  EXPECT_TRUE(clear.success);
  // Not reached: no success either way.
  SimResult late = runWith(line({1, 3}, {1, 0}, 18, 0), line({10, 1}, {0, 0}, 18, 0));
  late.success = false;
  EXPECT_FALSE(f.compute(late).success);
  EXPECT_FALSE(f.compute(late).reached);
}

// A contact that began at a person's appearance is shown (collisions_at_appearance) and fails
// success, though it is not in `collisions`.
TEST(Metrics, AppearanceContactsAreShownAndFailSuccess) {
  Fixture f;
  std::vector<TrajectorySample> person = line({5.0, 1.0}, {0, 0}, 10, 0);
  for (std::size_t k = 0; k < person.size(); ++k) person[k].active = k >= 40;  // appears at t = 4 s, on the robot
  const Metrics m = f.compute(runWith(line({1, 1}, {1, 0}, 10, 0), person));
  EXPECT_EQ(m.collisions, 0);
  EXPECT_EQ(m.collisions_at_appearance, 1);
  EXPECT_FALSE(m.success);
  bool listed = false;
  for (const auto& [name, v] : metricFields(m)) {
    if (name == "collisions_at_appearance") listed = v.kind == MetricValue::Kind::kCount && v.value == 1.0;
  }
  EXPECT_TRUE(listed);
}

// Nothing happened, nothing measured: no people, no passes, no narrow crossing, no side
// decision give nulls, not 0 (or 1.0 for the right-half share, or infinity).
TEST(Metrics, NothingHappenedIsNullNotZero) {
  Fixture f;
  SimResult r = runWith(line({1, 5}, {1, 0}, 10, 0), {});
  r.person_ids.clear();
  r.person_radii.clear();
  r.people.clear();
  const Metrics m = f.compute(r);
  EXPECT_FALSE(m.min_person_distance_m.has_value());
  EXPECT_FALSE(m.mean_person_distance_m.has_value());
  EXPECT_FALSE(m.min_lateral_pass_m.has_value());
  EXPECT_FALSE(m.mean_lateral_pass_m.has_value());
  EXPECT_FALSE(m.right_half_share.has_value());
  EXPECT_FALSE(m.signalling_distance_m.has_value());
  EXPECT_EQ(m.narrow_crossings, 0);
  for (const auto& [name, v] : metricFields(m)) {
    if (name == "right_half_share" || name == "min_lateral_pass_m" || name == "signalling_distance_m" ||
        name == "min_person_distance_m")
      EXPECT_EQ(v.kind, MetricValue::Kind::kNull) << name;
  }
  EXPECT_DOUBLE_EQ(m.public_share, 1.0);  // nobody near: all the time in public space
}

/// A corridor 2.0 m wide along x (walls y < 1 and y > 3), inside the 20 m x 10 m box.
OccupancyGrid corridor() {
  OccupancyGrid g = walledArea(20.0, 10.0);
  g.fillRect({4.0, 0.0}, {16.0, 0.99}, CellState::kOccupied);  // free y in [1.0, 3.0): centre line y = 2
  g.fillRect({4.0, 3.0}, {16.0, 10.0}, CellState::kOccupied);
  return g;
}

// The right-half share counts crossings strictly right of a narrow passage's centre line: a
// path on the centre line scores 0 in both directions (it scored 1.00 one way, 0.45 the other);
// a path 0.4 m right of it scores 1 both ways, 0.4 m left 0.
TEST(Metrics, RightHalfShareIsStrictlyRightOfTheCentreLine) {
  const OccupancyGrid g = corridor();
  const Structure st = buildStructure(g);
  const RuleSet rules;
  auto share = [&](double y, double dir) {
    const Vec2 a = dir > 0 ? Vec2(2.0, y) : Vec2(18.0, y);
    SimResult r = runWith(line(a, {dir, 0}, 16, dir > 0 ? 0 : kPi), {});
    r.person_ids.clear();
    r.person_radii.clear();
    r.people.clear();
    const Metrics m = computeMetrics(r, MetricsContext{g, st, rules, 16.0, 0.1});
    EXPECT_GT(m.narrow_crossings, 3) << y << " " << dir;
    return m.right_half_share.value_or(-1.0);
  };
  // Travelling +x the right-hand half is the lower one (y < 2), travelling -x the upper one.
  EXPECT_DOUBLE_EQ(share(2.0, +1), 0.0);
  EXPECT_DOUBLE_EQ(share(2.0, -1), 0.0);
  EXPECT_DOUBLE_EQ(share(1.6, +1), 1.0);
  EXPECT_DOUBLE_EQ(share(2.4, -1), 1.0);
  EXPECT_DOUBLE_EQ(share(2.4, +1), 0.0);
}

// Time not moving, speed and acceleration statistics, zone shares, social work — each against a
// hand computation.
TEST(Metrics, MotionStatisticsZoneSharesAndSocialWork) {
  Fixture f;
  // 5 s at 1 m/s along y = 1, then 3 s standing (the samples repeat the last position).
  std::vector<TrajectorySample> robot = line({1, 1}, {1, 0}, 5, 0);
  for (int k = 1; k <= 30; ++k) robot.push_back({5.0 + 0.1 * k, {6, 1}, {0, 0}, 0.0, true});
  const SimResult r = runWith(robot, line({15, 9}, {0, 0}, 8, 0));  // a person far away
  const Metrics m = f.compute(r);
  EXPECT_NEAR(m.time_not_moving_s, 3.0, 1e-6);
  EXPECT_NEAR(m.max_speed_mps, 1.0, 1e-6);
  EXPECT_NEAR(m.mean_speed_mps, 5.0 / 8.0, 1e-6);  // 5 m in 8 s
  EXPECT_NEAR(m.max_accel_mps2, 10.0, 1e-6);       // 1 m/s lost in one 0.1 s step
  EXPECT_DOUBLE_EQ(m.public_share, 1.0);
  EXPECT_NEAR(m.social_work, 0.0, 1e-12);  // 9+ m away: beyond the 5 m range of the force
  // Standing 1 m in front of a person for 2 s: 2 s of the robot term A exp((r_p + r_r - d) / B).
  const SimResult near =
      runWith(line({10, 6}, {0, 0}, 2, 0), line({10, 5}, {0, 0}, 2, kPi / 2));  // the person faces +y
  const Metrics n = f.compute(near);
  const SocialForceParams sf;
  const double per_s = sf.robot_strength * std::exp((0.25 + 0.3 - 1.0) / sf.robot_range_m);
  EXPECT_NEAR(n.social_work, 21 * 0.1 * per_s, 1e-9);  // 21 samples of 0.1 s
  EXPECT_DOUBLE_EQ(n.personal_share, 1.0);             // 1 m in front: personal (front 1.2 m), not intimate
}

}  // namespace
}  // namespace manava::navigation
