// People who react to the robot, for fair evaluations (replayed people never yield, so every
// contact and every detour is the robot's alone), and pedestrians on building maps:
//  - YieldingReplayBehaviour: follows its recorded track but yields to the robot by social force
//    (steps aside, slows down, waits) and returns to the track; it knows its undisturbed motion,
//    so the simulator measures the robot's effect on it (deviation, delay, time stopped).
//  - clipTracksToFree: a recorded track placed on a building map is cut where it crosses blocked
//    or unknown cells and its free segments are kept (whole tracks used to be dropped).
//  - roomToRoomCrowd: a HuNavSim-like goal-driven crowd that walks a building map between its
//    rooms (social-force walkers through free-space waypoints).
#pragma once

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "manava/navigation/behaviours.h"
#include "manava/navigation/grid_map.h"
#include "manava/navigation/people.h"
#include "manava/navigation/simulator.h"
#include "manava/navigation/structure.h"

namespace manava::navigation {

/// How a replayed person yields (a social-force reaction around the recorded motion).
struct YieldParams {
  double robot_strength = 3.0;  ///< A of the robot term (SocialForceParams defaults), m/s²
  double robot_range_m = 0.4;   ///< B
  double robot_radius_m = 0.3;
  double return_gain = 1.5;     ///< 1/s²: spring back towards the track position
  double damping = 2.5;         ///< 1/s: damping of the sideways motion
  double max_offset_m = 1.5;    ///< never farther from the track than this
  double slow_gap_m = 1.2;      ///< the schedule slows when the robot blocks the way this close (gap)...
  double stop_gap_m = 0.4;      ///< ... and stops at this gap
  double pass_margin_m = 0.2;   ///< the robot blocks the way when nearer the walking line than both radii + this
  double block_range_m = 3.0;   ///< ... and at most this far ahead
  double side_step_mps2 = 2.0;  ///< sideways push while blocked: away from the robot (to the right when centred)
  double max_catch_up = 1.3;    ///< the schedule may run up to this fast to catch up afterwards

  /// data/navigation/people.yaml `yield:`; stop_gap_m <= slow_gap_m is PeopleParams::validate()'s.
  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("robot_strength", p.robot_strength, params::nonNegative());
    v("robot_range_m", p.robot_range_m, params::positive());
    v("robot_radius_m", p.robot_radius_m, params::positive());
    v("return_gain", p.return_gain, params::nonNegative());
    v("damping", p.damping, params::nonNegative());
    v("max_offset_m", p.max_offset_m, params::nonNegative());
    v("slow_gap_m", p.slow_gap_m, params::nonNegative());
    v("stop_gap_m", p.stop_gap_m, params::nonNegative());
    v("pass_margin_m", p.pass_margin_m, params::nonNegative());
    v("block_range_m", p.block_range_m, params::nonNegative());
    v("side_step_mps2", p.side_step_mps2, params::nonNegative());
    v("max_catch_up", p.max_catch_up, params::atLeast(1));
  }
};

/// The simulated people's models: data/navigation/people.yaml (every key optional).
struct PeopleParams {
  SocialForceParams social_force;
  YieldParams yield;

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("social_force", p.social_force);
    v("yield", p.yield);
  }
  /// params::validate plus stop_gap_m <= slow_gap_m.
  std::vector<std::string> validate() const;
};
/// @throws InputError (file, line, key) for unknown keys, bad values, stop_gap_m > slow_gap_m.
PeopleParams loadPeopleParams(const std::filesystem::path& path);
/// The bundled data/navigation/people.yaml (read once), or the built-in defaults when it is absent.
const PeopleParams& defaultPeopleParams();

class YieldingReplayBehaviour : public PersonBehaviour {
 public:
  YieldingReplayBehaviour(Track track, YieldParams params = {});
  void step(const WorldView& view, PersonState& self, Rng& rng) override;
  bool active(double t_s) const override { return t_s >= track_.start() && clock_s_ <= track_.end(); }
  bool reacts() const override { return true; }
  /// On the recorded path at the person's own (delayed) schedule: the deviation the simulator
  /// measures is then the sideways offset the robot caused, not the delay (reported apart).
  Vec2 undisturbedAt(double t_s) const override { return track_.positionAt(t_s - lag_s_); }
  double delayAt(double /*t_s*/) const override { return lag_s_; }

 private:
  Track track_;
  YieldParams params_;
  double clock_s_;              ///< the person's own position along the recorded schedule
  double lag_s_ = 0.0;          ///< simulated time minus clock_s_ after the last step
  Vec2 offset_ = Vec2::Zero();  ///< displacement from the track position
  Vec2 offset_v_ = Vec2::Zero();
};

/// Cuts each track where a sample lies on a blocked (occupied or unknown) cell, or off the map,
/// or where the straight step between samples crosses one; keeps every free run of at least
/// `min_samples` samples as its own track (ids: the original id * 100 + segment index).
struct ClipStats {
  int tracks_in = 0;
  int segments_out = 0;
  int tracks_dropped = 0;  ///< no free run long enough
  int samples_in = 0;
  int samples_kept = 0;
};
std::vector<Track> clipTracksToFree(const std::vector<Track>& tracks, const OccupancyGrid& map, int min_samples = 5,
                                    ClipStats* stats = nullptr);

/// A goal-driven crowd on a building map: `count` social-force walkers, each starting at a seeded
/// free point of one room and walking to another room through a free-space path (a plain A* at
/// the walker's radius), then to a third; rooms are the centres of the wide open areas (cells
/// whose clearance is a local maximum above `room_clearance_m`). Deterministic for a seed.
struct CrowdSpec {
  int count = 12;
  double room_clearance_m = 1.2;
  double speed_mps = 1.0;
  double min_room_gap_m = 3.0;  ///< room centres at least this far apart
};
struct CrowdWalker {
  PersonState initial;
  std::vector<Vec2> waypoints_M;
  double speed_mps = 1.0;
};
std::vector<CrowdWalker> roomToRoomCrowd(const OccupancyGrid& map, const Structure& structure, const CrowdSpec& spec,
                                         std::uint64_t seed);

}  // namespace manava::navigation
