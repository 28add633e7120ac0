# Rule set of the socially-aware planner (thesis §6.2.2–6.2.3; spec ch06 §3 and §15).
# Every key is optional; the values here are the documented defaults. Distances in metres.
traffic_side: right        # right or left: mirrors S.1 (right half), S.2 and S.3 (pass/overtake on the person's left)
rules: {S1: true, S2: true, S3: true, S4: true, P1: true, P2: true, P3: true, C1: true, C2: true, C3: true}
robot:
  radius_m: 0.3            # disc footprint; d2 = radius + margin, d1 = d3 = 2 (radius + margin) (spec §3.3 INTERP)
  margin_m: 0.1
  nominal_speed_mps: 0.7   # inside the 0.5–1 m/s range the proximity numbers hold for (spec §3.2)
  max_speed_mps: 1.0
  max_accel_mps2: 1.0
  max_turn_rate_rps: 2.0
  max_reverse_speed_mps: 0.3   # the social robot may back off from a person walking at it; 0 forbids reversing
proximity:                 # semi-axes in the person frame (spec §3.2 table)
  intimate: {front_m: 0.45, back_m: 0.45, side_m: 0.45}
  personal: {front_m: 1.2, back_m: 0.5, side_m: 0.7}   # 1.2 m minimum social distance, 0.7 m lateral passing distance
  social:   {front_m: 3.5, back_m: 1.0, side_m: 1.5}   # 3.5 m maximum social distance in front
  side_span_deg: 100       # "slightly beyond 90 degrees" from the human axis
  front_cone_deg: 45       # front sector of Fig. 6.15 (entries here weigh W3/W4): +-45 degrees about the heading
groups:
  link_distance_m: 1.2
  max_speed_diff_mps: 0.3
  max_heading_diff_deg: 30
  moving_speed_mps: 0.2
structure:
  ic_angle_tolerance_deg: 20
  voronoi_min_angle_deg: 90
  ibl_spacing_m: 0.6
  narrow_width_m: 2.5
  corridor_min_length_m: 3.0
  corridor_parallel_deg: 15
  door_probe_m: 1.0
  corner_window_m: 0.25
  coarse_cell_m: 0.2         # coarse-to-fine search cell (a speed device, not in the thesis)
s1_fraction: 0.75          # middle of the right half of the IBL
s4_clearance_m: 1.2        # keep the personal-space front distance from occluding corners
pass_margin_m: 0.15
trigger_range_m: 8.0
prediction_horizon_s: 10.0
max_static_iterations: 6
max_dynamic_iterations: 6
weights:                   # W1..W10 of thesis Fig. 6.15 (a list of 10 in this order is also accepted)
  entry_side_narrow: 1           # W1  I: entering personal space at the side/back, narrow passage
  entry_side_open: 2             # W2  ... open space
  entry_front_narrow: 4          # W3  I: entering in front (front_cone_deg), narrow
  entry_front_open: 3            # W4  ... open
  surprise_moving: 3             # W5  II: appearing unseen inside personal space, person walking
  surprise_standing: 1           # W6  ... person standing
  wrong_side_behind_narrow: 4    # W7  III: overtaking on the wrong side, narrow
  wrong_side_behind_open: 3      # W8  ... open
  wrong_side_front_narrow: 2     # W9  III: head-on (or being overtaken) on the wrong side, narrow
  wrong_side_front_open: 1       # W10 ... open
encounter:                 # how a close encounter is classified by the relative heading (metrics, cost model)
  pass_within_deg: 45      # within this of opposite headings: a head-on pass
  overtake_within_deg: 45  # within this of equal headings: overtaking; in between: crossing
crowd:                     # crowd mode: space-time planning among many people (docs/navigation.md)
  enabled: true
  min_people: 4            # visible people within radius_m that switch it on
  exit_people: 2           # it switches off below this many
  radius_m: 4.0
  personal_front_cost_per_s: 4.5   # seconds of travel time worth one second in front of a person, in their personal space
  personal_side_cost_per_s: 3.0    # ... at their side or back
  intimate_cost_per_s: 12.0
  wrong_side_cost: 2.0             # a head-on pass or overtaking on the wrong side
  prediction_growth_mps: 0.3       # regions grow by this per second of prediction (walkers turn)
