// Social-navigation metrics on resampled trajectories (spec ch06 §10.3, §14; definitions in
// docs/metrics.md), including the thesis's weighted unwanted-behaviour score (Fig. 6.15).
#pragma once

#include <string>
#include <vector>

#include "manava/navigation/rules.h"
#include "manava/navigation/simulator.h"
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

struct Metrics {
  bool success = false;
  int collisions = 0;           ///< contact episodes with people or static obstacles
  double time_to_goal_s = 0.0;  ///< run time (max time when not reached)
  double path_length_m = 0.0;
  double shortest_length_m = 0.0;       ///< plain A* (string-pulled) from start to goal
  double path_ratio = 0.0;              ///< path_length / shortest_length
  double min_person_distance_m = 0.0;   ///< centre to centre, over the run (inf without people)
  double mean_person_distance_m = 0.0;  ///< mean over steps of the closest person's distance
  double intimate_time_s = 0.0;
  double personal_time_s = 0.0;  ///< inside personal (not intimate) space
  double social_time_s = 0.0;    ///< inside social (not personal) space
  int passes = 0;                ///< head-on passes and overtakings of moving people within their social region
  int correct_side_passes = 0;
  int crossings = 0;                ///< encounters crossing the person's flow (no side convention; not in passes)
  double min_lateral_pass_m = 0.0;  ///< smallest |lateral offset| at a pass (0 without passes)
  double mean_lateral_pass_m = 0.0;
  int narrow_crossings = 0;            ///< narrow/door/corridor IBLs crossed by the robot
  double right_half_share = 0.0;       ///< share of them crossed in the traffic-side half (1 without crossings)
  double signalling_distance_m = 0.0;  ///< mean robot–person distance at side decisions (0 without)
  int surprise_events = 0;
  double mean_jerk_mps3 = 0.0;
  double path_irregularity_rad_per_m = 0.0;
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
  /// starts on top of or just in front of the robot, at the edge of the recorded area); not in
  /// `collisions`: no robot can react to someone who comes into existence that close.
  int collisions_at_appearance = 0;
  static constexpr double kAppearanceGraceS = 1.0;
  static constexpr double kRobotClosingMps = 0.1;
};

/// How a close encounter is classified at its passing moment (spec anchors "Passing-side
/// correctness": only passing and overtaking events have a side convention).
enum class EncounterKind { kHeadOnPass, kOvertaking, kCrossing };

/// Angle thresholds on the relative heading |robot heading − person heading| in [0°, 180°].
struct EncounterParams {
  double pass_within_deg = 45.0;      ///< ≥ 180° − this (near opposite headings): head-on pass
  double overtake_within_deg = 45.0;  ///< ≤ this (near equal headings): overtaking; between: crossing
};

/// Classifies by relative heading; both boundaries are inclusive (exactly 45° off is a pass /
/// an overtaking with the defaults).
EncounterKind classifyEncounter(double robot_heading_rad, double person_heading_rad, const EncounterParams& p = {});

/// What the metrics need besides the run: the true map (walls for visibility and collisions),
/// its structure (narrow vs open, IBLs), the rules (zones, weights, traffic side).
struct MetricsContext {
  const OccupancyGrid& map;
  const Structure& structure;
  const RuleSet& rules;
  double shortest_length_m = 0.0;
  double resample_dt_s = 0.1;
  EncounterParams encounter{};
};

/// Resamples a trajectory at a fixed step by linear interpolation (inactive samples stay inactive).
std::vector<TrajectorySample> resample(const std::vector<TrajectorySample>& traj, double dt_s);

/// Computes every metric of a run. Pure function of its inputs.
Metrics computeMetrics(const SimResult& run, const MetricsContext& ctx);

}  // namespace manava::navigation

namespace manava::navigation {
/// Every metric as (name, value) in a fixed order, for JSON and tables (booleans as 0/1).
std::vector<std::pair<std::string, double>> metricFields(const Metrics& m);
}  // namespace manava::navigation
