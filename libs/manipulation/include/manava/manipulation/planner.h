// The human-aware manipulation planner of thesis ch. 7: show, give, make-accessible, hide,
// put-away and hide-away as one staged search over grasps x places x orientations, under the
// human's effort level (outer loop, least first), cheap and discriminative constraints first,
// IK, collision, robot-posed visibility and OMPL motion last (spec ch07 §2.3–2.5).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "manava/affordance/tasks.h"
#include "manava/core/ids.h"
#include "manava/core/status.h"
#include "manava/manipulation/object_props.h"
#include "manava/manipulation/params.h"
#include "manava/manipulation/pipeline.h"
#include "manava/perspective/perspective_engine.h"

namespace manava::manipulation {

struct PlanRequest {
  TaskType task = TaskType::kGive;
  EntityId object;
  AgentId performer;  ///< the robot
  AgentId target;     ///< the human
  /// Cap on the human's effort (both abilities); absent = the human's scene caps.
  std::optional<perspective::Effort> max_human_effort;
  double deadline_ms = 10000;
  std::uint64_t seed = 1;
  /// Reference order for the benchmark: the same checks, motion planning before the cheap filters.
  bool naive_order = false;
  /// Overrides the task's simultaneous-grasp constraint (the Fig. 7.14 d/e comparison).
  std::optional<bool> simultaneous_grasp;
};

/// A named piece of the plan's motion: arm joint waypoints with times (s from the segment start).
struct TrajectorySegment {
  std::string name;  ///< reach, grasp, lift, carry, hold | place, release, retreat
  bool holding = false;
  std::vector<Eigen::VectorXd> q;  ///< arm joints, in ArmSolution::joint_names order
  std::vector<double> t;
};

struct Plan {
  Outcome outcome;
  TaskType task = TaskType::kGive;
  int effort_step = -1;
  EffortStep human_effort;
  int arm = -1;
  std::string arm_side;
  std::vector<std::string> joint_names;  ///< the arm's joints
  std::vector<int> joint_q_index;        ///< their configuration indices
  affordance::Grasp grasp;               ///< the robot grasp (affordance layer), object frame
  int grasp_id = -1;                     ///< its index in the object database's grasp list
  Pose X_WO = Pose::Identity();          ///< object pose at the place
  EntityId support;                      ///< for put-down tasks
  int facet = -1;                        ///< resting facet at the place (put-down tasks)
  int initial_facet = -1;                ///< resting facet before the task
  Eigen::VectorXd q_grasp, q_place;      ///< full robot configurations
  std::vector<TrajectorySegment> trajectories;
  double visibility = -1.0;  ///< visible fraction from the target's eye at the final state
  std::vector<StageStats> stages;
  double ms = 0.0;
  std::string ik_solver;  ///< the IK solver that ran ("kdl-lma", "kdl-nr-jl")
  /// Best partial result when the search failed: the deepest stage a candidate passed.
  std::string partial_stage;
  std::optional<Vec3> partial_place;
};

/// Plans one task. The engine must have computed the maps of the scene it refers to (computeAll);
/// the scene itself is not modified. Bad requests give Status::kInvalidInput with the reason.
/// Candidate places come from the affordance layer's task evaluator: pass one built on the same
/// engine (placeEvaluator) to share its grown maps between plans; without one, each plan builds
/// its own.
Plan planTask(const perspective::PerspectiveEngine& engine, const PlanRequest& req,
              const TaskSet& tasks = defaultTaskSet(), const PlannerParams& params = defaultPlannerParams(),
              affordance::TaskEvaluator* places = nullptr);

/// An evaluator over `engine` with the planner's growth factors for `object`, to pass to planTask.
affordance::TaskEvaluator placeEvaluator(const perspective::PerspectiveEngine& engine, EntityId object,
                                         const TaskSet& tasks = defaultTaskSet());

/// Moves the object of a successful put-down plan to its place in `scene` (to sequence tasks, B7).
void applyPlan(world::Scene& scene, const PlanRequest& req, const Plan& plan);

}  // namespace manava::manipulation
