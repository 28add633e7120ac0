# Semantics of the PR2-like robot (pr2.urdf): see docs/scene-format.md "Robot models".
# Angles in degrees, lengths in metres.
name: pr2
# Head camera just in front of the sensor head, looking along +x (z up).
eye: {link: head_camera_link, xyz: [0, 0, 0], rpy: [0, 0, 0]}
# PR2 field of view 100 x 75 deg: original_code_parameters.md §2 (PR2 from 2012-11; vertical = 0.75 x horizontal).
fov: {horizontal: 100, vertical: 75}
arms:
  - {side: right, shoulder: r_shoulder_mount_link, hand: r_gripper_tool_frame}
  - {side: left, shoulder: l_shoulder_mount_link, hand: l_gripper_tool_frame}
neck: {pan: head_pan, tilt: head_tilt}
# No torso yaw or lean: the PR2 torso only lifts (torso_lift).
mobile_base: true
can_stand: false
gripper: parallel
# Parallel-jaw geometry for grasp synthesis (libs/affordance, docs/affordance.md): pads and palm as in
# pr2.urdf r_gripper_palm_link (fingers 0.07 x 0.015 x 0.02, palm box 0.1 x 0.08 x 0.05); max opening of
# the PR2 gripper about 0.086 m [INTERP]; hand link r_gripper_tool_frame 0.06 m ahead of the palm face.
gripper_geometry: {min_opening: 0.005, max_opening: 0.086, finger_depth: 0.07, finger_width: 0.02,
                   finger_thickness: 0.015, palm: [0.1, 0.08, 0.05], friction: 0.3, depths: [0.01, 0.035],
                   tool_offset: 0.06, tool_rpy: [0, 0, 0]}
upper_torso_links: [torso_lift_link, head_pan_link, head_tilt_link, r_shoulder_pan_link, l_shoulder_pan_link]
# Rest posture of the bundled scenes: upper arms 75° down, elbows folded 130°, wrists 90°, so the
# grippers stay about 0.2 m in front of the shoulders (the zero posture holds both arms 1 m
# straight out, over a table in front, hiding what lies on it from the humans).
postures:
  rest: {r_shoulder_lift: 75, r_elbow_flex: -130, r_wrist_flex: -90, l_shoulder_lift: 75, l_elbow_flex: -130, l_wrist_flex: -90}
