// People on building maps and people who react: tracks clipped to free space (segments kept,
// not whole tracks dropped), replayed people who yield to the robot and the measured effect of
// the robot on them, the room-to-room crowd.
#include "manava/navigation/reactive_people.h"

#include <gtest/gtest.h>

#include <cmath>

#include "manava/navigation/scenarios.h"

namespace manava::navigation {
namespace {

Track straight(int id, const Vec2& a, const Vec2& b, double speed, double t0 = 0.0) {
  Track t;
  t.id = id;
  const double len = (b - a).norm();
  const int n = static_cast<int>(std::ceil(len / (0.4 * speed)));
  for (int i = 0; i <= n; ++i) {
    t.t_s.push_back(t0 + 0.4 * i);
    t.p.push_back(a + (b - a) * (static_cast<double>(i) / n));
  }
  return t;
}

// A track through a wall used to be dropped whole (197-204 of zara02's 204 tracks on the
// building maps); now its free parts before and after the wall are kept as two tracks.
TEST(ClipTracks, AWallCutsATrackIntoItsFreeSegments) {
  OccupancyGrid g = walledArea(20.0, 10.0);
  g.fillRect({9.9, 0.0}, {10.1, 10.0}, CellState::kOccupied);  // a wall across the track
  const Track t = straight(7, {2.0, 5.0}, {18.0, 5.0}, 1.0);
  ClipStats st;
  const std::vector<Track> out = clipTracksToFree({t}, g, 5, &st);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(st.tracks_dropped, 0);
  EXPECT_EQ(out[0].id, 700);
  EXPECT_EQ(out[1].id, 701);
  for (const Track& s : out) {
    for (std::size_t i = 0; i < s.p.size(); ++i) {
      EXPECT_FALSE(g.blocked(g.cellAt(s.p[i])));
      if (i > 0) EXPECT_LT((s.p[i] - s.p[i - 1]).norm(), 0.5);  // no jump across the wall inside a segment
    }
  }
  EXPECT_LT(out[0].p.back().x(), 9.9);
  EXPECT_GT(out[1].p.front().x(), 10.1);
  EXPECT_EQ(st.samples_kept, static_cast<int>(out[0].p.size() + out[1].p.size()));
  EXPECT_GT(st.samples_kept, st.samples_in - 3);  // only the samples near the wall are lost
  // A track wholly off the map is dropped (and counted).
  const std::vector<Track> none = clipTracksToFree({straight(8, {30, 5}, {40, 5}, 1.0)}, g, 5, &st);
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(st.tracks_dropped, 1);
}

/// The robot stands still at a point (a test controller).
class StandStill : public RobotController {
 public:
  void reset(const WorldView&, const Vec2&) override {}
  RobotCommand control(const WorldView&, std::vector<SimEvent>&) override { return {}; }
  const std::vector<double>& planTimesMs() const override { return none_; }
  const std::vector<Vec2>& currentPath() const override { return path_; }

