// A deterministic, time-stepped world for navigation experiments (spec ch06 §10.3, §14):
// a unicycle robot driven by a RobotController, people driven by PersonBehaviours (scripted,
// replayed real tracks, social force), hidden obstacles discovered on the way. The guide layer
// reuses it by plugging its own RobotController and a PersonBehaviour for the guided person.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "manava/core/random.h"
#include "manava/navigation/grid_map.h"
#include "manava/navigation/people.h"
#include "manava/navigation/rules.h"
#include "manava/navigation/structure.h"

namespace manava::navigation {

/// Robot state, frame M. v: forward speed (m/s), w: turn rate (rad/s).
struct RobotState {
  Vec2 p_M = Vec2::Zero();
  double theta_rad = 0.0;
  double v_mps = 0.0;
  double w_rps = 0.0;
  Vec2 velocity() const { return v_mps * Vec2(std::cos(theta_rad), std::sin(theta_rad)); }
};

/// Unicycle command; the simulator clamps it to the robot's speed, acceleration and turn limits.
struct RobotCommand {
  double v_mps = 0.0;
  double w_rps = 0.0;
};

/// One event of a run (planner events, detections, collisions), for JSON and metrics.
struct SimEvent {
  double t_s = 0.0;
  std::string type;  ///< replan, side_chosen, wait, obstacle_detected, collision, goal_reached …
  std::string reason;
  int person = -1;
  std::string side;
  double distance_m = 0.0;
};

/// Read-only view of the world handed to behaviours and controllers each step.
struct WorldView {
  double t_s = 0.0;
  double dt_s = 0.1;
  const OccupancyGrid& known_map;  ///< the robot's map (includes discovered obstacles)
  const Structure& structure;      ///< structure of known_map
  const OccupancyGrid& true_map;   ///< ground truth, for people and collisions
  const RobotState& robot;
  std::span<const PersonState> people;    ///< every active person, true state
  std::span<const std::uint8_t> visible;  ///< per person: seen by the robot this step
  bool map_changed = false;               ///< an obstacle was discovered this step
};

/// Moves one person. Implementations: ScriptedBehaviour, ReplayBehaviour, SocialForceBehaviour;
/// the guide layer adds its guided-person behaviour through this interface.
class PersonBehaviour {
 public:
  virtual ~PersonBehaviour() = default;
  /// Advances `self` by view.dt_s (position, velocity, facing). `rng` is the simulation's.
  virtual void step(const WorldView& view, PersonState& self, Rng& rng) = 0;
  /// Whether the person is in the scene at time t (replayed tracks appear and leave).
  virtual bool active(double /*t_s*/) const { return true; }
  /// True for behaviours that react to the robot and know their undisturbed motion (a yielding
  /// replay): the simulator then records how far the robot pushed them off it.
  virtual bool reacts() const { return false; }
  /// Where the person would be at time t without the robot (reacting behaviours only).
  virtual Vec2 undisturbedAt(double /*t_s*/) const { return Vec2::Zero(); }
  /// Schedule lag at time t: how far behind the undisturbed motion the person is (s).
  virtual double delayAt(double /*t_s*/) const { return 0.0; }
};

/// The robot's effect on one person over a run (zero for people who do not react).
struct PersonEffect {
  bool reacts = false;
  double mean_deviation_m = 0.0;  ///< mean distance from the undisturbed position while active
  double delay_s = 0.0;           ///< schedule lag when last active
  double stopped_s = 0.0;         ///< time slower than 0.1 m/s while the undisturbed motion moved
};

/// Drives the robot. Controllers own their planners and report events and planning times.
class RobotController {
 public:
  virtual ~RobotController() = default;
  /// Called once before the first step.
  virtual void reset(const WorldView& view, const Vec2& goal_M) = 0;
  /// The command for this step; may append events (with view.t_s).
  virtual RobotCommand control(const WorldView& view, std::vector<SimEvent>& events) = 0;
  /// Wall-clock milliseconds of each planning call so far.
  virtual const std::vector<double>& planTimesMs() const = 0;
  /// The path currently followed (for SVG), frame M.
  virtual const std::vector<Vec2>& currentPath() const = 0;
  /// True when the controller cannot go on (no path to the goal exists): the run ends there,
  /// unsuccessful, instead of idling until max_time_s.
  virtual bool gaveUp() const { return false; }
};

/// Simulation settings. Deterministic: equal settings, people and seed give equal runs.
struct SimConfig {
  double dt_s = 0.1;
  double max_time_s = 90.0;
  double goal_tolerance_m = 0.3;
  double sensing_range_m = 10.0;  ///< robot sees people and obstacles this far, with line of sight
  std::uint64_t seed = 1;
};

/// A recorded sample of the robot or a person.
struct TrajectorySample {
  double t_s = 0.0;
  Vec2 p_M = Vec2::Zero();
  Vec2 v_M = Vec2::Zero();
  double heading_rad = 0.0;
  bool active = true;
};

/// Everything a run produced.
struct SimResult {
  bool success = false;
  double time_s = 0.0;
  std::vector<TrajectorySample> robot;
  std::vector<int> person_ids;
  std::vector<double> person_radii;
  std::vector<std::vector<TrajectorySample>> people;  ///< per person, one sample per step
  std::vector<PersonEffect> people_effect;            ///< per person
  std::vector<SimEvent> events;
  std::vector<double> plan_ms;
  std::vector<Vec2> last_path_M;
};

/// The world. Owns copies of the maps; the robot knows `known` (hidden obstacles are only in the
/// truth until seen, then added to the known map with a local structure update, spec §7).
class Simulation {
 public:
  Simulation(OccupancyGrid map, const RuleSet& rules, SimConfig config = {});

