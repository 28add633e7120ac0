# Controller settings of the navigation layer (ControllerParams, libs/navigation/controllers.h):
# every key at its default. `manava navigate --params FILE` and `manava bench navigation --params
# FILE` read a file like this one; keys left out keep these values, unknown keys and values out of
# range are errors (file, line, key). The thesis gives none of these numbers (spec ch06 §15 GAP):
# they are the engineering defaults documented in docs/navigation.md; angles are in degrees.
check_period_s: 0.2            # how often the path is checked against people
min_replan_interval_s: 0.5
tracker:                       # pure pursuit (PathTracker)
  lookahead_m: 0.5
  turn_gain: 2.5
  turn_in_place_deg: 57.29577951308232   # 1 rad
  slow_down_m: 0.6
  min_speed_fraction: 0.2
  progress_window: 60
deviation_replan_m: 0.6
reactive_horizon_s: 4.0        # PRR (spec §10.3): look-ahead for point collisions
reactive_collision_margin_m: 0.1
safety_stop_margin_m: 0.1      # robots without a local planner: stop for a body this close ahead
plan_deadline_s: 0.5
shortest:
  wall_margin_m: 0.15          # baselines keep this off the walls where the map allows
dwa:                           # DWA baseline (Fox, Burgard and Thrun 1997)
  window_s: 0.5
  horizon_s: 2.0
  rollout_dt_s: 0.1
  speed_samples: 7
  turn_samples: 11
  heading_weight: 1.0
  clearance_weight: 0.6
  velocity_weight: 0.4
  clearance_cap_m: 1.5
  contact_gap_m: 0.1
  people_range_m: 6.0
social_force:                  # social-force robot baseline (Helbing and Molnár 1995)
  relaxation_s: 0.5
  person_strength: 2.1
  person_range_m: 0.3
  wall_strength: 5.0
  wall_range_m: 0.15
  turn_gain: 2.5
  people_range_m: 5.0
carrot_m: 1.5
safety:                        # SafetyFilter (social: with social terms; predictive: without)
  enabled: true
  activation_gap_m: 5.0
  horizon_s: 3.0
  wall_horizon_s: 1.0
  rollout_dt_s: 0.1
  contact_gap_m: 0.1
  comfort_gap_m: 0.6
  speed_samples: 6
  turn_samples: 9
  reverse_speed_mps: 0.3
  turn_weight: 0.3
  gap_weight: 3.0
  closing_speed_mps: 0.1
  social: true
  entry_discount: 0.5
  inside_cost_per_s: 2.0
  wrong_side_weight: 1.0
  side_step_turn_s: 0.8
  progress_weight: 1.0
  carrot_m: 2.0
crowd:                         # crowd mode of the social robot (when: rules.yaml `crowd:`)
  replan_s: 0.3
  planner:                     # CrowdPlanner (speeds_mps 0.35, 0.7, 1.0 are not read from files yet)
    step_s: 0.5
    horizon_s: 6.0
    headings: 16
    max_turn_deg: 91.67324722093171      # 1.6 rad
    cell_m: 0.2
    window_m: 8.0
    people_range_m: 10.0
    turn_cost_per_rad: 0.15
    distance_cost_per_m: 0.0
    retreat_cost_per_m: 0.0
    uncertainty_discount: 0.5
    contact_gap_m: 0.25
    heuristic_weight: 1.0
    max_expansions: 6000
