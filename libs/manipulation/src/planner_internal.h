// Internals of the ch. 7 planner shared by planner.cpp (set-up, result) and stages.cpp (stages).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "manava/affordance/tasks.h"
#include "manava/core/random.h"
#include "manava/manipulation/arm_kinematics.h"
#include "manava/manipulation/motion.h"
#include "manava/manipulation/object_props.h"
#include "manava/manipulation/planner.h"
#include "work_scene.h"

namespace manava::manipulation {

/// A partial solution, filled in stage by stage.
struct Candidate {
  int step = -1;
  std::size_t cell = 0;
  Vec3 p = Vec3::Zero();
  EntityId support;
  int orientation = -1;  ///< index in the orientation list of this place (hold) or facet*yaws+yaw
  int facet = -1;
  Pose X_WO = Pose::Identity();
  int arm = -1;
  int grasp = -1;
  Eigen::VectorXd qa_place;  ///< arm joints at the place
  Eigen::VectorXd qa_retreat;
  double visibility = -1.0;
  std::vector<TrajectorySegment> carry;  ///< carry .. retreat
};

/// What picking with one grasp by one arm gives (cached per arm x grasp).
struct PickResult {
  std::string failure;  ///< empty on success
  Eigen::VectorXd qa_pre, qa_grasp, qa_lift;
  JointPath reach, approach, lift;
  bool reach_planned = false;  ///< the reach path is planned by the motion stage, once
};

/// How the object takes part in a configuration check.
struct ObjectMode {
  enum Kind { kIgnored, kObstacle, kAttached } kind = kIgnored;
  Pose X = Pose::Identity();     ///< obstacle: world pose; attached: pose in the tool frame
  std::vector<EntityId> ignore;  ///< attached: entities the held object may touch
};

/// Deterministic 64-bit mix (splitmix64) of the seed with a candidate's key, so a check's random
/// draws depend only on the candidate, not on how many checks ran before it.
std::uint64_t mixSeed(std::uint64_t seed, std::initializer_list<std::uint64_t> key);

struct PlannerContext {
  const perspective::PerspectiveEngine& engine;
  const world::Scene& scene;
  PlanRequest req;
  TaskSpec task;
  const TaskSet& tasks;
  const PlannerParams& params;
  Deadline deadline;
  WorkScene work;
  const world::Agent* robot = nullptr;
  const world::Agent* human = nullptr;
  ObjectProps props;
  SurfaceSamples samples;
  Pose X_WO0 = Pose::Identity();  ///< object's initial pose
  EntityId initial_support;
  Vec3 eye = Vec3::Zero();
  std::vector<ArmKinematics> arms;
  std::vector<std::vector<int>> arm_links;   ///< links checked for each arm (shoulder subtree)
  std::vector<std::vector<int>> hand_links;  ///< links of each hand (for the free-flying grasp test)
  std::vector<Pose> X_WL0;                   ///< robot link poses at the start configuration
  Pose X_WR = Pose::Identity();              ///< robot root link pose
  std::vector<double> reach_length;          ///< per arm, shoulder to tool (m)
  perspective::EffortCapLevels caps;
  /// Candidate places: the affordance layer's task evaluator (the caller's, when it grows by the
  /// task's factor, else one of our own) and the library task named by TaskSpec::places.
  std::unique_ptr<affordance::TaskEvaluator> own_evaluator;
  affordance::TaskEvaluator* evaluator = nullptr;
  const affordance::TaskSpec* place_task = nullptr;
  // caches
  std::vector<std::optional<std::vector<int>>> grasp_lists;  ///< per arm: grasps passing the context tests
  std::map<std::pair<int, int>, PickResult> picks;
  std::set<std::size_t> tested_cells;
  std::vector<std::vector<Pose>> hold_orientations;  ///< unused slot for future per-place caches

  PlannerContext(const perspective::PerspectiveEngine& e, const PlanRequest& r, const TaskSpec& t, const TaskSet& ts,
                 const PlannerParams& p, affordance::TaskEvaluator* shared);

  /// Full robot configuration with the arm's joints replaced.
  Eigen::VectorXd fullConfig(int arm, const Eigen::VectorXd& qa) const;
  std::vector<Pose> linkPoses(const Eigen::VectorXd& q) const;
  /// Tool (hand link) pose for grasp g on the object at X_WO.
  Pose toolPose(int g, const Pose& X_WO) const { return X_WO * props.X_OT[static_cast<std::size_t>(g)]; }
  /// The tool pose backed off by `d` along the grasp's approach (pre-grasp, retreat).
  Pose backedOff(int g, const Pose& X_WO, double d) const {
    const Vec3 a = approachAxis(X_WO * props.robot_grasps[static_cast<std::size_t>(g)].X_OG);
    return Eigen::Translation3d(-d * a) * toolPose(g, X_WO);
  }
  /// Why arm joints qa are invalid ("" when valid), with the object as `mode` says.
  std::string configInvalid(int arm, const Eigen::VectorXd& qa, const ObjectMode& mode);
  /// The same as a validity function for motion checks.
  StateValidity validity(int arm, const ObjectMode& mode);
  /// Moves the work scene's object unless it is already there.
  void putObject(const Pose& X_WO);
  Pose object_now = Pose::Identity();
  /// Collision-free IK: restarts until a solution is valid under `mode`. On failure `why` says
  /// "no IK for <what>" or, when solutions existed but none was free, "<what>: <last collision>".
  std::optional<Eigen::VectorXd> ik(int arm, const Pose& X_WT, const Eigen::VectorXd& seed, std::uint64_t key,
                                    const ObjectMode& mode, const std::string& what, std::string& why);
  TrajectorySegment segment(const std::string& name, bool holding, const JointPath& path) const;
};

/// Appends the stages of the task to `pipe` in the staged (or, for the reference, naive) order.
void buildStages(PlannerContext& ctx, Pipeline<Candidate>& pipe);

}  // namespace manava::manipulation
