# expect: :4:84: key 'agents[0].joints.elbow_of_doom': expected a movable joint of pr2 (torso_lift, head_pan, head_tilt, l_shoulder_pan, r_shoulder_pan, l_shoulder_lift, r_shoulder_lift, l_upper_arm_roll, r_upper_arm_roll, l_elbow_flex, r_elbow_flex, l_forearm_roll, r_forearm_roll, l_wrist_flex, r_wrist_flex, l_wrist_roll, r_wrist_roll), got 'elbow_of_doom'
name: x
agents:
  - {id: r, type: robot, model: pr2, pose: {xyz: [0,0,0]}, joints: {elbow_of_doom: 10}}
