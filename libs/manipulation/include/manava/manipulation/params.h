// Parameters of the manipulation planner as data: the per-task constraint sets
// (data/manipulation/tasks.yaml, spec ch07 §2.9) and the search, IK, motion, visibility and hand
// parameters (data/manipulation/planner.yaml, spec ch07 §3). Strict readers: unknown keys and
// out-of-range values throw InputError with file, line and key.
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "manava/core/math.h"
#include "manava/manipulation/arm_kinematics.h"
#include "manava/perspective/effort.h"

namespace manava::manipulation {

enum class TaskType : std::uint8_t { kShow, kGive, kMakeAccessible, kHide, kPutAway, kHideAway };
inline constexpr std::array<TaskType, 6> kAllTasks = {TaskType::kShow, TaskType::kGive,    TaskType::kMakeAccessible,
                                                      TaskType::kHide, TaskType::kPutAway, TaskType::kHideAway};
/// "show", "give", "make-accessible", "hide", "put-away", "hide-away".
const char* taskName(TaskType t);
std::optional<TaskType> taskFromName(const std::string& name);

enum class PlaceType : std::uint8_t { kHold, kSupport };
/// How a task constrains one ability of the target at a candidate place.
enum class AbilityRule : std::uint8_t { kIgnore, kRequired, kForbidden, kHarder };

struct TaskSpec {
  TaskType type = TaskType::kShow;
  PlaceType place = PlaceType::kHold;
  AbilityRule human_see = AbilityRule::kRequired;
  AbilityRule human_reach = AbilityRule::kIgnore;
  perspective::Effort hidden_at = perspective::Effort::kLimb;  ///< level of the forbidden rules
  perspective::Effort robot_see = perspective::Effort::kLimb;
  perspective::Effort robot_reach = perspective::Effort::kLimb;
  double grow = 1.0;                    ///< target maps grown by grow x longest side
  std::optional<double> front_tol;      ///< rad; object front toward the target's eye
  std::optional<double> top_tol;        ///< rad; object top within this of vertical
  std::optional<double> wrist_tol;      ///< rad; gripper approach toward the target's eye
  bool simultaneous_grasp = false;      ///< Eq. 7.5
  double vis_min = 0.0, vis_max = 1.0;  ///< accepted visible fraction
  bool weight_near_target = true;       ///< else: near the object's current position
};

/// One step of the outer effort loop.
struct EffortStep {
  perspective::Effort see = perspective::Effort::kNone;
  perspective::Effort reach = perspective::Effort::kLimb;
};

struct TaskSet {
  std::vector<EffortStep> schedule;
  std::map<TaskType, TaskSpec> tasks;
  const TaskSpec& at(TaskType t) const { return tasks.at(t); }
};

struct PlannerParams {
  // search
  double orientation_step = deg2rad(40);
  double place_offset = 0.01;
  int max_places = 400;
  // ik
  int ik_restarts = 12;
  int ik_iterations = 150;
  double ik_tolerance = 0.002;
  double ik_budget_ms = 15;
  IkSolverKind ik_solver = IkSolverKind::kLma;
  // motion
  double approach = 0.10;
  double lift = 0.15;
  int planner_iterations = 3000;
  double planner_ms = 1000;
  double range = 0.6;
  double check_step = 0.02;
  double output_step = 0.05;
  double joint_speed = 0.6;
  // visibility
  int vis_samples = 160;
};

/// @throws InputError (file, line, key, expected, got).
TaskSet loadTaskSet(const std::filesystem::path& file, const perspective::EffortHierarchy& h);
PlannerParams loadPlannerParams(const std::filesystem::path& file);
/// data/manipulation/{tasks,planner}.yaml, loaded once.
const TaskSet& defaultTaskSet();
const PlannerParams& defaultPlannerParams();

}  // namespace manava::manipulation
