# Semantics of the Jido-like robot (jido.urdf): see docs/scene-format.md "Robot models".
# Angles in degrees, lengths in metres.
name: jido
# Stereo cameras on the pan-tilt unit, looking along +x (z up).
eye: {link: cameras_link}
# JIDO field of view 60 x 45 deg: original_code_parameters.md §2 (vertical = 0.75 x horizontal).
fov: {horizontal: 60, vertical: 45}
arms:
  - {side: right, shoulder: arm_mount, hand: gripper_tool_frame}
neck: {pan: ptu_pan, tilt: ptu_tilt}
mobile_base: true
can_stand: false
gripper: parallel
# Parallel-jaw geometry for grasp synthesis (libs/affordance, docs/affordance.md): pads and palm as in
# jido.urdf gripper_link (fingers 0.06 x 0.015 x 0.02, palm box 0.08 along the approach, 0.12 across the
# closing axis, 0.08 wide); max opening 0.08 m [INTERP]; gripper_tool_frame 0.04 m ahead of the palm face
# with z along the approach (tool_rpy turns the grasp frame's x = approach onto the link's z).
gripper_geometry: {min_opening: 0.005, max_opening: 0.08, finger_depth: 0.06, finger_width: 0.02,
                   finger_thickness: 0.015, palm: [0.08, 0.12, 0.08], friction: 0.3, depths: [0.01, 0.03],
                   tool_offset: 0.04, tool_rpy: [0, 90, 0]}
upper_torso_links: [mast_link, ptu_pan_link, ptu_tilt_link]
