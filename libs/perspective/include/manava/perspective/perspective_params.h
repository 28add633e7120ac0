// Parameters of the perspective engine, with their sources (spec ch04-05 §4, §7 and
// original_code_parameters.md). Plain aggregate; one field list (fields()) drives the YAML reader
// (data/perspective/params.yaml), the JSON echo and validate() (core/params.h, docs/params.md).
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "manava/core/math.h"
#include "manava/core/params.h"
#include "manava/perspective/workspace_grid.h"

namespace manava::perspective {

/// Shoulder direction window for reach, as yaw relative to the agent's base heading (+ = left).
/// For the right hand, directions from -back to +front are reachable; the left hand is mirrored.
struct ReachWindow {
  double back_rad = deg2rad(90);   ///< outward / backward extent
  double front_rad = deg2rad(60);  ///< across the front extent

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    v("back_deg", p.back_rad, params::degrees(params::between(0, 180)));
    v("front_deg", p.front_rad, params::degrees(params::between(0, 180)));
  }
};

struct PerspectiveParams {
  GridParams grid;
  /// Rays from the eye stop after this distance: the sampling screen of §4.3.1.1 at 3.0 m
  /// (original_code_parameters.md §4).
  double max_view_distance = 3.0;
  /// Light (0..1) a cell must receive to count as seen in the place maps: visibility is propagated
  /// outward from the eye cell by cell (visibility.cpp); 0.5 would put the shadow edge on the
  /// voxels' silhouette, but voxels over-cover the shapes by up to a cell, so a lower value brings
  /// the edge back towards the shapes' (0.3: best agreement with the exact reference, issue 9).
  double see_light_threshold = 0.3;
  /// The visibility propagation covers the cells within this many cells of a see-state's view
  /// cone (light from farther out counts as unoccluded): 0 would let shadows cast from just
  /// outside the cone's edge go missing; the propagation's cost grows with it (issue 9).
  double see_cone_margin_cells = 2;
  /// See-states whose eye points lie closer than this share one visibility propagation (gaze only
  /// changes which cells fall in each state's field of view).
  double eye_share_distance = 1e-4;
  /// Torso lean step: 5° (thesis §4.5.1); lean stops at upper-torso collision or the joint limit.
  double lean_step_rad = deg2rad(5.0);
  /// Torso turn step: 5°, the lean step reused (ambiguity §7.9); reach takes the union of steps.
  double turn_step_rad = deg2rad(5.0);
  /// Head tilt (+ down) of the "head straight" state: 30° down (original_code_parameters.md §6.1).
  double straight_head_tilt_rad = deg2rad(30.0);
  /// Reach radius = the arm's stretched shoulder→palm length from the model (ambiguity §7.8),
  /// times this factor.
  double reach_scale = 1.0;
  /// Yaw windows by model: "human" and robot model names; others use default_window
  /// (original_code_parameters.md §5: human 120/60, JIDO 150/120, HRP2/PR2 90/60).
  std::map<std::string, ReachWindow> reach_windows = {{"human", {deg2rad(120), deg2rad(60)}},
                                                      {"jido", {deg2rad(150), deg2rad(120)}}};
  ReachWindow default_window;
  /// An object within this distance of a hand counts as in hand: reach No_Effort (§5.4.1, ~2 cm).
  double in_hand_distance = 0.02;

  /// Displacement (§4.5.1.1): rings around the object out to arm + torso-to-shoulder length,
  /// radial and arc step one cell each at least `displacement_step` (ambiguity §7.14).
  double displacement_step = 0.15;
  double displacement_min_radius = 0.3;
  int displacement_max_candidates = 8;  ///< ranked candidates kept
  double floor_cell = 0.1;              ///< floor grid cell for the path search (m)
  double agent_radius = 0.25;           ///< clearance on the floor grid (m)
  /// Around its start the agent may step off what it sits on (a sofa): floor cells within this
  /// distance of the start are free (m).
  double stand_up_clearance = 0.8;

  /// Empty when valid; otherwise one message per bad field.
  std::vector<std::string> validate() const;

  template <class Self, class V>
  static void fields(Self& p, V&& v) {
    using namespace params;
    v("grid", p.grid);
    v("max_view_distance_m", p.max_view_distance, positive());
    v("see_light_threshold", p.see_light_threshold, range(0, 1, true));
    v("see_cone_margin_cells", p.see_cone_margin_cells, range(0, 100));
    v("eye_share_distance_m", p.eye_share_distance, nonNegative());
    v("lean_step_deg", p.lean_step_rad, degrees(range(0, 45, true)));
    v("turn_step_deg", p.turn_step_rad, degrees(range(0, 45, true)));
    v("straight_head_tilt_deg", p.straight_head_tilt_rad, degrees(between(-90, 90)));
    v("reach_scale", p.reach_scale, range(0, 2, true));
    v("reach_windows", p.reach_windows);
    v("default_window", p.default_window);
    v("in_hand_distance_m", p.in_hand_distance, nonNegative());
    v("displacement_step_m", p.displacement_step, positive());
    v("displacement_min_radius_m", p.displacement_min_radius, nonNegative());
    v("displacement_max_candidates", p.displacement_max_candidates, atLeast(1));
    v("floor_cell_m", p.floor_cell, positive());
    v("agent_radius_m", p.agent_radius, nonNegative());
    v("stand_up_clearance_m", p.stand_up_clearance, nonNegative());
  }
};

/// The defaults overridden by a YAML file (keys of data/perspective/params.yaml; absent keys keep
/// their defaults). @throws InputError with file, line, key, expected, got.
PerspectiveParams loadPerspectiveParams(const std::filesystem::path& path);

}  // namespace manava::perspective
