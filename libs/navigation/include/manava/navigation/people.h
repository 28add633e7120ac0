// People as the planner and the simulator see them (spec ch06 §6, §8, §13): states, recorded
// tracks (CSV `frame,time_s,ped_id,x_m,y_m`) placed on a map, and groups.
#pragma once

#include <filesystem>
#include <vector>

#include "manava/core/math.h"
#include "manava/navigation/rules.h"

namespace manava::navigation {

/// A person at one instant, frame M. `facing_rad` is used when the person stands still.
struct PersonState {
  int id = 0;
  Vec2 p_M = Vec2::Zero();
  Vec2 v_M = Vec2::Zero();  ///< m/s
  double facing_rad = 0.0;
  double radius_m = 0.25;  ///< body disc
  /// Direction of motion when moving faster than `moving_mps`, else the facing direction.
  double heading(double moving_mps = 0.2) const;
  bool moving(double moving_mps = 0.2) const { return v_M.norm() >= moving_mps; }
  /// Linear prediction (thesis §6.2.5: extrapolate positions and speeds).
  Vec2 predict(double dt_s) const { return p_M + dt_s * v_M; }
  /// p_M expressed in this person's frame H (x forward, y left).
  Vec2 toLocal(const Vec2& q_M, double moving_mps = 0.2) const;
};

/// A recorded track: samples sorted by time, frame of the recording.
struct Track {
  int id = 0;
  std::vector<double> t_s;
  std::vector<Vec2> p;
  double start() const { return t_s.front(); }
  double end() const { return t_s.back(); }
  /// Linear interpolation inside [start, end]; clamps outside.
  Vec2 positionAt(double t) const;
  /// Finite-difference velocity at t (m/s).
  Vec2 velocityAt(double t) const;
};

/// Reads `frame,time_s,ped_id,x_m,y_m` (header required). @throws InputError with the line.
std::vector<Track> loadTracksCsv(const std::filesystem::path& path);

/// Places recorded tracks on a map: p_M = R(rotation) * p + offset; time t_M = t - time_offset.
struct TrackPlacement {
  Vec2 offset_M = Vec2::Zero();
  double rotation_rad = 0.0;
  double time_offset_s = 0.0;
};
std::vector<Track> placeTracks(const std::vector<Track>& tracks, const TrackPlacement& placement);
/// The tracks (of >= 3 samples) overlapping [t0, t0 + window_s], rotated by `rotation_rad` and
/// moved so that the centre of their bounding box lands on `centre_M`; time starts at t0.
std::vector<Track> placeTrackWindow(const std::vector<Track>& all, double t0, double window_s, const Vec2& centre_M,
                                    double rotation_rad);

/// A group (spec §8): members within personal distance of another with agreeing speed and heading.
struct PersonGroup {
  std::vector<int> members;  ///< indices into the people list
  Vec2 centre_M = Vec2::Zero();
  Vec2 v_M = Vec2::Zero();
  double heading_rad = 0.0;  ///< circular mean of member headings
  /// Regions enlarged by the spread (spec §8): fronts/backs by the farthest member distance,
  /// each side by the farthest lateral offset of a member on that side.
  RegionShape personal;
  RegionShape social;
  /// A virtual person standing for the group (centre, mean velocity, heading).
  PersonState asPerson() const;
};

/// Connected components of the "close and agreeing" relation with at least 2 members.
std::vector<PersonGroup> extractGroups(const std::vector<PersonState>& people, const GroupParams& gp,
                                       const ProximityParams& prox);

}  // namespace manava::navigation
