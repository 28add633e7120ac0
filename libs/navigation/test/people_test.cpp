// People: group detection (proximity + agreeing speed and heading), tracks, determinism of runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "manava/navigation/scenarios.h"

namespace manava::navigation {
namespace {

PersonState person(int id, Vec2 p, Vec2 v) {
  PersonState h;
  h.id = id;
  h.p_M = p;
  h.v_M = v;
  return h;
}

TEST(Groups, ThreeCloseWalkersAgreeingFormOneGroupOthersStayOut) {
  const RuleSet R;
  const std::vector<PersonState> people{person(1, {0, 0}, {1, 0}),       person(2, {0.8, 0}, {1, 0.1}),
                                        person(3, {0.4, 0.7}, {1.1, 0}),  // the group
                                        person(4, {0.4, -0.8}, {-1, 0}),  // close but walking the other way
                                        person(5, {1.2, 0.8}, {1.6, 0}),  // close, same heading, 0.6 m/s faster
                                        person(6, {10, 10}, {1, 0})};     // far away
  const auto groups = extractGroups(people, R.groups, R.proximity);
  ASSERT_EQ(groups.size(), 1u);
  std::vector<int> members = groups[0].members;
  std::sort(members.begin(), members.end());
  EXPECT_EQ(members, (std::vector<int>{0, 1, 2}));
  EXPECT_NEAR(groups[0].heading_rad, 0.0, 0.1);
  EXPECT_NEAR(groups[0].centre_M.x(), 0.4, 1e-9);
  // Enlarged regions cover the members: at least the single-person size on every side.
  EXPECT_GE(groups[0].personal.left_m, R.proximity.personal.left_m);
  EXPECT_GE(groups[0].personal.right_m, R.proximity.personal.right_m);
  EXPECT_GE(groups[0].social.front_m, R.proximity.social.front_m);
}

TEST(Groups, ChainLinksTransitivelyAndStandingPeopleGroupByProximity) {
  const RuleSet R;
  // A chain 1.0 m apart: each within link distance of the next, the ends 3 m apart.
  std::vector<PersonState> chain;
  for (int i = 0; i < 4; ++i) chain.push_back(person(i, {1.0 * i, 0}, {0.8, 0}));
  const auto g = extractGroups(chain, R.groups, R.proximity);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].members.size(), 4u);
  // Two people 2 m apart are not a group; one alone never is.
  EXPECT_TRUE(extractGroups({person(1, {0, 0}, {1, 0}), person(2, {2, 0}, {1, 0})}, R.groups, R.proximity).empty());
  EXPECT_TRUE(extractGroups({person(1, {0, 0}, {1, 0})}, R.groups, R.proximity).empty());
}

TEST(Tracks, CsvPlacedOnAMapWithRotationAndTimeOffset) {
  const auto dir = std::filesystem::temp_directory_path() / "manava_people_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "t.csv") << "frame,time_s,ped_id,x_m,y_m\n1,0.0,7,0,0\n11,0.4,7,0.4,0\n21,0.8,7,0.8,0\n";
  const auto tracks = loadTracksCsv(dir / "t.csv");
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_EQ(tracks[0].id, 7);
  const auto placed = placeTracks(tracks, {.offset_M = {5, 5}, .rotation_rad = kPi / 2, .time_offset_s = 0.4});
  EXPECT_NEAR((placed[0].positionAt(0.0) - Vec2(5, 5.4)).norm(), 0.0, 1e-9);  // t = 0.4 s of the recording
  EXPECT_NEAR((placed[0].velocityAt(0.1) - Vec2(0, 1)).norm(), 0.0, 1e-9);
  std::ofstream(dir / "bad.csv") << "frame,time_s,ped_id,x_m,y_m\n1,0.0,7,zero,0\n";
  EXPECT_THROW(loadTracksCsv(dir / "bad.csv"), InputError);
  std::filesystem::remove_all(dir);
}

/// A corridor with a social-force walker (seeded noise) and a scripted one.
Scenario noisyScenario() {
  Scenario s = *scriptedScenario("corridor_head_on");
  PersonSpec sf;
  sf.kind = PersonSpec::Kind::kSocialForce;
  sf.initial.id = 9;
  sf.initial.p_M = {14.0, 1.0};
  sf.waypoints_M = {{2.0, 1.0}};
  sf.speed_mps = 0.8;
  s.people.push_back(sf);
  return s;
}

TEST(Determinism, SameSeedSameRunDifferentSeedDifferentNoise) {
  const RuleSet R;
  const Scenario s = noisyScenario();
  const ScenarioRun a = runScenario(s, PlannerKind::kSocial, R, 3);
  const ScenarioRun b = runScenario(s, PlannerKind::kSocial, R, 3);
  ASSERT_EQ(a.sim.robot.size(), b.sim.robot.size());
  for (std::size_t k = 0; k < a.sim.robot.size(); ++k) ASSERT_EQ(a.sim.robot[k].p_M, b.sim.robot[k].p_M) << k;
  ASSERT_EQ(a.sim.people.size(), b.sim.people.size());
  for (std::size_t i = 0; i < a.sim.people.size(); ++i) {
    for (std::size_t k = 0; k < a.sim.people[i].size(); ++k) ASSERT_EQ(a.sim.people[i][k].p_M, b.sim.people[i][k].p_M);
  }
  ASSERT_EQ(a.sim.events.size(), b.sim.events.size());
  for (std::size_t e = 0; e < a.sim.events.size(); ++e) EXPECT_EQ(a.sim.events[e].type, b.sim.events[e].type);
  EXPECT_EQ(a.metrics.weighted_discomfort, b.metrics.weighted_discomfort);
  // The seed drives the social-force noise: another seed moves that walker differently.
  const ScenarioRun c = runScenario(s, PlannerKind::kSocial, R, 4);
  bool differs = false;
  const auto& pa = a.sim.people.back();
  const auto& pc = c.sim.people.back();
  for (std::size_t k = 0; k < std::min(pa.size(), pc.size()); ++k) differs = differs || pa[k].p_M != pc[k].p_M;
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace manava::navigation