 private:
  std::vector<double> none_;
  std::vector<Vec2> path_;
};

SimResult standOnTheTrack(PersonSpec::Kind kind) {
  const OccupancyGrid g = walledArea(20.0, 10.0);
  Simulation sim(g, RuleSet{}, SimConfig{.max_time_s = 20.0});
  const Track t = straight(1, {2.0, 5.0}, {18.0, 5.0}, 1.0);
  PersonSpec p = replayedPerson(t);
  std::unique_ptr<PersonBehaviour> b;
  if (kind == PersonSpec::Kind::kYieldingReplay)
    b = std::make_unique<YieldingReplayBehaviour>(t);
  else
    b = std::make_unique<ReplayBehaviour>(t);
  sim.addPerson(p.initial, std::move(b));
  sim.setRobot(RobotState{.p_M = {10.0, 5.0}}, {10.0, 9.0});
  StandStill robot;
  return sim.run(robot);
}

// A replayed person walks through a robot standing on their track; a yielding one steps aside or
// waits, never touches it, returns to the track and is measured: deviation, delay.
TEST(YieldingReplay, StepsAsideForTheRobotAndTheEffectIsMeasured) {
  const SimResult blind = standOnTheTrack(PersonSpec::Kind::kReplay);
  const SimResult yield = standOnTheTrack(PersonSpec::Kind::kYieldingReplay);
  auto min_gap = [](const SimResult& r) {
    double best = 1e9;
    for (std::size_t k = 0; k < r.robot.size() && k < r.people[0].size(); ++k) {
      if (r.people[0][k].active) best = std::min(best, (r.people[0][k].p_M - r.robot[k].p_M).norm() - 0.25 - 0.3);
    }
    return best;
  };
  EXPECT_LT(min_gap(blind), 0.0);  // walks through the robot
  EXPECT_GT(min_gap(yield), 0.05);
  ASSERT_EQ(yield.people_effect.size(), 1u);
  EXPECT_TRUE(yield.people_effect[0].reacts);
  EXPECT_GT(yield.people_effect[0].mean_deviation_m, 0.05);
  EXPECT_LT(yield.people_effect[0].mean_deviation_m, 1.5);  // the sideways offset, capped at max_offset_m
  EXPECT_GT(yield.people_effect[0].delay_s + yield.people_effect[0].stopped_s, 0.0);
  EXPECT_FALSE(blind.people_effect[0].reacts);
  // Back on the track at the end (the spring returns them), past the robot.
  const TrajectorySample& last = yield.people[0].back();
  EXPECT_GT(last.p_M.x(), 12.0);
  EXPECT_LT(std::abs(last.p_M.y() - 5.0), 0.3);
}

// A track that began before the run (windows cut recordings mid-walk) continues from where it is
// at t = 0; it used to restart from its first sample, seconds behind.
TEST(YieldingReplay, ATrackStartedBeforeTheRunContinuesFromItsPositionAtZero) {
  const OccupancyGrid g = walledArea(20.0, 10.0);
  Simulation sim(g, RuleSet{}, SimConfig{.max_time_s = 1.0});
  const Track t = straight(1, {2.0, 2.0}, {18.0, 2.0}, 1.0, -5.0);  // at x = 7 when the run starts
  sim.addPerson(replayedPerson(t).initial, std::make_unique<YieldingReplayBehaviour>(t));
  sim.setRobot(RobotState{.p_M = {10.0, 8.0}}, {10.0, 9.0});
  StandStill robot;
  const SimResult r = sim.run(robot);
  ASSERT_GE(r.people[0].size(), 2u);
  EXPECT_NEAR(r.people[0][1].p_M.x(), 7.1, 0.05);
  EXPECT_LT(r.people_effect[0].delay_s, 0.05);
}

TEST(RoomToRoomCrowd, WalkersStartAndTurnInFreeSpaceDeterministically) {
  // Two 8 m rooms joined by a 2 m door.
  OccupancyGrid g = walledArea(20.0, 8.0);
  g.fillRect({9.9, 0.0}, {10.1, 8.0}, CellState::kOccupied);
  g.fillRect({9.9, 3.0}, {10.1, 5.0}, CellState::kFree);
  const Structure st = buildStructure(g);
  const std::vector<CrowdWalker> a = roomToRoomCrowd(g, st, CrowdSpec{.count = 6, .min_room_gap_m = 4.0}, 5);
  const std::vector<CrowdWalker> b = roomToRoomCrowd(g, st, CrowdSpec{.count = 6, .min_room_gap_m = 4.0}, 5);
  ASSERT_EQ(a.size(), 6u);
  ASSERT_EQ(b.size(), a.size());
  bool crosses = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].initial.p_M, b[i].initial.p_M);
    ASSERT_GE(a[i].waypoints_M.size(), 2u);
    for (const Vec2& w : a[i].waypoints_M) EXPECT_GE(st.clearance(g, w), 0.3 - 1e-6);
    const bool left = a[i].waypoints_M.front().x() < 10.0;
    for (const Vec2& w : a[i].waypoints_M) crosses = crosses || ((w.x() < 10.0) != left);
  }
  EXPECT_TRUE(crosses) << "some walker goes to the other room";
}

}  // namespace
}  // namespace manava::navigation
