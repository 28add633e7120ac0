// Evaluation sets of issue 16: many runs of real UCY tracks whose people yield to the robot, on
// open space and clipped to the LAAS building, with a room-to-room crowd there (scenarios.h).
#include <cmath>

#include "manava/navigation/reactive_people.h"
#include "manava/navigation/scenarios.h"

namespace manava::navigation {

namespace {

constexpr double kWindowS = 60.0;

/// Tracks overlapping [t0, t0 + window], rotated by `rotation` and centred at `centre` + jitter.
std::vector<Track> placedWindow(const std::vector<Track>& all, double t0, const Vec2& centre, double rotation,
                                const Vec2& jitter) {
  return placeTrackWindow(all, t0, kWindowS, centre + jitter, rotation);
}

Scenario run(const std::string& name, const OccupancyGrid& g, const Vec2& start, const Vec2& goal, double max_time) {
  Scenario s;
  s.name = name;
  s.description = "issue 16 evaluation run";
  s.map = g;
  s.start.p_M = start;
  s.goal_M = goal;
  s.start.theta_rad = std::atan2(goal.y() - start.y(), goal.x() - start.x());
  s.max_time_s = max_time;
  return s;
}

void addYielding(Scenario& s, const std::vector<Track>& tracks) {
  for (const Track& t : clipTracksToFree(tracks, s.map)) {
    if (t.end() < 0.0) continue;
    PersonSpec p = replayedPerson(t);
    p.kind = PersonSpec::Kind::kYieldingReplay;
    s.people.push_back(std::move(p));
  }
}

const std::vector<Vec2> kJitters{{0.0, 0.0}, {0.25, 0.0}, {0.0, -0.25}};

std::vector<Scenario> openSet(const std::filesystem::path& ped) {
  std::vector<Scenario> out;
  // Held-out placement: the tracks turned by 90° and robot routes none of the tuning sets use.
  const std::vector<std::pair<std::string, std::vector<double>>> windows{{"zara01", {25, 75, 125, 175, 225, 275}},
                                                                         {"zara02", {40, 100, 160, 220, 280, 340}},
                                                                         {"students03", {10, 40, 70, 100, 130, 150}}};
  const std::vector<std::pair<Vec2, Vec2>> pairs{
      {{4.0, 1.5}, {26.0, 18.5}}, {{26.0, 1.5}, {4.0, 18.5}}, {{1.5, 6.0}, {28.5, 14.0}}, {{8.0, 18.5}, {22.0, 1.5}}};
  const OccupancyGrid g = walledArea(30.0, 20.0);
  for (const auto& [file, starts] : windows) {
    const std::vector<Track> all = loadTracksCsv(ped / (file + ".csv"));
    for (double t0 : starts) {
      for (std::size_t j = 0; j < kJitters.size(); ++j) {
        const std::vector<Track> tracks = placedWindow(all, t0, {15.0, 10.0}, kPi / 2, kJitters[j]);
        for (std::size_t k = 0; k < pairs.size(); ++k) {
          Scenario s = run("eval_open_" + file + "_" + std::to_string(static_cast<int>(t0)) + "_p" + std::to_string(k) +
                               "_j" + std::to_string(j),
                           g, pairs[k].first, pairs[k].second, 60.0);
          addYielding(s, tracks);
          out.push_back(std::move(s));
        }
      }
    }
  }
  return out;
}

Vec2 nearestClear(const OccupancyGrid& g, const Structure& st, const Vec2& want, double clearance) {
  for (double r = 0.0; r < 8.0; r += 0.25) {
    for (int k = 0; k < 16; ++k) {
      const Vec2 p = want + r * Vec2(std::cos(k * kPi / 8), std::sin(k * kPi / 8));
      if (st.clearance(g, p) >= clearance) return p;
    }
  }
  return want;
}

std::vector<Scenario> laasSet(const std::filesystem::path& data) {
  std::vector<Scenario> out;
  const auto map = data / "maps" / "laas" / "map.yaml";
  std::error_code ec;
  if (!std::filesystem::exists(map, ec)) return out;
  const OccupancyGrid g = loadRosMap(map);
  const Structure st = buildStructure(g);
  std::size_t best = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (st.field.dist_m[i] > st.field.dist_m[best]) best = i;
  }
  const Vec2 centre = g.centre(g.cellOf(static_cast<int>(best)));
  const std::vector<std::pair<Vec2, Vec2>> pairs{
      {{-7.0, -3.0}, {7.0, 3.0}}, {{-3.0, 7.0}, {3.0, -7.0}}, {{7.0, -5.0}, {-7.0, 5.0}}};
  // 2 recordings × 4 windows × 3 jitters × 3 routes × 3 crowd seeds = 216 runs.
  const std::vector<std::pair<std::string, std::vector<double>>> windows{{"zara01", {25, 125, 175, 225}},
                                                                         {"zara02", {40, 160, 220, 280}}};
  const RuleSet defaults;
  for (const auto& [file, starts] : windows) {
    const std::vector<Track> all = loadTracksCsv(data / "pedestrians" / (file + ".csv"));
    for (double t0 : starts) {
      for (std::size_t j = 0; j < kJitters.size(); ++j) {
        const std::vector<Track> tracks = placedWindow(all, t0, centre, 0.0, kJitters[j]);
        for (std::size_t k = 0; k < pairs.size(); ++k) {
          for (std::uint64_t crowd_seed : {1u, 2u, 3u}) {
            Scenario s = run("eval_laas_" + file + "_" + std::to_string(static_cast<int>(t0)) + "_p" +
                                 std::to_string(k) + "_j" + std::to_string(j) + "_c" + std::to_string(crowd_seed),
                             g, nearestClear(g, st, centre + pairs[k].first, 0.5),
                             nearestClear(g, st, centre + pairs[k].second, 0.5), 60.0);
            s.max_time_s = std::max(60.0, 1.5 * shortestLength(s, defaults, st) / defaults.robot.nominal_speed_mps);
            addYielding(s, tracks);
            for (const CrowdWalker& w : roomToRoomCrowd(g, st, CrowdSpec{.count = 8}, crowd_seed)) {
              PersonSpec p;
              p.kind = PersonSpec::Kind::kSocialForce;
              p.initial = w.initial;
              p.waypoints_M = w.waypoints_M;
              p.speed_mps = w.speed_mps;
              s.people.push_back(std::move(p));
            }
            out.push_back(std::move(s));
          }
        }
      }
    }
  }
  return out;
}

}  // namespace

std::vector<Scenario> evaluationScenarios(const std::filesystem::path& data, const std::string& set) {
  if (data.empty()) return {};
  std::error_code ec;
  if (!std::filesystem::exists(data / "pedestrians" / "zara01.csv", ec)) return {};
  if (set == "open") return openSet(data / "pedestrians");
  if (set == "laas") return laasSet(data);
  return {};
}

}  // namespace manava::navigation
