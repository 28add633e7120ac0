# The social robot guide: belief variance sets, decision thresholds and the state machine
# (docs/guide.md explains every entry). Variances are (σx², σy², σΔθ², σs²) in m², m², rad², (m/s)²,
# σx along the person's axis. Thresholds are "top p %" masses of the 4-D Gaussian (χ² quantiles
# are computed from them: 0.35 → 2.470, 0.45 → 3.047, 0.50 → 3.357, 0.55 → 3.687; 3-D 0.30 → 1.424).
variances:
  mentor:  {var_x: 3.5, var_y: 1.75, var_angle: 2.0943951, var_speed: 1.0}   # thesis: (3.5, 1.75, 2π/3, 1)
  narrow:  {var_x: 3.5, var_y: 1.75, var_angle: 3.1415927, var_speed: 1.0}   # thesis: σΔθ² = π
  resume:  {var_x: 3.5, var_y: 1.75, var_angle: 1.5707963, var_speed: 0.5}   # thesis: (π/2, 0.5)
  passing: {var_x: 2.5, var_y: 1.25, var_angle: 2.6179939, var_speed: 1.0}   # thesis σΔθ² = 5π/6; distances tightened (ours)
  meeting: {var_x: 3.5, var_y: 1.75, var_angle: 2.0943951}                   # P(P_meet), 3-D (ours, spec §11.9)
thresholds:
  keep_mass: 0.35      # keep speed inside the top 35 %
  wait_mass: 0.45      # slow proportionally up to 45 %, stop (wait) beyond; resume below
  deviate_mass: 0.50   # never deviate inside the top 50 % (thesis: 3.36)
  passing_mass: 0.55   # Case III supportive inside 55 %
  meeting_mass: 0.30   # Case I supportive inside 30 % (3-D)
speeds:
  nominal_mps: 0.7     # guiding speed
  deviate_mps: 0.9     # human-reaching part of a deviation
  fetch_mps: 0.45      # after the last deviation point (human-fetching)
  stop_fraction: 0.1   # slow → wait once the belief scale is below 10 % of nominal
perception:
  moving_mps: 0.2          # a person slower than this is standing (a pause, not leave-taking)
  closing_mps: 0.15        # approaching the robot faster than this = coming back, not leaving
  narrow_clearance_m: 1.0  # robot clearance below this selects the narrow variance set
  passing_heading_deg: 135 # Case III: person heading differs from the robot's by more than this
  passing_lateral_m: 2.0   # Case III: and passes within this lateral offset
  fov_half_deg: 90         # Case II: robot within ±90° of the person's heading
  trend_window_s: 0.5      # "decreasing" compares with the value 0.5 s earlier
reengagement:
  prediction_horizon_s: 8.0
  prediction_step_s: 0.25
  side_offset_m: 1.1       # P1 (left) / P2 (right): accompanying region points
  side_ahead_m: 0.4
  front_offset_m: 1.8      # P0: following-region point in front of the person
  exit_offset_m: 1.5       # P3: exit point toward P_IG
  with_person_m: 3.5       # goal reached with the person: person within the max social distance
  side_dead_band_m: 0.3    # |lateral| below this counts as on the person's axis (the side falls back)
  goal_ahead_deg: 30       # P_IG within this of the person's heading: "goal straight ahead"
  chord_check_from_m: 1.2  # farther than this from the meeting point, the first chord ...
  chord_clearance_m: 0.9   # ... must keep this from the person there, else it goes behind them (P4)
search:
  last_seen_radius_m: 0.6
driving:
  fetch_near_m: 1.2        # deviating: within this of the visible person, already at fetch speed
  in_the_way_cos: 0.7      # the guided person is in the way within acos(0.7) = 45.6 deg ahead ...
  in_the_way_gap_m: 0.35   # ... and nearer than this body gap: stop
  chase_stop_m: 1.2        # follow-person baseline: stop this near the person it chases
tracking:                  # navigation::PathTracker as the guide drives it (docs/navigation.md)
  lookahead_m: 0.5
  turn_gain: 2.5
  turn_in_place_deg: 60    # beyond this heading error ...
  turn_speed_fraction: 0.1 # ... keep 10 % of the speed (creep on, so the person sees the guide go on)
  slow_down_m: 0.6
  min_speed_fraction: 1.0  # no linear slow-down: the approach cap below does it
  approach_speed_per_m: 1.0  # speed <= 1 m/s per metre left ...
  approach_min_mps: 0.15     # ... but not below 0.15 m/s
  stop_within_m: 0.05      # a lookahead point nearer than this: stop
  progress_window: 60
# First matching transition of the current state wins. hold_s: the trigger held that long
# (since it became true, not before entering the state); after_s: time in the state.
transitions:
  - {from: guide, to: done, trigger: goal_reached, reason: "goal reached"}
  - {from: guide, to: search, trigger: person_lost, hold_s: 1.0, reason: "person not visible for 1 s"}
  - {from: guide, to: wait, trigger: belief_stop, reason: "belief beyond the 45 % region: stop"}
  - {from: guide, to: slow, trigger: in_slow_band, reason: "belief in the 35-45 % band: slow down"}
  - {from: slow, to: done, trigger: goal_reached, reason: "goal reached"}
  - {from: slow, to: search, trigger: person_lost, hold_s: 1.0, reason: "person not visible for 1 s"}
  - {from: slow, to: wait, trigger: belief_stop, reason: "slowed to a stop: belief beyond the 45 % region"}
  - {from: slow, to: guide, trigger: in_keep_band, hold_s: 0.3, reason: "belief back inside the 35 % region"}
  - {from: wait, to: search, trigger: person_lost, hold_s: 1.0, reason: "person not visible for 1 s"}
  - {from: wait, to: break, trigger: disengaged, hold_s: 45.0, reason: "person away for 45 s: end the tour"}
  - {from: wait, to: deviate, trigger: leave_taking, hold_s: 1.5, reason: "leave-taking: outside the 50 % region, walking away for 1.5 s"}
  - {from: wait, to: guide, trigger: resume_ok, hold_s: 0.5, reason: "resume: tightened belief inside 45 % for 0.5 s"}
  - {from: deviate, to: search, trigger: person_lost, hold_s: 1.0, reason: "person not visible for 1 s"}
  - {from: deviate, to: break, trigger: disengaged, hold_s: 45.0, reason: "person away for 45 s: end the tour"}
  - {from: deviate, to: guide, trigger: reengaged, hold_s: 0.5, reason: "re-engaged: belief inside 45 % for 0.5 s"}
  - {from: deviate, to: deviate, trigger: suspending, hold_s: 2.0, reason: "activity suspending for 2 s: re-deviate"}
  - {from: search, to: break, trigger: disengaged, hold_s: 45.0, reason: "person away for 45 s: end the tour"}
  - {from: search, to: break, trigger: at_last_seen, hold_s: 8.0, reason: "not found at the last seen place for 8 s"}
  - {from: search, to: guide, trigger: reengaged, hold_s: 0.2, reason: "person seen again, already inside the 45 % region"}
  - {from: search, to: deviate, trigger: person_seen, hold_s: 0.2, reason: "person seen again: goal-oriented re-engagement"}
