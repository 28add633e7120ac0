// Real-track replay scenarios (UCY tracks on open space and on the LAAS map, spec §14).
#include <algorithm>
#include <cmath>

#include "manava/navigation/scenarios.h"

namespace manava::navigation {

namespace {

constexpr double kWindowS = 60.0;

/// Tracks of `file` overlapping [t0, t0 + window], placed so their bounding box centre is at `centre`.
std::vector<Track> windowed(const std::filesystem::path& file, double t0, const Vec2& centre, double rotation) {
  return placeTrackWindow(loadTracksCsv(file), t0, kWindowS, centre, rotation);
}

void addTracks(Scenario& s, const std::vector<Track>& tracks, const Structure* free_check) {
  for (const Track& t : tracks) {
    if (free_check) {
      bool ok = true;
      for (const Vec2& p : t.p) ok = ok && free_check->clearance(s.map, p) >= 0.3;
      if (!ok) continue;  // a recorded walker would cross a wall of this map
    }
    s.people.push_back(replayedPerson(t));
  }
}

Vec2 nearestFree(const OccupancyGrid& g, const Structure& st, const Vec2& want, double clearance) {
  for (double r = 0.0; r < 8.0; r += 0.25) {
    for (int k = 0; k < 16; ++k) {
      const Vec2 p = want + r * Vec2(std::cos(k * kPi / 8), std::sin(k * kPi / 8));
      if (st.clearance(g, p) >= clearance) return p;
    }
  }
  return want;
}

/// The 30 m × 20 m walled open space the UCY windows are replayed on.
OccupancyGrid openSpace() { return walledArea(30.0, 20.0); }

Scenario openSpaceRun(const std::string& name, const std::string& description, const OccupancyGrid& g,
                      const std::vector<Track>& tracks, const Vec2& start, const Vec2& goal) {
  Scenario s;
  s.name = name;
  s.description = description;
  s.map = g;
  s.map.name = s.name;
  s.start.p_M = start;
  s.goal_M = goal;
  const Vec2 d = s.goal_M - s.start.p_M;
  s.start.theta_rad = std::atan2(d.y(), d.x());
  s.max_time_s = 60.0;
  addTracks(s, tracks, nullptr);
  return s;
}

}  // namespace

std::vector<Scenario> extendedReplayScenarios(const std::filesystem::path& data) {
  std::vector<Scenario> out;
  if (data.empty()) return out;
  const auto ped = data / "pedestrians";
  std::error_code ec;
  if (!std::filesystem::exists(ped / "zara01.csv", ec)) return out;
  const std::vector<std::pair<std::string, std::vector<double>>> windows{{"zara01", {60, 120, 180, 240, 300}},
                                                                         {"zara02", {100, 150, 210, 300, 360}},
                                                                         {"students03", {30, 90, 120, 150, 180}}};
  // Across the flow (vertical), both diagonals, and along the long side.
  const std::vector<std::pair<Vec2, Vec2>> sg{
      {{15.0, 1.5}, {15.0, 18.5}}, {{2.0, 3.0}, {28.0, 17.0}}, {{2.0, 17.0}, {28.0, 3.0}}, {{1.5, 10.0}, {28.5, 10.0}}};
  const OccupancyGrid g = openSpace();
  for (const auto& [name, starts] : windows) {
    for (double t0 : starts) {
      const auto tracks = windowed(ped / (name + ".csv"), t0, {15.0, 10.0}, 0.0);
      for (std::size_t k = 0; k < sg.size(); ++k) {
        out.push_back(openSpaceRun(
            "ucyx_" + name + "_" + std::to_string(static_cast<int>(t0)) + "_" + std::to_string(k),
            "UCY " + name + " window at " + std::to_string(static_cast<int>(t0)) + " s replayed on open space", g,
            tracks, sg[k].first, sg[k].second));
      }
    }
  }
  return out;
}

std::vector<Scenario> replayScenarios(const std::filesystem::path& data, int pairs) {
  std::vector<Scenario> out;
  if (data.empty()) return out;
  const auto ped = data / "pedestrians";
  std::error_code ec;
  if (!std::filesystem::exists(ped / "zara01.csv", ec)) return out;
  // Open space: 30 m × 20 m, three UCY windows, robot crossing the flow.
  const std::vector<std::pair<std::string, double>> files{{"zara01", 20.0}, {"zara02", 60.0}, {"students03", 20.0}};
  const OccupancyGrid g = openSpace();
  for (const auto& [name, t0] : files) {
    const auto tracks = windowed(ped / (name + ".csv"), t0, {15.0, 10.0}, 0.0);
    const std::vector<std::pair<Vec2, Vec2>> sg{{{15.0, 1.5}, {15.0, 18.5}}, {{2.0, 3.0}, {28.0, 17.0}}};
    for (int k = 0; k < std::min<int>(pairs, static_cast<int>(sg.size())); ++k) {
      out.push_back(openSpaceRun("ucy_" + name + "_open_" + std::to_string(k),
                                 "UCY " + name + " tracks replayed on open space", g, tracks,
                                 sg[static_cast<std::size_t>(k)].first, sg[static_cast<std::size_t>(k)].second));
    }
  }
  // LAAS map: zara01 centred on the widest open area, walkers crossing walls dropped.
  const auto laas = data / "maps" / "laas" / "map.yaml";
  if (std::filesystem::exists(laas, ec)) {
    OccupancyGrid g = loadRosMap(laas);
    const Structure st = buildStructure(g);
    std::size_t best = 0;
    for (std::size_t i = 0; i < g.size(); ++i) {
      if (st.field.dist_m[i] > st.field.dist_m[best]) best = i;
    }
    const Vec2 centre = g.centre(g.cellOf(static_cast<int>(best)));
    const auto tracks = windowed(ped / "zara01.csv", 20.0, centre, 0.0);
    const std::vector<std::pair<Vec2, Vec2>> sg{{{-6.0, 0.0}, {6.0, 0.0}}, {{0.0, -6.0}, {0.0, 6.0}}};
    for (int k = 0; k < std::min<int>(pairs, static_cast<int>(sg.size())); ++k) {
      Scenario s;
      s.name = "laas_zara01_" + std::to_string(k);
      s.description = "UCY zara01 tracks replayed in the LAAS building's widest open area";
      s.map = g;
      s.start.p_M = nearestFree(g, st, centre + sg[static_cast<std::size_t>(k)].first, 0.5);
      s.goal_M = nearestFree(g, st, centre + sg[static_cast<std::size_t>(k)].second, 0.5);
      const Vec2 d = s.goal_M - s.start.p_M;
      s.start.theta_rad = std::atan2(d.y(), d.x());
      // Enough time for the walk around the walls (1.5× the shortest path at the nominal speed):
      // a fixed 60 s made the first pair (44 m around the building's core) infeasible for every robot.
      const RuleSet defaults;
      s.max_time_s = std::max(60.0, 1.5 * shortestLength(s, defaults, st) / defaults.robot.nominal_speed_mps);
      addTracks(s, tracks, &st);
      out.push_back(std::move(s));
    }
  }
  return out;
}

}  // namespace manava::navigation
