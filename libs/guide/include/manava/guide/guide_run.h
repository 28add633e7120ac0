// Running the guide (or a baseline) with a simulated guided person on a map, the guide metrics,
// the JSON and SVG of a run, and the benchmark suite (behaviours × seeds × controllers).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "manava/core/progress.h"
#include "manava/guide/guide_controller.h"
#include "manava/guide/guided_person.h"
#include "manava/navigation/rules.h"

namespace manava::guide {

enum class ControllerKind { kGuide, kWaitAndMove, kFollowPerson };
const char* toString(ControllerKind k);
std::optional<ControllerKind> controllerKindFromString(const std::string& s);

/// A guiding task. `person` is a behaviour name (behaviourNames()) or a path to a track CSV
/// (`frame,time_s,ped_id,x_m,y_m`, frame M of the map; the first ped_id is the guided person).
struct GuideScenario {
  navigation::OccupancyGrid map;
  Vec2 from_M = Vec2::Zero();
  Vec2 to_M = Vec2::Zero();
  std::string person = "follow";
  bool stochastic = false;  ///< draw the behaviour's durations/offsets from the seed
  double max_time_s = 150.0;
};

/// The guide metrics (docs/guide.md defines each).
struct GuideMetrics {
  bool goal_reached = false;  ///< robot at the goal with the person within with_person_m
  bool robot_at_goal = false;
  int deviations = 0;                   ///< deviation decisions (guide: entries to deviate; chaser: chases)
  int unnecessary_deviations = -1;      ///< of those, started while the person was committed (-1: no ground truth)
  int waits = 0;                        ///< stops (guide: entries to wait; wait-and-move: stops)
  int leave_episodes = 0;               ///< ground-truth leave-takings that took the person out of the belief
  int reengaged = 0;                    ///< of those, followed by re-engagement
  double time_to_reengage_s = -1.0;     ///< mean over re-engaged episodes (-1: none)
  double meeting_point_error_m = -1.0;  ///< guide: mean |predicted P_meet − person at re-engagement| (-1: none)
  double total_time_s = 0.0;
  double direct_time_s = 0.0;  ///< shortest path length / nominal speed
  double time_ratio = 0.0;     ///< total / direct
  bool broke_off = false;      ///< the guide ended the tour (break)
  double min_person_distance_m = 0.0;
  /// The guided person's comfort: contact episodes (robot and person discs overlapping) and time
  /// the robot spent inside their personal or intimate space (rules.yaml proximity regions).
  int person_contacts = 0;
  double person_personal_time_s = 0.0;
};

struct GuideRun {
  ControllerKind kind = ControllerKind::kGuide;
  std::string person;
  std::uint64_t seed = 1;
  navigation::SimResult sim;
  std::vector<StateChange> states;                 ///< guide only
  std::vector<BeliefRecord> belief;                ///< guide only
  std::vector<DeviationRecord> deviation_records;  ///< guide only
  std::vector<std::pair<double, Vec2>> searches;   ///< guide only: (t, last seen place)
  std::vector<double> chase_starts;                ///< follow-the-person only
  std::vector<PhaseRecord> person_phases;          ///< ground truth (behaviours only)
  std::vector<Vec2> route_M;                       ///< the first planned route
  GuideMetrics metrics;
};

/// Runs one task. Deterministic for equal inputs. @throws InputError for a bad person spec
/// (unknown behaviour, unreadable/bad track) and for start/goal outside the free space.
GuideRun runGuide(const GuideScenario& scenario, ControllerKind kind, std::uint64_t seed, const GuideParams& params,
                  const navigation::RuleSet& rules);

/// The JSON document of a run (keys in docs/guide.md).
std::string guideRunJson(const GuideRun& run, bool pretty = true);
/// An SVG of the map around the run: both trajectories, deviation paths, meeting points, P_IG, states.
std::string guideRunSvg(const GuideRun& run, const navigation::OccupancyGrid& map);

/// The bundled synthetic hall (data/guide/hall/map.yaml) and its default start/goal.
GuideScenario syntheticHallScenario(const std::string& person = "follow");
/// A guiding task on a real shared map (laas) when `shared_data_dir` has it.
std::optional<GuideScenario> realMapScenario(const std::filesystem::path& shared_data_dir, const std::string& person);

/// One row of the benchmark suite.
struct SuiteRow {
  std::string behaviour;
  std::uint64_t seed = 1;
  ControllerKind kind = ControllerKind::kGuide;
  GuideMetrics metrics;
};

/// Aggregates per controller.
struct SuiteSummary {
  ControllerKind kind = ControllerKind::kGuide;
  int runs = 0;
  int unnecessary_deviations = 0;  ///< total over all runs
  int deviations = 0;
  int waits = 0;
  int leave_episodes = 0;
  int reengaged = 0;
  double mean_time_to_reengage_s = -1.0;  ///< over re-engaged episodes
  double mean_meeting_point_error_m = -1.0;
  int goal_with_person = 0;
  int goal_with_person_possible = 0;  ///< runs whose behaviour returns (all but leave_for_good)
  double mean_time_ratio = -1.0;      ///< over runs that reached the goal with the person
  int broke_off_leave_for_good = 0;   ///< leave_for_good runs that ended politely
  int leave_for_good_runs = 0;
};

std::vector<SuiteRow> runSuite(const GuideScenario& base, const std::vector<std::string>& behaviours,
                               const std::vector<std::uint64_t>& seeds, const GuideParams& params,
                               const navigation::RuleSet& rules, const ProgressFn& progress = {});
std::vector<SuiteSummary> summarize(const std::vector<SuiteRow>& rows);
std::string suiteJson(const std::vector<SuiteRow>& rows, const std::vector<SuiteSummary>& summary);
std::string suiteMarkdown(const std::vector<SuiteSummary>& summary);

}  // namespace manava::guide
