// The socially-aware planner (thesis §6.2.3–§6.2.8, Algorithms .1–.3; spec ch06 §4–§9):
// A* through milestones, IBL crossing points adjusted by the static rules to a fixed point,
// C² smoothing, then humans/groups checked nearest first with linear prediction and a
// conflict-avoidance decision tree that adds milestones, and replanning. The baselines (shortest,
// Voronoi) are separate GlobalPlanners (global_planner.h).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "manava/core/deadline.h"
#include "manava/navigation/cost_field.h"
#include "manava/navigation/global_planner.h"
#include "manava/navigation/grid_search.h"
#include "manava/navigation/people.h"
#include "manava/navigation/rules.h"

namespace manava::navigation {

/// A predicted conflict between a path and a person or group (spec §6 decision logic).
struct Conflict {
  enum class Kind { kNone, kPersonalSpace, kWrongSide } kind = Kind::kNone;
  bool group = false;
  std::vector<int> people;  ///< indices into the request's people
  double time_s = 0.0;      ///< time of the closest approach along the path
  std::size_t sample = 0;   ///< path sample of the closest approach
  double side = 0.0;        ///< +1: path passes on the person's left, -1: right
};

/// Which planner a run uses (the thesis's comparison plus the baselines): social (Alg. .1–.3 with
/// the safety filter and crowd mode), shortest / Voronoi path followed blindly, reactive (PRR:
/// people as frozen obstacles), predictive (shortest path + the same safety filter without its
/// social terms), dwa (shortest path + a dynamic-window local planner, people as moving
/// obstacles), social_force (shortest path + the robot driven by the social-force model).
enum class PlannerKind { kSocial, kShortest, kVoronoi, kReactive, kPredictive, kDwa, kSocialForce };
const char* toString(PlannerKind k);
std::optional<PlannerKind> plannerKindFromString(const std::string& s);

/// The planner. Borrows the grid and structure (which may be updated between calls, e.g. by
/// updateStructureLocal) and copies the rules.
class SocialPlanner : public GlobalPlanner {
 public:
  SocialPlanner(const OccupancyGrid& grid, const Structure& structure, RuleSet rules);

  const char* name() const override { return "social"; }
  /// Algorithm .1 with Algorithm .3 in the loop: a smooth socially-aware path. Searches towards
  /// the goal use the cached cost field, so a replan with the same goal costs O(path); a
  /// deadline already expired on entry gives kTimeout without a path. When no path keeps C.3
  /// (every way to the goal crosses a passage narrower than d3) the plan is made with C.3 relaxed:
  /// kApproximate, relaxed_rules {"C3"}, a FailureRecord and a "c3_relaxed" event saying how many
  /// passages and the narrowest.
  PlanResult plan(const PlanRequest& req, const Deadline& deadline) override;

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
  /// When the last plan relaxed C.3, the distance is read off the field without the C.3 set.
  double distanceToGoal(const Vec2& p_M) const {
    return (last_relaxed_ ? field_relaxed_ : field_).costToGoal(grid_.cellAt(p_M));
  }
  /// Coarse-to-fine construction of the goal fields on large grids (CoarseToFineParams; on by
  /// default from 2 M cells). Drops the caches.
  void setCoarseToFine(const CoarseToFineParams& p) {
    field_.setCoarseToFine(p);
    field_relaxed_.setCoarseToFine(p);
  }
  /// Drops every cache (cost field, traversability): the next plan is a cold one.
  void invalidateCaches() {
    field_.invalidate();
    field_relaxed_.invalidate();
  }

 private:
  struct StaticState;
  PlanResult planWith(const PlanRequest& req, const Deadline& dl, bool relax_c3);
  bool staticPlan(const std::vector<Vec2>& fixed, StaticState& st, PlanResult& out, const Deadline& dl);
  std::vector<Vec2> smooth(const std::vector<Vec2>& milestones, const Vec2& v0) const;
  std::vector<Vec2> avoidanceMilestones(const Conflict& c, const std::vector<Vec2>& path,
                                        const std::vector<PersonState>& people, PlanResult& out);

  const OccupancyGrid& grid_;
  const Structure& structure_;
  RuleSet rules_;
  GridSearch search_;
  GoalCostField field_;
  GoalCostField field_relaxed_;  ///< without the C.3 blocked set (used only when C.3 is relaxed)
  bool last_relaxed_ = false;
  std::vector<std::uint8_t> c3_scratch_;  ///< capacity of StaticState::c3_blocked kept between plans
};

}  // namespace manava::navigation
