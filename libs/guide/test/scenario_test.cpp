// The guide on the bundled synthetic hall with each scripted behaviour of the guided person:
// state sequences and the robot's response (issue 5 "Must show"), the baselines, determinism,
// and a run on a real map when ../shared/data is present.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "manava/core/file_io.h"
#include "manava/guide/guide_run.h"

namespace manava::guide {
namespace {

const GuideParams& params() {
  static const GuideParams p = defaultGuideParams();
  return p;
}
const navigation::RuleSet& rules() {
  static const navigation::RuleSet r = navigation::defaultRuleSet();
  return r;
}

GuideRun run(const std::string& person, std::uint64_t seed = 1, bool stochastic = false,
             ControllerKind kind = ControllerKind::kGuide) {
  GuideScenario s = syntheticHallScenario(person);
  s.stochastic = stochastic;
  return runGuide(s, kind, seed, params(), rules());
}

std::vector<GuideState> sequence(const GuideRun& r) {
  std::vector<GuideState> out;
  for (const auto& s : r.states) out.push_back(s.state);
  return out;
}

bool has(const GuideRun& r, GuideState s) {
  const auto seq = sequence(r);
  return std::find(seq.begin(), seq.end(), s) != seq.end();
}

/// Whether `want` occurs in order (not necessarily adjacent) in the run's state sequence.
bool inOrder(const GuideRun& r, const std::vector<GuideState>& want) {
  std::size_t i = 0;
  for (GuideState s : sequence(r)) {
    if (i < want.size() && s == want[i]) ++i;
  }
  return i == want.size();
}

std::string describe(const GuideRun& r) {
  std::string s;
  for (const auto& c : r.states) s += std::string(toString(c.state)) + "@" + std::to_string(c.t_s).substr(0, 5) + " ";
  return s;
}

class Tolerated : public ::testing::TestWithParam<std::string> {};

TEST_P(Tolerated, NoDeviationAndTheGoalIsReachedWithThePerson) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const GuideRun r = run(GetParam(), seed, seed != 1);
    SCOPED_TRACE(GetParam() + " seed " + std::to_string(seed) + ": " + describe(r));
    EXPECT_EQ(r.metrics.deviations, 0);
    EXPECT_FALSE(has(r, GuideState::kDeviate));
    EXPECT_FALSE(has(r, GuideState::kSearch));
    EXPECT_FALSE(has(r, GuideState::kBreak));
    EXPECT_TRUE(r.metrics.goal_reached);
    // The robot stayed on its route: never farther than 1 m from the first plan.
    double off = 0.0;
    for (const auto& s : r.sim.robot) {
      double best = 1e18;
      for (const Vec2& q : r.route_M) best = std::min(best, (q - s.p_M).norm());
      off = std::max(off, best);
    }
    EXPECT_LT(off, 1.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Guide, Tolerated,
                         ::testing::Values("follow", "accompany", "side_switch", "follow_to_accompany", "speed_change",
                                           "stop", "rejoin_behind", "lag"));

TEST(Guide, LaggingPersonSlowsThenWaitsThenResumes) {
  const GuideRun r = run("lag");
  SCOPED_TRACE(describe(r));
  EXPECT_TRUE(inOrder(r, {GuideState::kGuide, GuideState::kSlow, GuideState::kWait, GuideState::kGuide}));
  // While waiting the robot stands still.
  const auto w =
      std::find_if(r.states.begin(), r.states.end(), [](const auto& s) { return s.state == GuideState::kWait; });
  ASSERT_NE(w, r.states.end());
  const double t_wait = w->t_s;
  const double t_resume = std::next(w)->t_s;
  for (const auto& s : r.sim.robot) {
    if (s.t_s > t_wait + 1.0 && s.t_s < t_resume) EXPECT_LT(s.v_M.norm(), 0.05) << s.t_s;
  }
  // Slowing was proportional: some samples between 10 % and 90 % of the nominal speed.
  int partial = 0;
  for (const auto& s : r.sim.robot) partial += s.v_M.norm() > 0.07 && s.v_M.norm() < 0.63;
  EXPECT_GT(partial, 5);
  EXPECT_TRUE(r.metrics.goal_reached);
}

TEST(Guide, StopOfSomeSecondsIsAPauseNotALeave) {
  const GuideRun r = run("stop");
  SCOPED_TRACE(describe(r));
  EXPECT_TRUE(inOrder(r, {GuideState::kWait, GuideState::kGuide}));
  EXPECT_EQ(r.metrics.deviations, 0);
  EXPECT_TRUE(r.metrics.goal_reached);
}

TEST(Guide, LeaveTakingDeviatesOnTheIntermediateGoalSideAndEndsHeadingToIt) {
  const GuideRun r = run("leave");
  SCOPED_TRACE(describe(r));
  EXPECT_TRUE(inOrder(r, {GuideState::kWait, GuideState::kDeviate, GuideState::kGuide}));
  ASSERT_FALSE(r.deviation_records.empty());
  const DeviationRecord& d = r.deviation_records.front();
  EXPECT_GT(d.t_s, r.person_phases.at(1).t_s);  // decided after the person started leaving
  // The deviation points on the accompanying side are on the side of P_IG (in the meeting frame).
  const auto lateral = [&](const Vec2& q) {
    const Vec2 rel = q - d.meet.p_M;
    return -std::sin(d.meet.heading_rad) * rel.x() + std::cos(d.meet.heading_rad) * rel.y();
  };
  for (std::size_t i = 0; i < d.plan.names.size(); ++i) {
    if (d.plan.names[i] == "P1" || d.plan.names[i] == "P2" || d.plan.names[i] == "P3") {
      EXPECT_GT(lateral(d.plan.points_M[i]) * d.plan.goal_side, 0.0) << d.plan.names[i];
    }
  }
  // Final heading of the deviation path points toward P_IG (within 30°).
  ASSERT_GE(d.path_M.size(), 2u);
  const Vec2 to_ig = (d.intermediate_goal_M - d.path_M.back()).normalized();
  EXPECT_GT(d.final_heading.dot(to_ig), std::cos(deg2rad(30.0)));
  // The deviation path starts along the robot's velocity (clamped spline).
  const Vec2 start_dir = (d.path_M[3] - d.path_M[0]).normalized();
  std::size_t k = 0;
  while (k + 1 < r.sim.robot.size() && r.sim.robot[k].t_s < d.t_s) ++k;
  const double th = r.sim.robot[k].heading_rad;
  EXPECT_GT(start_dir.dot(Vec2(std::cos(th), std::sin(th))), std::cos(deg2rad(30.0)));
  EXPECT_EQ(r.metrics.unnecessary_deviations, 0);
  EXPECT_EQ(r.metrics.reengaged, 1);
  EXPECT_TRUE(r.metrics.goal_reached);
}

TEST(Guide, DisappearingPersonIsSearchedWhereLastSeenThenReengaged) {
  const GuideRun r = run("disappear");
  SCOPED_TRACE(describe(r));
  ASSERT_TRUE(inOrder(r, {GuideState::kSearch, GuideState::kGuide}));
  ASSERT_FALSE(r.searches.empty());
  // The search drives to where the person was last visible.
  const double t_search = r.searches.front().first;
  Vec2 last_seen = Vec2::Zero();
  for (const auto& b : r.belief) {
    if (b.t_s < t_search && b.visible) {
      const auto k = static_cast<std::size_t>(std::lround(b.t_s / 0.1));
      last_seen = r.sim.people[0][std::min(k, r.sim.people[0].size() - 1)].p_M;
    }
  }
  EXPECT_LT((r.searches.front().second - last_seen).norm(), 0.3);
  // The robot moved toward that place during the search.
  std::size_t k0 = 0;
  while (k0 + 1 < r.sim.robot.size() && r.sim.robot[k0].t_s < t_search) ++k0;
  double closest = 1e18;
  for (std::size_t k = k0; k < r.sim.robot.size() && r.sim.robot[k].t_s < t_search + 8.0; ++k) {
    closest = std::min(closest, (r.sim.robot[k].p_M - r.searches.front().second).norm());
  }
  EXPECT_LT(closest, (r.sim.robot[k0].p_M - r.searches.front().second).norm() - 0.5);
  EXPECT_EQ(r.metrics.reengaged, 1);
  EXPECT_TRUE(r.metrics.goal_reached);
}

TEST(Guide, LeavingForGoodEndsTheTourAfterTheTimeout) {
  const GuideRun r = run("leave_for_good");
  SCOPED_TRACE(describe(r));
  ASSERT_FALSE(r.states.empty());
  EXPECT_EQ(r.states.back().state, GuideState::kBreak);
  EXPECT_FALSE(r.metrics.goal_reached);
  EXPECT_TRUE(r.metrics.broke_off);
  // Not before the shortest break timeout of the table after guiding stopped.
  double min_hold = 1e18;
  for (const auto& t : params().transitions) {
    if (t.to == GuideState::kBreak) min_hold = std::min(min_hold, t.hold_s);
  }
  double last_guiding = 0.0;
  for (const auto& s : r.states) {
    if (s.state == GuideState::kGuide || s.state == GuideState::kSlow) last_guiding = s.t_s;
  }
  const auto first_off = std::find_if(r.states.begin(), r.states.end(), [&](const auto& s) {
    return s.t_s > last_guiding && s.state != GuideState::kGuide && s.state != GuideState::kSlow;
  });
  ASSERT_NE(first_off, r.states.end());
  EXPECT_GE(r.states.back().t_s - first_off->t_s, min_hold - 1e-6);
  // The robot stopped: the run ends at the break.
  EXPECT_NEAR(r.sim.time_s, r.states.back().t_s, 0.11);
}

// Regression: the last seen place lies in the door of the hall (wall at y = 9 m, door x 14-15.5 m).
// The robot used to dither ~1.5 m short of it (the follower steered back to the first vertex of
// the long string-pulled search segment), so the tour ended by the 45 s timeout instead.
TEST(Guide, LeavingForGoodThroughTheDoorReachesTheLastSeenPlaceAndBreaksOnTheSearchTimeout) {
  const GuideRun r = run("leave_for_good");
  SCOPED_TRACE(describe(r));
  ASSERT_FALSE(r.searches.empty());
  const double t_search = r.searches.front().first;
  const Vec2 last_seen = r.searches.front().second;
  EXPECT_GT(last_seen.y(), 9.0);  // the scenario still exercises the doorway
  EXPECT_GT(last_seen.x(), 14.0);
  EXPECT_LT(last_seen.x(), 15.5);
  double closest = 1e18;
  for (const auto& s : r.sim.robot) {
    if (s.t_s >= t_search) closest = std::min(closest, (s.p_M - last_seen).norm());
  }
  EXPECT_LT(closest, params().last_seen_radius_m);
  ASSERT_FALSE(r.states.empty());
  const StateChange& last = r.states.back();
  EXPECT_EQ(last.state, GuideState::kBreak);
  const auto by_search = std::find_if(params().transitions.begin(), params().transitions.end(), [](const auto& t) {
    return t.from == GuideState::kSearch && t.to == GuideState::kBreak && t.trigger == Trigger::kAtLastSeen;
  });
  ASSERT_NE(by_search, params().transitions.end());
  EXPECT_EQ(last.reason, by_search->reason);
  // Well before the 45 s no-guiding timeout: search entry + travel + the 8 s hold.
  EXPECT_LT(last.t_s - t_search, 20.0);
  EXPECT_GE(last.t_s - t_search, by_search->hold_s - 1e-6);
}

// Regression (docs/guide.md §7): stochastic `disappear`, seed 10. After the search the robot waits in
// the hall's door with the person held up by the door jamb about 0.7 m beside-behind it. The
// standing person used to keep its stale walking heading (away from the robot), so the belief never
// re-entered the resume region and the run ended by the 45 s break timeout; a person standing with
// a waiting guide now faces it, the robot resumes and the tour ends at the goal with the person.
TEST(Guide, StandingPersonBesideTheRobotInTheDoorFacesItAndTheTourResumes) {
  const GuideRun r = run("disappear", 10, true);
  SCOPED_TRACE(describe(r));
  ASSERT_TRUE(inOrder(r, {GuideState::kSearch, GuideState::kWait, GuideState::kGuide}));
  EXPECT_FALSE(has(r, GuideState::kBreak));
  EXPECT_FALSE(r.metrics.broke_off);
  EXPECT_TRUE(r.metrics.robot_at_goal);
  EXPECT_TRUE(r.metrics.goal_reached);
  // No wait lasts anywhere near the 45 s timeout.
  for (std::size_t i = 0; i + 1 < r.states.size(); ++i) {
    if (r.states[i].state == GuideState::kWait) EXPECT_LT(r.states[i + 1].t_s - r.states[i].t_s, 10.0);
  }
}

// The guided person's comfort is measured (issue 16 #9): contact episodes and time in their
// personal space, checked against a recount on the recorded trajectories.
TEST(Guide, GuidedPersonContactsAndPersonalSpaceTimeAreMeasured) {
  for (ControllerKind kind : {ControllerKind::kGuide, ControllerKind::kFollowPerson}) {
    const GuideRun r = run("lag", 1, false, kind);
    ASSERT_FALSE(r.sim.people.empty());
    const auto& R = r.sim.robot;
    const auto& H = r.sim.people[0];
    int contacts = 0;
    bool was = false;
    double closest = 1e9;
    for (std::size_t k = 0; k < std::min(R.size(), H.size()); ++k) {
      const double d = (H[k].p_M - R[k].p_M).norm();
      const bool now = H[k].active && d < rules().robot.radius_m + r.sim.person_radii[0];
      contacts += now && !was;
      was = now;
      if (H[k].active) closest = std::min(closest, d);
    }
    EXPECT_EQ(r.metrics.person_contacts, contacts) << toString(kind);
    EXPECT_GE(r.metrics.person_personal_time_s, 0.0);
    // Someone walking behind a guide 1 m or closer is in its personal space at times; never more
    // than the whole run.
    EXPECT_LE(r.metrics.person_personal_time_s, r.metrics.total_time_s + 1e-9);
    if (closest > 1.3) {
      EXPECT_EQ(r.metrics.person_personal_time_s, 0.0);
    }
  }
  EXPECT_EQ(run("lag").metrics.person_contacts, 0) << "the guide never touches the person it guides";
}

TEST(Guide, DeterministicForASeed) {
  const GuideRun a = run("random", 5, true);
  const GuideRun b = run("random", 5, true);
  EXPECT_EQ(guideRunJson(a, false), guideRunJson(b, false));
}

TEST(Baselines, FollowThePersonChasesWhereTheGuideTolerates) {
  const GuideRun chaser = run("stop", 1, false, ControllerKind::kFollowPerson);
  const GuideRun guide = run("stop", 1, false, ControllerKind::kGuide);
  EXPECT_GT(chaser.metrics.deviations, 0);
  EXPECT_GT(chaser.metrics.unnecessary_deviations, 0);
  EXPECT_EQ(guide.metrics.unnecessary_deviations, 0);
}

TEST(Baselines, WaitAndMoveStopsWhenThePersonIsNotRightBehind) {
  const GuideRun r = run("leave", 1, false, ControllerKind::kWaitAndMove);
  EXPECT_GT(r.metrics.waits, 0);
  EXPECT_EQ(r.metrics.deviations, 0);
}

TEST(GuideInput, BadBehaviourAndPointsAreInputErrors) {
  EXPECT_THROW(run("dance"), InputError);
  GuideScenario s = syntheticHallScenario("follow");
  s.from_M = Vec2(20.0, 4.5);  // inside the pillar
  EXPECT_THROW(runGuide(s, ControllerKind::kGuide, 1, params(), rules()), InputError);
  s = syntheticHallScenario("/nonexistent/track.csv");
  EXPECT_THROW(runGuide(s, ControllerKind::kGuide, 1, params(), rules()), InputError);
}

TEST(GuideInput, RecordedTrackIsReplayedWithoutGroundTruth) {
  const auto dir = std::filesystem::temp_directory_path() / "manava_guide_test";
  std::filesystem::create_directories(dir);
  const auto csv = dir / "walker.csv";
  // A walker at 0.6 m/s along the hall, around the pillar, behind the robot's start.
  const std::vector<Vec2> way{{1.7, 4.5}, {18.5, 4.5}, {20.0, 6.2}, {21.5, 4.5}, {26.5, 4.5}};
  std::string text = "frame,time_s,ped_id,x_m,y_m\n";
  for (int k = 0; k <= 150; ++k) {
    const double t = 0.4 * k;
    double left = 0.6 * t;
    Vec2 p = way.back();
    for (std::size_t i = 1; i < way.size(); ++i) {
      const double l = (way[i] - way[i - 1]).norm();
      if (left <= l) {
        p = way[i - 1] + (way[i] - way[i - 1]) * (left / l);
        break;
      }
      left -= l;
    }
    text += std::to_string(k) + "," + std::to_string(t) + ",7," + std::to_string(p.x()) + "," + std::to_string(p.y()) +
            "\n";
  }

  writeFileAtomic(csv, text);
  const GuideRun r = run(csv.string());
  SCOPED_TRACE(describe(r));
  EXPECT_EQ(r.metrics.unnecessary_deviations, -1);  // no ground truth for a recorded person
  ASSERT_FALSE(r.sim.people.empty());
  // The replayed walker does not react to the robot; it is followed from start to end.
  EXPECT_NEAR(r.sim.people[0][100].p_M.x(), 1.7 + 0.6 * 10.0, 0.05);
  EXPECT_NEAR(r.sim.people[0].front().p_M.x(), 1.7, 1e-6);
  writeFileAtomic(dir / "bad.csv", "frame,time_s,ped_id,x_m\n1,0,1,2\n");
  EXPECT_THROW(run((dir / "bad.csv").string()), InputError);
}

TEST(RealMap, GuideOnTheLaasMap) {
  const auto shared = sharedDataDir();
  if (shared.empty()) GTEST_SKIP() << "../shared/data is absent: no real map to guide on";
  auto sc = realMapScenario(shared, "follow");
  if (!sc) GTEST_SKIP() << "../shared/data/maps/laas is absent";
  const GuideRun follow = runGuide(*sc, ControllerKind::kGuide, 1, params(), rules());
  SCOPED_TRACE(describe(follow));
  EXPECT_TRUE(follow.metrics.goal_reached);
  EXPECT_EQ(follow.metrics.deviations, 0);
  sc->person = "disappear";
  const GuideRun leave = runGuide(*sc, ControllerKind::kGuide, 1, params(), rules());
  SCOPED_TRACE(describe(leave));
  EXPECT_TRUE(has(leave, GuideState::kDeviate) || has(leave, GuideState::kSearch));
  EXPECT_EQ(leave.metrics.unnecessary_deviations, 0);
}

}  // namespace
}  // namespace manava::guide
