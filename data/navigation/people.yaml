# The simulated people of the scenarios and evaluation sets (docs/navigation.md). Every key is
# optional; the values here are the code's defaults (libs/navigation behaviours.h, reactive_people.h).
social_force:              # Helbing-style walkers (defaults after PySocialForce / pedsim)
  desired_speed_mps: 1.0   # a scenario's own person speed replaces this
  relaxation_s: 0.5
  person_strength: 2.1     # A, m/s^2
  person_range_m: 0.3      # B
  robot_strength: 3.0      # the explicit reaction-to-robot term
  robot_range_m: 0.4
  wall_strength: 5.0
  wall_range_m: 0.15
  noise_mps2: 0.05         # small seeded random force
  max_speed_factor: 1.3
yield:                     # replayed people who yield to the robot (evaluation sets)
  robot_strength: 3.0      # A of the robot term, m/s^2
  robot_range_m: 0.4       # B
  robot_radius_m: 0.3
  return_gain: 1.5         # 1/s^2: spring back towards the track position
  damping: 2.5             # 1/s: damping of the sideways motion
  max_offset_m: 1.5        # never farther from the track than this
  slow_gap_m: 1.2          # the schedule slows when the robot blocks the way this close (gap) ...
  stop_gap_m: 0.4          # ... and stops at this gap
  pass_margin_m: 0.2       # the robot blocks the way when nearer the walking line than both radii + this
  block_range_m: 3.0       # ... and at most this far ahead
  side_step_mps2: 2.0      # sideways push while blocked
  max_catch_up: 1.3        # the schedule may run up to this fast to catch up afterwards
