# Perspective engine parameters (PerspectiveParams, libs/perspective/include/manava/perspective/
# perspective_params.h, where each default cites its source). These are the defaults: a file given
# to `manava perspective --params FILE` may list only the keys it changes. Angles in degrees.
grid:
  sample_fraction: 0.5               # shape sampling step / cell; 0.5 keeps 3 cm thin objects (spec §3)
  support_normal_tolerance_deg: 5    # facets this close to horizontal are supports (§3.1)
max_view_distance_m: 3.0             # eye rays stop here: the 3 m sampling screen (§4.3.1.1)
see_light_threshold: 0.3             # light a cell must receive to count as seen (docs/perspective.md step 3)
see_cone_margin_cells: 2             # the light pass covers the view cones dilated by this many cells
eye_share_distance_m: 0.0001         # see-states with eyes this close share one visibility pass
lean_step_deg: 5                     # torso lean step (§4.5.1)
turn_step_deg: 5                     # torso turn step (ambiguity §7.9)
straight_head_tilt_deg: 30           # "head straight" looks 30° down (original code §6.1)
reach_scale: 1.0                     # x the arm's stretched length (ambiguity §7.8)
reach_windows:                       # shoulder yaw windows by model (original code §5)
  human: {back_deg: 120, front_deg: 60}
  jido: {back_deg: 150, front_deg: 120}
default_window: {back_deg: 90, front_deg: 60}   # HRP2, PR2 and other models
in_hand_distance_m: 0.02             # an object this close to a hand is in hand (§5.4.1)
displacement_step_m: 0.15            # displacement ring spacing (ambiguity §7.14)
displacement_min_radius_m: 0.3
displacement_max_candidates: 8
floor_cell_m: 0.1                    # floor grid for the displacement path search
agent_radius_m: 0.25                 # clearance on the floor grid
stand_up_clearance_m: 0.8            # floor free around the start (stepping off a sofa)
