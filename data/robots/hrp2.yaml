# Semantics of the HRP-2-like humanoid (hrp2.urdf): see docs/scene-format.md "Robot models".
# Angles in degrees, lengths in metres.
name: hrp2
# Head cameras in front of the head sphere, looking along +x (z up).
eye: {link: head_camera_link}
# HRP2 field of view 40 x 30 deg: original_code_parameters.md §2 (vertical = 0.75 x horizontal).
fov: {horizontal: 40, vertical: 30}
arms:
  - {side: right, shoulder: r_shoulder, hand: r_hand}
  - {side: left, shoulder: l_shoulder, hand: l_hand}
neck: {pan: head_yaw, tilt: head_pitch}
torso: {yaw: chest_yaw, lean: chest_pitch}
mobile_base: true
can_stand: true
gripper: parallel
upper_torso_links: [chest, head, r_upper_arm, l_upper_arm]
postures:
  # Legs straight, hip axes at leg length (thigh 0.30 + shank 0.30 + ankle 0.105 m).
  standing: {waist_z: 0.705, r_hip_pitch: 0, l_hip_pitch: 0, r_knee: 0, l_knee: 0, r_ankle: 0, l_ankle: 0}
  # Hips -40, knees 80, ankles -40 deg keep the feet flat under the hips: waist_z = 0.105 + 0.6 cos 40°.
  crouching: {waist_z: 0.564627, r_hip_pitch: -40, l_hip_pitch: -40, r_knee: 80, l_knee: 80, r_ankle: -40, l_ankle: -40}