  /// Adds a person with its behaviour; returns its index.
  int addPerson(PersonState initial, std::unique_ptr<PersonBehaviour> behaviour);
  /// An obstacle disc present in the world but not in the robot's map.
  void addHiddenObstacle(const Vec2& centre_M, double radius_m);
  void setRobot(const RobotState& start, const Vec2& goal_M);

  /// Runs until the goal is reached or max_time_s.
  SimResult run(RobotController& controller);
  /// One step (for callers that interleave their own logic, e.g. the guide layer). Returns
  /// false once finished. Call begin() first.
  void begin(RobotController& controller);
  bool step(RobotController& controller);
  SimResult result() const;

  const OccupancyGrid& knownMap() const { return known_; }
  const Structure& structure() const { return structure_; }
  const RobotState& robot() const { return robot_; }
  const std::vector<PersonState>& people() const { return people_; }
  double time() const { return t_; }
  const RuleSet& rules() const { return rules_; }

 private:
  WorldView view(bool changed) const;
  bool discoverObstacles();
  void updateVisibility();
  void integrate(const RobotCommand& cmd);
  void record();

  OccupancyGrid truth_;
  OccupancyGrid known_;
  Structure structure_;
  RuleSet rules_;
  SimConfig config_;
  Rng rng_;
  RobotState robot_;
  Vec2 goal_ = Vec2::Zero();
  double t_ = 0.0;
  bool done_ = false;
  bool success_ = false;
  bool changed_ = false;
  std::vector<PersonState> people_;
  std::vector<std::unique_ptr<PersonBehaviour>> behaviours_;
  std::vector<std::uint8_t> active_;
  std::vector<std::uint8_t> visible_;
  std::vector<Cell> hidden_cells_;
  SimResult log_;
  std::vector<int> effect_samples_;  ///< per person: samples summed into people_effect deviation
  RobotController* controller_ = nullptr;
};

/// True when the straight segment a–b crosses no blocked cell of `grid` (line of sight).
bool lineOfSight(const OccupancyGrid& grid, const Vec2& a_M, const Vec2& b_M);

}  // namespace manava::navigation
