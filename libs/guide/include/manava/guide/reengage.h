// Goal-oriented re-engagement (thesis §6.4.5–§6.4.7; spec ch06 §11.5–§11.9; the lost leave-taking
// page is replaced by the design in docs/guide.md): predict where the robot can meet the person,
// pick the intermediate goal P_IG, choose deviation points by a region decision tree around the
// meeting point, join them with a clamped cubic B-spline that starts with the robot's velocity
// and ends heading to P_IG, and classify the person's activity while deviating.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "manava/core/math.h"
#include "manava/guide/state_machine.h"
#include "manava/navigation/grid_search.h"
#include "manava/navigation/people.h"

namespace manava::guide {

/// The earliest intercept of the person's constant-velocity prediction (clipped at walls).
struct MeetingPoint {
  Vec2 p_M = Vec2::Zero();
  double heading_rad = 0.0;  ///< the person's heading there (facing when standing)
  double t_s = 0.0;          ///< predicted time of the meeting
  bool intercept = false;    ///< false: no intercept within the horizon (the horizon's end is used)
};

/// Person prediction h(t) = p + t·v, stopped where the straight motion would enter a wall
/// (clearance below `person_radius_m`).
std::vector<Vec2> predictPerson(const navigation::PersonState& person, const navigation::OccupancyGrid& grid,
                                const navigation::Structure& structure, double horizon_s, double step_s,
                                double person_radius_m = 0.3);

/// First t with L_R(t) / v_robot <= t, L_R the robot's free-path length to h(t) (straight when
/// free at the robot radius, else A*). `search` provides the grid and the A*.
MeetingPoint predictMeetingPoint(const navigation::PersonState& person, const Vec2& robot_M, double robot_speed_mps,
                                 navigation::GridSearch& search, const GuideParams& params, double robot_radius_m);

/// P_IG: the goal when visible from P_meet, else the farthest point of the route P_meet → goal
/// visible from P_meet. `route_M` is that route (any polyline from P_meet to the goal).
Vec2 intermediateGoal(const navigation::OccupancyGrid& grid, const Vec2& meet_M, const std::vector<Vec2>& route_M);

/// Regions around the meeting point, frame of the person's predicted heading at P_meet:
/// six 60° sectors, numbered 11–16 counter-clockwise from the front-left.
enum class Region { kFrontLeft = 11, kLeft = 12, kBackLeft = 13, kBackRight = 14, kRight = 15, kFrontRight = 16 };
const char* toString(Region r);
/// Sector of `q_M` seen from P_meet with heading `heading_rad` (front sectors split at 0°).
Region regionOf(const Vec2& meet_M, double heading_rad, const Vec2& q_M);

/// The decision tree's result: named points (P0 front, P1 left, P2 right, P3 exit) in order.
struct DeviationPlan {
  Region robot_region = Region::kBackLeft;
  Region goal_region = Region::kFrontLeft;
  int goal_side = 1;               ///< +1: P_IG on the person's left, -1: right
  std::vector<std::string> names;  ///< e.g. {"P1", "P3"}
  std::vector<Vec2> points_M;      ///< P_Dev, in order, frame M
  std::string rule;                ///< which branch of the tree decided
};

/// The region decision tree (docs/guide.md): pass on the P_IG side of the person through its
/// accompanying point; cross in front via P0 when the robot starts on the other side or both
/// are behind; end with P3, the exit toward P_IG. Points that are not free at the robot radius
/// are pulled toward P_meet, then dropped.
DeviationPlan deviationPoints(const Vec2& robot_M, const MeetingPoint& meet, const Vec2& intermediate_goal_M,
                              const GuideParams& params, const navigation::GridSearch& search, double robot_radius_m);

/// Clamped cubic B-spline interpolating `points` (chord-length parameters, knots at the interior
/// parameters) with end derivatives along `start_dir` and `end_dir` (normalized internally and
/// scaled by the total chord length). C² everywhere.
class ClampedBSpline {
 public:
  /// @throws std::invalid_argument for fewer than 2 points, repeated points or zero directions.
  ClampedBSpline(const std::vector<Vec2>& points, const Vec2& start_dir, const Vec2& end_dir);
  Vec2 position(double u) const;  ///< u ∈ [0, 1]
  Vec2 derivative(double u) const;
  std::vector<Vec2> sample(double step_m) const;  ///< about every step_m of chord length
  const std::vector<Vec2>& controlPoints() const { return ctrl_; }
  double chordLength() const { return length_; }

 private:
  int span(double u) const;
  std::vector<double> knots_;
  std::vector<Vec2> ctrl_;
  double length_ = 0.0;
};

/// The person's activity while the robot deviates (spec §11.9).
enum class ActivityCase { kBehind = 1, kInView = 2, kPassing = 3 };
enum class Activity { kSupportive, kSuspending };
const char* toString(Activity a);

struct ActivityInput {
  double d_context = 0.0;         ///< D (4-D) with the context variance set now
  double d_context_before = 0.0;  ///< … trend_window_s ago
  double d_passing = 0.0;         ///< D with the passing set
  double d_meeting = 0.0;         ///< 3-D distance of P_n_meet to P_meet now
  double d_meeting_before = 0.0;
  double robot_angle_rad = 0.0;   ///< Δθ of the robot in the person's frame
  double heading_diff_rad = 0.0;  ///< person heading − robot heading
  double lateral_m = 0.0;         ///< robot's lateral offset in the person's frame
  bool person_moving = false;
};

struct ActivityResult {
  ActivityCase which = ActivityCase::kBehind;
  Activity activity = Activity::kSupportive;
};

ActivityResult classifyActivity(const ActivityInput& in, const GuideParams& params);

/// 3-D distance of P(P_meet): (x, y, Δθ) of `q_M` about P_meet with its heading.
double meetingDistance(const MeetingPoint& meet, const Vec2& q_M, const VarianceSet& var);

}  // namespace manava::guide
