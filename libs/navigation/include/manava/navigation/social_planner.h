// The socially-aware planner (thesis §6.2.3–§6.2.8, Algorithms .1–.3; spec ch06 §4–§9):
// A* through milestones, IBL crossing points adjusted by the static rules to a fixed point,
// C² smoothing, then humans/groups checked nearest first with linear prediction and a
// conflict-avoidance decision tree that adds milestones, and replanning. Also the baselines
// (plain shortest path, Voronoi-skeleton path).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "manava/core/deadline.h"
#include "manava/navigation/cost_field.h"
#include "manava/navigation/grid_search.h"
#include "manava/navigation/people.h"
#include "manava/navigation/rules.h"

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
  std::string type;         ///< "replan", "side_chosen", "wait", "c3_blocked"
  std::string reason;       ///< personal_space | wrong_side | group | obstacle | S2 | S3 | P3 | C1 | detour
  int person = -1;          ///< person id (or first member of a group)
  std::string side;         ///< "left" / "right" of the person, when relevant
  double distance_m = 0.0;  ///< robot–person distance when decided
};

enum class PlanStatus { kOk, kWait, kNoPath, kTimeout };
const char* toString(PlanStatus s);

/// What the planner is asked. `people` are the visible ones, as tracked now (time 0 of the
/// prediction). Frame M.
struct PlanRequest {
  Vec2 start_M = Vec2::Zero();
  Vec2 start_velocity_M = Vec2::Zero();  ///< clamps the spline's start tangent when moving
  Vec2 goal_M = Vec2::Zero();
  std::vector<PersonState> people;
  Deadline deadline = Deadline::never();
  std::uint64_t seed = 1;  ///< reserved for randomized tie-breaks; equal seeds give equal plans
};

struct PlanResult {
  PlanStatus status = PlanStatus::kNoPath;
  std::vector<Vec2> milestones_M;          ///< the final ordered milestones (start … goal)
  std::vector<Vec2> path_M;                ///< the smooth path sampled about every 5 cm
  std::vector<Crossing> crossings;         ///< of the last static iteration
  std::vector<Vec2> dynamic_milestones_M;  ///< FM_D: milestones added for people
  std::vector<PlanEvent> events;
  int static_iterations = 0;
  int dynamic_iterations = 0;
  double length_m = 0.0;
  double plan_ms = 0.0;
};

/// A predicted conflict between a path and a person or group (spec §6 decision logic).
struct Conflict {
  enum class Kind { kNone, kPersonalSpace, kWrongSide } kind = Kind::kNone;
  bool group = false;
  std::vector<int> people;  ///< indices into the request's people
  double time_s = 0.0;      ///< time of the closest approach along the path
  std::size_t sample = 0;   ///< path sample of the closest approach
  double side = 0.0;        ///< +1: path passes on the person's left, -1: right
};

/// Which planner a run uses (the thesis's comparison plus the baselines).
enum class PlannerKind { kSocial, kShortest, kVoronoi, kReactive };
const char* toString(PlannerKind k);
std::optional<PlannerKind> plannerKindFromString(const std::string& s);

/// The planner. Borrows the grid and structure (which may be updated between calls, e.g. by
/// updateStructureLocal) and copies the rules.
class SocialPlanner {
 public:
  SocialPlanner(const OccupancyGrid& grid, const Structure& structure, RuleSet rules);

  /// Algorithm .1 with Algorithm .3 in the loop: a smooth socially-aware path. Searches towards
  /// the goal use the cached cost field, so a replan with the same goal costs O(path); a
  /// deadline already expired on entry gives kTimeout without a path.
  PlanResult plan(const PlanRequest& req);
  /// Baseline: A* shortest path, string-pulled at the robot radius (people ignored).
  PlanResult planShortest(const PlanRequest& req, const std::vector<std::uint8_t>* extra_blocked = nullptr);
  /// Baseline: the path along the Voronoi skeleton (maximum clearance).
  PlanResult planVoronoi(const PlanRequest& req);

  /// The first conflict of `path_M` (followed at the nominal speed from its first point) with
  /// the people, nearest entity first; groups are checked as one entity with enlarged regions.
  Conflict firstConflict(const std::vector<Vec2>& path_M, const std::vector<PersonState>& people) const;

  /// Preferred passing side (+1 person's left, -1 right, 0 none feasible) for a person/group
  /// seen from robot position R, with the rule that decided (decision tree, spec §5 INTERP).
  struct SideChoice {
    double side = 0.0;
    std::string rule;
  };
  SideChoice chooseSide(const Vec2& robot_M, const Vec2& robot_dir, const PersonState& h, const RegionShape& social,
                        double path_side, double t_pass) const;

  /// Free lateral room (metres from the person centre to the nearest obstacle) on the person's
  /// left (+1) or right (-1) at predicted position p_M with heading `heading`.
  double lateralRoom(const Vec2& p_M, double heading, double side) const;

  const RuleSet& rules() const { return rules_; }
  GridSearch& search() { return search_; }

  /// The cached goal-rooted cost field that answers the plan's searches towards the goal
  /// (built once per goal and structure revision; see GoalCostField).
  const CostFieldStats& costFieldStats() const { return field_.stats(); }
  /// Static distance (metres) from p_M to the goal of the last plan(), read off the cached cost
  /// field; +inf where unreachable at the robot's radius, or before any plan built the field.
  double distanceToGoal(const Vec2& p_M) const { return field_.costToGoal(grid_.cellAt(p_M)); }
  /// Drops every cache (cost field, traversability): the next plan is a cold one.
  void invalidateCaches() { field_.invalidate(); }

 private:
  struct StaticState;
  bool staticPlan(const std::vector<Vec2>& fixed, StaticState& st, PlanResult& out, const Deadline& dl);
  std::vector<Vec2> smooth(const std::vector<Vec2>& milestones, const Vec2& v0) const;
  std::vector<Vec2> avoidanceMilestones(const Conflict& c, const std::vector<Vec2>& path,
                                        const std::vector<PersonState>& people, PlanResult& out);

  const OccupancyGrid& grid_;
  const Structure& structure_;
  RuleSet rules_;
  GridSearch search_;
  GoalCostField field_;
};

}  // namespace manava::navigation
