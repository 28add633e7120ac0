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
upper_torso_links: [mast_link, ptu_pan_link, ptu_tilt_link]
