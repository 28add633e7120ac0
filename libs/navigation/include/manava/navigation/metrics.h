// Social-navigation metrics on resampled trajectories (spec ch06 §10.3, §14; definitions in
// docs/metrics.md), including the thesis's weighted unwanted-behaviour score (Fig. 6.15).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "manava/navigation/rules.h"
#include "manava/navigation/simulator.h"
#include "manava/navigation/social_cost.h"
#include "manava/navigation/structure.h"

namespace manava::navigation {

/// Counts of the thesis's event types and their weighted sum (spec §10.3).
struct DiscomfortBreakdown {
  int physical = 0;     ///< I: entries into personal/intimate space
  int unexpected = 0;   ///< II: appearing inside personal space from an unseen position
  int unintuitive = 0;  ///< III: a head-on pass or overtaking on the wrong side within the social region
  double weighted_physical = 0.0;
  double weighted_unexpected = 0.0;
  double weighted_unintuitive = 0.0;
  double total() const { return weighted_physical + weighted_unexpected + weighted_unintuitive; }
};

/// Every metric of a run. Optional ones are empty (JSON null) when nothing happened that they
/// could measure (no pass, no narrow crossing, no person seen, no side decision).
struct Metrics {
  bool reached = false;  ///< the robot got within the goal tolerance
  /// SocNavBench-style success: reached and no contact of any kind (collisions and contacts at
  /// a person's appearance included — a collided run is a failed run).
  bool success = false;
  int collisions = 0;           ///< contact episodes with people or static obstacles (appearance ones apart)
  double time_to_goal_s = 0.0;  ///< run time (max time when not reached)
  double path_length_m = 0.0;
  double shortest_length_m = 0.0;                ///< plain A* (string-pulled) from start to goal
  std::optional<double> path_ratio;              ///< path_length / shortest_length (null when start = goal)
  std::optional<double> min_person_distance_m;   ///< centre to centre, over the run (null without people)
  std::optional<double> mean_person_distance_m;  ///< mean over steps of the closest person's distance
  double intimate_time_s = 0.0;                  ///< summed over people
  double personal_time_s = 0.0;                  ///< inside personal (not intimate) space, summed over people
  double social_time_s = 0.0;                    ///< inside social (not personal) space, summed over people
  /// Share of the run's time spent in each proxemic zone of the nearest-zoned person (the most
  /// intimate zone any person has the robot in; the four add up to 1).
  double intimate_share = 0.0, personal_share = 0.0, social_share = 0.0, public_share = 0.0;
  int passes = 0;  ///< head-on passes and overtakings of moving people within their social region
  int correct_side_passes = 0;
  int crossings = 0;                         ///< encounters crossing the person's flow (no side convention)
  std::optional<double> min_lateral_pass_m;  ///< smallest |lateral offset| at a pass
  std::optional<double> mean_lateral_pass_m;
  int narrow_crossings = 0;  ///< narrow/door/corridor IBLs crossed by the robot
  /// Share of them crossed strictly in the traffic-side half (the centre line is neither side).
  std::optional<double> right_half_share;
  std::optional<double> signalling_distance_m;  ///< mean robot–person distance at side decisions
  int surprise_events = 0;
  int group_intrusions = 0;  ///< entries of the robot into a group's shared (o-)space
  double mean_jerk_mps3 = 0.0;
  double path_irregularity_rad_per_m = 0.0;
  double time_not_moving_s = 0.0;  ///< time below kStillMps before the goal (waiting, stuck)
  double mean_speed_mps = 0.0;
  double max_speed_mps = 0.0;
  double mean_accel_mps2 = 0.0;  ///< mean |dv/dt| of the resampled velocity
  double max_accel_mps2 = 0.0;
  /// Social work: the robot's social force on people (SocialForceParams robot term) summed over
  /// people and integrated over time (m/s): how hard the robot pushes people out of its way.
  double social_work = 0.0;
  // The robot's effect on people who react (yielding replays, social-force walkers): summed over them.
  double people_deviation_m = 0.0;     ///< mean distance from their undisturbed path, summed
  double people_delay_s = 0.0;         ///< time lost against their undisturbed schedule
  double people_stopped_time_s = 0.0;  ///< time they stood still because of the robot
  double plan_ms_mean = 0.0;
  double plan_ms_p95 = 0.0;
  double plan_ms_max = 0.0;
  int replans = 0;
  DiscomfortBreakdown discomfort;
  double weighted_discomfort = 0.0;
  /// Collisions split by who closed the gap at the first contact step: robot-caused when the
  /// robot's velocity towards the person (or obstacle) exceeded kRobotClosingMps, else a person
  /// walking into a stopped / retreating robot. collisions = robot_caused + person_caused.
  int collisions_robot_caused = 0;
  int collisions_person_caused = 0;
  /// Contacts that began within kAppearanceGraceS of a replayed person's appearance (their track
  /// starts on top of or just in front of the robot, at the edge of the recorded area); shown
  /// apart from `collisions` (no robot can react to someone who comes into existence that close)
  /// but they do fail `success`.
  int collisions_at_appearance = 0;
  static constexpr double kAppearanceGraceS = 1.0;
  static constexpr double kRobotClosingMps = 0.1;
  static constexpr double kStillMps = 0.05;
};

/// What the metrics need besides the run: the true map (walls for visibility and collisions),
/// its structure (narrow vs open, IBLs), the rules (zones, weights, traffic side).
struct MetricsContext {
  const OccupancyGrid& map;
  const Structure& structure;
  const RuleSet& rules;
  double shortest_length_m = 0.0;
  double resample_dt_s = 0.1;
  std::optional<EncounterParams> encounter{};  ///< overrides rules.encounter
};

/// Resamples a trajectory at a fixed step by linear interpolation (inactive samples stay inactive).
std::vector<TrajectorySample> resample(const std::vector<TrajectorySample>& traj, double dt_s);

/// Computes every metric of a run. Pure function of its inputs.
Metrics computeMetrics(const SimResult& run, const MetricsContext& ctx);

}  // namespace manava::navigation

namespace manava::navigation {
/// One metric for JSON and tables: a count, a number, a boolean or nothing (null).
struct MetricValue {
  enum class Kind { kCount, kNumber, kBool, kNull } kind = Kind::kNull;
  double value = 0.0;
};
/// Every metric as (name, value) in a fixed order.
std::vector<std::pair<std::string, MetricValue>> metricFields(const Metrics& m);
}  // namespace manava::navigation
