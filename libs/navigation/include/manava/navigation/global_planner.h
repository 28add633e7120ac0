// One interface for every global path planner of the navigation layer (nav2's GlobalPlanner and
// OMPL's Planner are the models): a request, a deadline, and a result that says in the shared
// outcome vocabulary (core/status.h) whether the path is exact, approximate (a rule relaxed, a
// budget cut short) or why there is none — invalid start, invalid goal, infeasible with the rule
// that made it so, timeout. Implemented by the social planner (Algorithms .1–.3), the shortest
// path and Voronoi baselines and the crowd planner's space–time search.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "manava/core/deadline.h"
#include "manava/core/params.h"
#include "manava/core/status.h"
#include "manava/navigation/grid_map.h"
#include "manava/navigation/grid_search.h"
#include "manava/navigation/people.h"
#include "manava/navigation/structure.h"

namespace manava::navigation {

/// Path-dependent IBL labels of Algorithm .2 plus PROCESSED of Algorithm .1.
enum class CrossingLabel { kWide, kNarrow, kCorridorEntry, kCorridorExit, kInactive };
const char* toString(CrossingLabel l);

/// One crossed IBL: where the path crosses it, oriented by the travel direction.
struct Crossing {
  int ibl = -1;
  Vec2 point_M = Vec2::Zero();
  Vec2 left_end_M = Vec2::Zero();   ///< E_L: the IBL end on the robot's left when crossing
  Vec2 right_end_M = Vec2::Zero();  ///< E_R
  double s_m = 0.0;                 ///< crossing point distance from E_L along the IBL
  CrossingLabel label = CrossingLabel::kWide;
  bool processed = false;  ///< moved by a static rule; a fixed milestone afterwards
  std::string rule;        ///< rule that moved it last ("S1", "C2", "S4")
};

/// A diagnostic event of a planning call (spec §13 outputs).
struct PlanEvent {
  std::string type;         ///< "replan", "side_chosen", "wait", "c3_blocked", "c3_relaxed"
  std::string reason;       ///< personal_space | wrong_side | group | obstacle | S2 | S3 | P3 | C1 | C3 | detour
  int person = -1;          ///< person id (or first member of a group)
  std::string side;         ///< "left" / "right" of the person, when relevant
  double distance_m = 0.0;  ///< robot–person distance when decided
};

/// What a planner is asked. `people` are the visible ones, as tracked now (time 0 of the
/// prediction). Frame M.
struct PlanRequest {
  Vec2 start_M = Vec2::Zero();
  Vec2 start_velocity_M = Vec2::Zero();  ///< clamps the spline's start tangent when moving
  double start_heading_rad = 0.0;        ///< the robot's facing (space–time planners start from it)
  Vec2 goal_M = Vec2::Zero();
  std::vector<PersonState> people{};
  // No seed: every planner here is deterministic (equal requests give equal plans, which the
  // conformance harness checks); a sampling planner would add one.
};

struct PlanResult {
  /// exact: every rule kept; approximate: a usable path with a rule relaxed (relaxed_rules) or a
  /// budget / deadline cut short (failures say which); otherwise no path and `failures` says why.
  Status status = Status::kInfeasible;
  bool wait = false;  ///< a path exists but the robot should wait (Alg. .3: no side has room)
  std::vector<FailureRecord> failures;
  std::vector<std::string> relaxed_rules;  ///< rules the path does not keep ("C3")
  std::vector<Vec2> milestones_M;          ///< the final ordered milestones (start … goal)
  std::vector<Vec2> path_M;                ///< the path sampled about every 5 cm
  std::vector<Crossing> crossings;         ///< of the last static iteration (social planner)
  std::vector<Vec2> dynamic_milestones_M;  ///< FM_D: milestones added for people
  std::vector<PlanEvent> events;
  int static_iterations = 0;
  int dynamic_iterations = 0;
  double length_m = 0.0;
  double plan_ms = 0.0;
  bool ok() const { return hasSolution(status); }
};

/// A global planner. Borrows the grid and structure it was built on (they may be updated between
/// calls, e.g. by updateStructureLocal). Not thread-safe: one instance per thread.
class GlobalPlanner {
 public:
  virtual ~GlobalPlanner() = default;
  virtual const char* name() const = 0;
  /// Never throws for an outcome. A deadline already expired on entry gives kTimeout.
  virtual PlanResult plan(const PlanRequest& req, const Deadline& deadline) = 0;
};

/// Checks a start and goal before any search: each must be on the map, on a free (known, not
/// occupied) cell, and the goal in the start's connected free region (8-connected free cells).
/// Returns kExact when they are usable, else kInvalidStart / kInvalidGoal with a FailureRecord
/// whose message names the point and the reason ("(5.00, 2.00) is in an occupied cell").
Outcome checkEndpoints(const OccupancyGrid& grid, const Vec2& start_M, const Vec2& goal_M);

/// Explains a failed search between free endpoints: kInvalidGoal when the goal lies in another
/// connected free region than the start, else kInfeasible (the robot's body does not fit through
/// any connection), with a FailureRecord for `stage`.
Outcome explainNoPath(const OccupancyGrid& grid, const Vec2& start_M, const Vec2& goal_M, double robot_radius_m,
                      const std::string& stage);

/// Settings of the plain shortest-path baseline.
struct ShortestParams {
  /// Extra clearance kept beyond the robot radius where the map allows it (the search first runs
  /// inflated by radius + margin, then at the radius), so a tracked path does not scrape walls.
  double wall_margin_m = 0.15;

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("wall_margin_m", p.wall_margin_m, params::nonNegative());
  }
};

/// Baseline: A* shortest path, string-pulled (people ignored, unless blocked cells are given).
class ShortestPlanner : public GlobalPlanner {
 public:
  ShortestPlanner(const OccupancyGrid& grid, const Structure& structure, double robot_radius_m,
                  ShortestParams params = {});
  const char* name() const override { return "shortest"; }
  PlanResult plan(const PlanRequest& req, const Deadline& deadline) override;
  /// The same with extra blocked cells (1 = blocked), e.g. people as obstacles (reactive robot).
  PlanResult plan(const PlanRequest& req, const Deadline& deadline, const std::vector<std::uint8_t>* extra_blocked);

 private:
  const OccupancyGrid& grid_;
  double radius_m_;
  ShortestParams params_;
  GridSearch search_;
};

/// Baseline: the path along the Voronoi skeleton (maximum clearance), corners rounded.
class VoronoiPlanner : public GlobalPlanner {
 public:
  VoronoiPlanner(const OccupancyGrid& grid, const Structure& structure, double robot_radius_m);
  const char* name() const override { return "voronoi"; }
  PlanResult plan(const PlanRequest& req, const Deadline& deadline) override;

 private:
  const OccupancyGrid& grid_;
  double radius_m_;
  GridSearch search_;
};

/// Maps a failed grid search to the outcome vocabulary (explainNoPath for kNoPath), recording
/// the failure under `stage`. kFound maps to kExact.
Outcome searchOutcome(const SearchResult& sr, const OccupancyGrid& grid, const Vec2& start_M, const Vec2& goal_M,
                      double robot_radius_m, const std::string& stage);

}  // namespace manava::navigation
