// Person behaviours for the simulator: scripted waypoints (unit scenarios), replayed real tracks
// (UCY CSV placed on a map) and a social-force walker that reacts to the robot.
#pragma once

#include <vector>

#include "manava/core/params.h"
#include "manava/navigation/simulator.h"

namespace manava::navigation {

/// Walks through waypoints at a constant speed, starting at `start_s`; stands at the last one
/// (or throughout, with a single waypoint). Does not react to the robot (scripted test human).
class ScriptedBehaviour : public PersonBehaviour {
 public:
  ScriptedBehaviour(std::vector<Vec2> waypoints_M, double speed_mps, double start_s = 0.0)
      : waypoints_(std::move(waypoints_M)), speed_(speed_mps), start_(start_s) {}
  void step(const WorldView& view, PersonState& self, Rng& rng) override;

 private:
  std::vector<Vec2> waypoints_;
  double speed_;
  double start_;
  std::size_t next_ = 1;
};

/// Replays a recorded track (already placed on the map, see placeTracks): present only during
/// its time span; the position is interpolated, the velocity is the track's finite difference.
class ReplayBehaviour : public PersonBehaviour {
 public:
  explicit ReplayBehaviour(Track track) : track_(std::move(track)) {}
  void step(const WorldView& view, PersonState& self, Rng& rng) override;
  bool active(double t_s) const override { return t_s >= track_.start() && t_s <= track_.end(); }

 private:
  Track track_;
};

/// Helbing-style social force (goal attraction, exponential repulsion from people, the robot and
/// walls), parameter defaults after PySocialForce/pedsim (anchors §1.5–1.6).
struct SocialForceParams {
  double desired_speed_mps = 1.0;
  double relaxation_s = 0.5;
  double person_strength = 2.1;  ///< A, m/s²
  double person_range_m = 0.3;   ///< B
  double robot_strength = 3.0;   ///< the explicit reaction-to-robot term
  double robot_range_m = 0.4;
  double wall_strength = 5.0;
  double wall_range_m = 0.15;
  double noise_mps2 = 0.05;  ///< small seeded random force
  double max_speed_factor = 1.3;

  /// data/navigation/people.yaml `social_force:`.
  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("desired_speed_mps", p.desired_speed_mps, params::positive());
    v("relaxation_s", p.relaxation_s, params::positive());
    v("person_strength", p.person_strength, params::nonNegative());
    v("person_range_m", p.person_range_m, params::positive());
    v("robot_strength", p.robot_strength, params::nonNegative());
    v("robot_range_m", p.robot_range_m, params::positive());
    v("wall_strength", p.wall_strength, params::nonNegative());
    v("wall_range_m", p.wall_range_m, params::positive());
    v("noise_mps2", p.noise_mps2, params::nonNegative());
    v("max_speed_factor", p.max_speed_factor, params::atLeast(1));
  }
};

class SocialForceBehaviour : public PersonBehaviour {
 public:
  SocialForceBehaviour(std::vector<Vec2> goals_M, SocialForceParams params = {})
      : goals_(std::move(goals_M)), params_(params) {}
  void step(const WorldView& view, PersonState& self, Rng& rng) override;

 private:
  std::vector<Vec2> goals_;
  SocialForceParams params_;
  std::size_t next_ = 0;
};

}  // namespace manava::navigation
