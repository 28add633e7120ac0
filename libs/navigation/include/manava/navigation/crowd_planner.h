// Receding-horizon space–time search for the social robot inside a crowd. The thesis planner
// (Algorithms .1–.3) adds one milestone per conflicting person, which is the right tool for a
// few people but flips between detours when a dozen walkers surround the robot and none of them
// reacts. Here the robot searches (x, y, t) a few seconds ahead against every person's linear
// prediction, so waiting for a gap, stepping aside for a walker and going around a cluster are
// all just paths; the cost is time plus the discomfort each step would cause (spec §10.3 I–III).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "manava/core/deadline.h"
#include "manava/core/params.h"
#include "manava/core/status.h"
#include "manava/navigation/global_planner.h"
#include "manava/navigation/people.h"
#include "manava/navigation/rules.h"
#include "manava/navigation/social_cost.h"
#include "manava/navigation/structure.h"

namespace manava::navigation {

/// Resolution and limits of the space–time search. What people cost is data:
/// RuleSet::crowd (data/navigation/rules.yaml, `crowd:`); costs are in seconds of travel time.
struct CrowdPlannerParams {
  double step_s = 0.5;                             ///< time per search step (one layer)
  double horizon_s = 6.0;                          ///< search depth
  std::vector<double> speeds_mps{0.35, 0.7, 1.0};  ///< move speeds per step (plus waiting)
  int headings = 16;                               ///< move directions per step
  double max_turn_rad = 1.6;                       ///< largest heading change of one step while moving
  double cell_m = 0.2;                             ///< duplicate detection: one node per cell and layer
  double window_m = 8.0;                           ///< half-size of the searched square around the robot
  double people_range_m = 10.0;                    ///< people farther than this are ignored
  double turn_cost_per_rad = 0.15;
  double distance_cost_per_m = 0.0;   ///< per metre driven (on top of time): shorter detours
  double retreat_cost_per_m = 0.0;    ///< per metre a step adds to the distance to go (0: fleeing a walker is fine)
  double uncertainty_discount = 0.5;  ///< people costs at the horizon weigh (1 - this)
  double contact_gap_m = 0.25;        ///< body gap below which a step collides (a margin: walkers turn)
  double heuristic_weight = 1.0;      ///< > 1: weighted A*, fewer expansions, paths within this factor
  int max_expansions = 6000;

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    // speeds_mps (a list) is not in the field list yet: params.h reads scalars, structs and maps.
    using namespace params;
    v("step_s", p.step_s, between(0.05, 5.0));
    v("horizon_s", p.horizon_s, positive());
    v("headings", p.headings, between(4, 64));
    v("max_turn_deg", p.max_turn_rad, degrees(between(1, 180)));
    v("cell_m", p.cell_m, between(0.02, 2.0));
    v("window_m", p.window_m, positive());
    v("people_range_m", p.people_range_m, positive());
    v("turn_cost_per_rad", p.turn_cost_per_rad, nonNegative());
    v("distance_cost_per_m", p.distance_cost_per_m, nonNegative());
    v("retreat_cost_per_m", p.retreat_cost_per_m, nonNegative());
    v("uncertainty_discount", p.uncertainty_discount, fraction());
    v("contact_gap_m", p.contact_gap_m, nonNegative());
    v("heuristic_weight", p.heuristic_weight, atLeast(1.0));
    v("max_expansions", p.max_expansions, between(1, 10000000));
  }
};

/// A space–time path: positions at t = 0, step_s, 2 step_s, … (the first is the start).
struct CrowdPlan {
  /// exact: the search reached its horizon or the goal; approximate: stopped by its expansion
  /// budget or the deadline with a partial path (the best node of the deepest layer reached);
  /// timeout: the deadline passed before any step; infeasible: every step from the start collides.
  Status status = Status::kInfeasible;
  std::vector<FailureRecord> failures;
  bool ok() const { return hasSolution(status); }
  std::vector<Vec2> p_M;
  std::vector<double> t_s;
  double cost = 0.0;
  int expansions = 0;
  double plan_ms = 0.0;
  /// Velocity of the first step (zero when it waits).
  Vec2 firstVelocity() const;
};

/// The search. Borrows grid and structure; not thread-safe (its scratch is reused, so a call
/// allocates nothing once warm). Deterministic: equal inputs give equal plans.
class CrowdPlanner : public GlobalPlanner {
 public:
  CrowdPlanner(const OccupancyGrid& grid, const Structure& structure, const RuleSet& rules,
               CrowdPlannerParams params = {});

  const char* name() const override { return "crowd"; }
  /// The GlobalPlanner form: from the request's start (heading start_heading_rad, speed |start
  /// velocity|) towards its goal by straight-line distance to go; the space–time path sampled
  /// densely. Endpoints are checked first (checkEndpoints).
  PlanResult plan(const PlanRequest& req, const Deadline& deadline) override;

  /// Lower bound of the remaining travel distance (metres) from a point; +inf where unreachable.
  using DistanceToGo = std::function<double(const Vec2&)>;

  /// Best space–time path from the robot (position, heading, speed) to the horizon or the goal.
  /// `people` as tracked now. On an expired deadline the best node found so far is returned.
  CrowdPlan plan(const Vec2& start_M, double heading_rad, double speed_mps, const std::vector<PersonState>& people,
                 const DistanceToGo& to_go, const Deadline& deadline);

  const CrowdPlannerParams& params() const { return params_; }

 private:
  struct Node {
    Vec2 p;
    double g;
    double f;
    double heading;
    float speed;
    int layer;
    int parent;
  };
  struct Person {
    Vec2 p, v;
    double radius, cos_h, sin_h;
    bool moving;
    double heading;
  };
  /// Filters the people, predicts them at every sub-step, resets the slots; returns the layers.
  int prepare(const Vec2& start_M, const std::vector<PersonState>& people);
  /// Heap order: larger f is worse; at equal f the shallower layer, then the later node.
  bool worse(int a, int b) const;
  /// Adds a child of node `parent` unless its slot holds a node at least as cheap.
  void push(int parent, const Vec2& p, double heading, double speed, double extra, const DistanceToGo& to_go);
  /// Children of node i: waiting, and every admissible (direction, speed).
  void expand(int i, const DistanceToGo& to_go);
  /// People cost of moving from a to b during the step after `layer`; < 0 means a collision.
  double stepCost(const Vec2& a, const Vec2& b, int layer, double heading) const;
  int slot(const Vec2& p, int layer) const;

  const OccupancyGrid& grid_;
  const Structure& structure_;
  RuleSet rules_;
  CrowdPlannerParams params_;
  SocialCostModel model_;  ///< the people-cost rule shared with the safety filter and the metrics
  // Scratch, reused between calls.
  std::vector<Person> people_;
  std::vector<Vec2> predicted_;    ///< [sub-step][person] linear predictions
  std::vector<std::size_t> near_;  ///< people that matter to the node being expanded
  double v_top_ = 1.0;             ///< top speed of the call (heuristic: distance to go at this speed)
  double reach_m_ = 0.0;           ///< farthest any region of a person reaches (plus the robot radius)
  std::vector<Node> nodes_;
  std::vector<int> open_;
  std::vector<double> best_g_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t generation_ = 0;
  Vec2 origin_ = Vec2::Zero();
  int side_cells_ = 0;
};

}  // namespace manava::navigation
