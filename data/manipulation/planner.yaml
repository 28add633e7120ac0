# Parameters of the manipulation planner (libs/manipulation/src/params.cpp reads them strictly).
# Lengths in metres, angles in degrees, times in milliseconds. Grasps, stable placements, their
# yaws and the hands come from the affordance layer (data/affordance/grasps.yaml, data/robots).
search:
  orientation_step: 40       # Euler grid of orientations in space: 9^3 = 729 (original code get_placements_in_3D)
  place_offset: 0.01         # object lifted 1 cm above the support (get_placements_at_position)
  max_places: 400            # candidate places tried per effort step, best weight first
ik:
  restarts: 8                # random restarts after the seeded attempt (original: up to 3000 tries, time-bounded here)
  iterations: 80             # solver iterations per attempt
  solver: lma                # lma: KDL ChainIkSolverPos_LMA; nr-jl: ChainIkSolverPos_NR_JL (docs/manipulation.md "IK")
  tolerance: 0.002           # position error accepted (m); orientation error < tolerance rad
  budget_ms: 1000             # safety cap per IK query; the attempt count is the real limit (a cut by time is not reproducible)
motion:
  approach: 0.10             # pre-grasp and retreat offset along the approach axis (original 0.10 m)
  lift: 0.15                 # lift height after grasping (original 0.15 m)
  planner_iterations: 3000   # OMPL RRTConnect iterations per segment: the reproducible limit
  planner_ms: 3000           # safety cap per segment (original 60 s); a cut by time is not reproducible
  range: 0.6                 # RRTConnect step (rad)
  check_step: 0.02           # joint-space resolution of motion checks (rad)
  output_step: 0.05          # waypoint spacing of the returned trajectories (rad)
  joint_speed: 0.6           # rad/s for the time stamps
visibility:
  samples: 160               # surface points of the object, area-weighted, fixed seed
