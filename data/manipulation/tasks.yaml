# Per-task constraint sets of the human-aware manipulation planner (thesis ch. 7 §7.7;
# shared/spec/ch07_hri_task_planner.md §2.9). Angles in degrees. Read strictly by
# libs/manipulation/src/params.cpp: unknown keys and out-of-range values are errors.
#
# places: the affordance library task (data/affordance/tasks.yaml; default: the same name) whose
#         candidate places are searched: its see / reach / hidden / harder constraints on the target
#         and the performer (Eq. 5.5), at the step's effort for the target and `robot` for the robot.
# place: hold (held in space: show, give) or support (stable placement on a support plane).
# grow: cooperative tasks' target maps grown by grow x the object's longest side (§5.2.4.1; the
#       thesis says a 2l sphere, the original code a cube of l: we take 1.0, spec ambiguity 7).
# visibility: accepted fraction of the object seen from the target's eye with the robot posed
#       (original code init_visibility_acceptance_for_tasks: show/give [0.9, 1.1],
#       make-accessible [0.9, 1.0], hide [-0.1, 0.05]).
# Effort schedule of the outer loop (original code validate_HRI_task: see and reach raised together,
# (No, Arm) -> (Head, Arm_Torso) -> (Head_Torso, Whole_Body); never Displacement).
effort_schedule:
  - {see: No_Effort, reach: Arm}
  - {see: Head, reach: Arm_Torso}
  - {see: Head_Torso, reach: Whole_Body}
tasks:
  show:
    place: hold
    robot: {see: Head, reach: Arm}
    grow: 1.0
    front_tol: 75          # object X (front) toward the target's eye (code 75, thesis 60)
    top_tol: 60            # object Z (top) within 60 deg of vertical (thesis and code)
    wrist_tol: 75          # gripper approach axis toward the target's eye (thesis +-75)
    simultaneous_grasp: false
    visibility: {min: 0.9, max: 1.0}
    weight: near_target
  give:
    place: hold
    robot: {see: Head, reach: Arm}
    grow: 1.0
    front_tol: 75
    top_tol: 60
    wrist_tol: 75
    simultaneous_grasp: true   # Eq. 7.5: a compatible human grasp must remain
    visibility: {min: 0.9, max: 1.0}
    weight: near_target
  make-accessible:
    place: support
    robot: {see: Head, reach: Arm}
    grow: 1.0
    top_tol: 60            # "maintain the top upright from the human's perspective"
    simultaneous_grasp: false
    visibility: {min: 0.9, max: 1.0}
    weight: near_target
  hide:
    place: support
    places: hide-behind    # occluded from the eye even turning the head (original code: fixed Head states)
    robot: {see: Head, reach: Arm}
    grow: 0.0
    simultaneous_grasp: false
    visibility: {min: 0.0, max: 0.05}
    weight: near_object
  put-away:                # ch. 10 eq. 10.34: harder to reach than now, still visible, on a support
    place: support
    robot: {see: Head, reach: Arm}
    grow: 0.0
    simultaneous_grasp: false
    visibility: {min: 0.5, max: 1.0}
    weight: near_object
  hide-away:               # ch. 10 eq. 10.36: harder to reach and not visible
    place: support
    robot: {see: Head, reach: Arm}
    grow: 0.0
    simultaneous_grasp: false
    visibility: {min: 0.0, max: 0.05}
    weight: near_object
