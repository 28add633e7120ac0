// The benchmark suite (spec ch06 §14): scripted scenarios (a)–(h) plus a wide hall and a narrow
// door on synthetic maps, and replays of real UCY tracks on open space and on the LAAS map.
// One runner executes any planner on any scenario with the same people and seed.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "manava/navigation/controllers.h"
#include "manava/navigation/metrics.h"
#include "manava/navigation/simulator.h"

namespace manava::navigation {

/// A person of a scenario: its start state and how it moves.
struct PersonSpec {
  /// kYieldingReplay: the recorded track, yielding to the robot (reactive_people.h).
  enum class Kind { kScripted, kReplay, kSocialForce, kYieldingReplay } kind = Kind::kScripted;
  PersonState initial;
  std::vector<Vec2> waypoints_M;  ///< scripted / social-force goals
  double speed_mps = 1.0;
  double start_s = 0.0;
  Track track;  ///< replay (placed on the map)
};

struct Scenario {
  std::string name;
  std::string description;
  OccupancyGrid map;
  RobotState start;
  Vec2 goal_M = Vec2::Zero();
  std::vector<PersonSpec> people;
  std::vector<std::pair<Vec2, double>> hidden_obstacles;  ///< centre, radius (metres)
  double max_time_s = 90.0;
};

/// The ten scripted scenarios of the issue, in a fixed order.
/// A person who replays `track` (already placed on the map), starting where and how fast it starts.
PersonSpec replayedPerson(const Track& track);

std::vector<Scenario> scriptedScenarios();
/// One scripted scenario by name (corridor_head_on, overtaking, standing_person, group_of_three,
/// p3_beside, no_room_left, blind_corner, unknown_obstacle, wide_hall, narrow_door).
std::optional<Scenario> scriptedScenario(const std::string& name);

/// Replays of UCY tracks (needs shared data): `open_space` places zara01/zara02/students03 windows
/// on an empty 30 m × 20 m area; `laas` places zara01 in the LAAS map's widest open area.
/// Robots cross the crowd between start/goal pairs. Empty when the data is absent.
std::vector<Scenario> replayScenarios(const std::filesystem::path& shared_data_dir, int pairs_per_map = 2);

/// A larger replay set that averages out single crowds: zara01, zara02 and students03 at five
/// 60 s windows each (none the same as replayScenarios'), four robot start/goal pairs on the open
/// space (across, both diagonals, along): 60 runs. Empty when the data is absent.
std::vector<Scenario> extendedReplayScenarios(const std::filesystem::path& shared_data_dir);

/// The scenario with every replayed person made reactive (a yielding replay of the same track).
Scenario withReactivePeople(Scenario s);

/// Evaluation sets of issue 16 (needs shared data; empty when absent). Each run is a (window,
/// start/goal pair, track jitter) of real UCY tracks; people are yielding replays. Held out from
/// the tuning sets (replayScenarios, extendedReplayScenarios) by placement: the open-space tracks
/// are turned by 90° and the robot routes are new; the recordings' time spans are all covered by
/// the tuning windows (three files only), so the windows themselves overlap them in time.
///  - "open": zara01, zara02, students03 on the 30 m x 20 m open space: 3 files x 6 windows x 4
///    pairs x 3 jitters = 216 runs.
///  - "laas": zara01 / zara02 clipped to the LAAS map's free space around its widest area plus an
///    8-walker room-to-room social-force crowd: 2 files x 4 windows x 3 jitters x 3 pairs x 3
///    crowd seeds = 216 runs.
std::vector<Scenario> evaluationScenarios(const std::filesystem::path& shared_data_dir, const std::string& set);

/// A run of one planner on one scenario.
struct ScenarioRun {
  std::string scenario;
  PlannerKind planner = PlannerKind::kSocial;
  Metrics metrics;
  SimResult sim;
  std::vector<PlanResult> plans;
  Structure structure;  ///< of the scenario's map (before hidden obstacles were found)
};

ScenarioRun runScenario(const Scenario& s, PlannerKind planner, const RuleSet& rules, std::uint64_t seed = 1);
/// The same with explicit controller settings (e.g. the safety layer switched off or tuned).
ScenarioRun runScenario(const Scenario& s, PlannerKind planner, const RuleSet& rules, std::uint64_t seed,
                        const ControllerParams& params);

/// Shortest (string-pulled A*) length from start to goal on the scenario's known map.
double shortestLength(const Scenario& s, const RuleSet& rules, const Structure& structure);

}  // namespace manava::navigation
