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
#include "manava/core/params.h"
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

struct TaskSpec {
  TaskType type = TaskType::kShow;
  PlaceType place = PlaceType::kHold;
  /// The affordance library task (data/affordance/tasks.yaml) whose candidate places the planner
  /// searches: its see / reach / hidden / harder constraints on both agents (Eq. 5.5).
  std::string places;
  perspective::Effort robot_see = perspective::Effort::kLimb;  ///< the performer's efforts in it
  perspective::Effort robot_reach = perspective::Effort::kLimb;
  double grow = 1.0;                    ///< cooperative: target maps grown by grow x longest side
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

/// Search of places and orientations (spec ch07 §3, original code values).
struct SearchParams {
  double orientation_step = deg2rad(40);  ///< Euler grid in space, 9^3 (get_placements_in_3D)
  double place_offset = 0.01;             ///< m above the support (get_placements_at_position)
  int max_places = 400;                   ///< places tried per effort step, best weight first

  template <class Self, class Visit>
  static void fields(Self& p, Visit&& v) {
    v("orientation_step", p.orientation_step, params::degrees(params::between(5, 180)));
    v("place_offset", p.place_offset, params::nonNegative());
    v("max_places", p.max_places, params::between(1, 100000));
  }
};

/// Arm motions (spec ch07 §2.8, original code values).
struct MotionParams {
  double approach = 0.10;         ///< m, pre-grasp and retreat offset along the approach
  double lift = 0.15;             ///< m, lift after grasping
  int planner_iterations = 3000;  ///< RRTConnect iterations per segment (the reproducible limit)
  double planner_ms = 3000;       ///< safety cap per segment
  double range = 0.6;             ///< rad, RRTConnect step
  double check_step = 0.02;       ///< rad, motion-check resolution
  double output_step = 0.05;      ///< rad, waypoint spacing of the trajectories
  double joint_speed = 0.6;       ///< rad/s for the time stamps

  template <class Self, class Visit>
  static void fields(Self& p, Visit&& v) {
    v("approach", p.approach, params::nonNegative());
    v("lift", p.lift, params::nonNegative());
    v("planner_iterations", p.planner_iterations, params::between(1, 10000000));
    v("planner_ms", p.planner_ms, params::positive());
    v("range", p.range, params::positive());
    v("check_step", p.check_step, params::positive());
    v("output_step", p.output_step, params::positive());
    v("joint_speed", p.joint_speed, params::positive());
  }
};

struct VisibilityParams {
  int samples = 160;  ///< surface points of the object, area-weighted, fixed seed

  template <class Self, class Visit>
  static void fields(Self& p, Visit&& v) {
    v("samples", p.samples, params::between(8, 100000));
  }
};

/// data/manipulation/planner.yaml, through the core params facility (core/params.h): strict keys
/// and ranges, the JSON echo of `manava plan --json` ("params").
struct PlannerParams {
  SearchParams search;
  IkParams ik;
  MotionParams motion;
  VisibilityParams visibility;

  template <class Self, class Visit>
  static void fields(Self& p, Visit&& v) {
    v("search", p.search);
    v("ik", p.ik);
    v("motion", p.motion);
    v("visibility", p.visibility);
  }
};

/// @throws InputError (file, line, key, expected, got).
TaskSet loadTaskSet(const std::filesystem::path& file, const perspective::EffortHierarchy& h);
/// Defaults overridden by the file (keys absent from it keep their defaults).
PlannerParams loadPlannerParams(const std::filesystem::path& file);
/// data/manipulation/{tasks,planner}.yaml, loaded once.
const TaskSet& defaultTaskSet();
const PlannerParams& defaultPlannerParams();

}  // namespace manava::manipulation
