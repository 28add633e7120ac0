<?xml version="1.0"?>
<!-- PR2-like dual-arm mobile manipulator for manava, primitive collision geometry.
     Joint origins and limits follow the public PR2 description (Willow Garage); names drop the
     "_joint" suffix. Frames: x forward, y left, z up. -->
<robot name="pr2">
  <link name="base_footprint"/>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/><child link="base_link"/>
    <origin xyz="0 0 0.051" rpy="0 0 0"/>
  </joint>
  <link name="base_link">
    <collision><origin xyz="0 0 0.099" rpy="0 0 0"/><geometry><box size="0.668 0.668 0.3"/></geometry></collision>
  </link>
  <joint name="torso_lift" type="prismatic">
    <parent link="base_link"/><child link="torso_lift_link"/>
    <origin xyz="-0.05 0 0.739675" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.31" effort="10000" velocity="0.013"/>
  </joint>
  <link name="torso_lift_link">
    <collision><origin xyz="0 0 -0.2" rpy="0 0 0"/><geometry><box size="0.32 0.3 0.8"/></geometry></collision>
  </link>
  <joint name="head_pan" type="revolute">
    <parent link="torso_lift_link"/><child link="head_pan_link"/>
    <origin xyz="-0.01707 0 0.38145" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.857" upper="2.857" effort="2.645" velocity="6"/>
  </joint>
  <link name="head_pan_link">
    <collision><origin xyz="0 0 -0.07" rpy="0 0 0"/><geometry><box size="0.16 0.16 0.1"/></geometry></collision>
  </link>
  <joint name="head_tilt" type="revolute">
    <parent link="head_pan_link"/><child link="head_tilt_link"/>
    <origin xyz="0.068 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.4712" upper="1.3963" effort="18" velocity="5"/>
  </joint>
  <link name="head_tilt_link">
    <collision><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><box size="0.2 0.38 0.16"/></geometry></collision>
  </link>
  <joint name="head_camera_joint" type="fixed">
    <parent link="head_tilt_link"/><child link="head_camera_link"/>
    <origin xyz="0.11 0 0.09" rpy="0 0 0"/>
  </joint>
  <link name="head_camera_link"/>
  <joint name="r_shoulder_mount" type="fixed">
    <parent link="torso_lift_link"/><child link="r_shoulder_mount_link"/>
    <origin xyz="0 -0.188 0" rpy="0 0 0"/>
  </joint>
  <link name="r_shoulder_mount_link"/>
  <joint name="r_shoulder_pan" type="revolute">
    <parent link="r_shoulder_mount_link"/><child link="r_shoulder_pan_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.2854" upper="0.7146" effort="30" velocity="2.088"/>
  </joint>
  <link name="r_shoulder_pan_link">
    <collision><origin xyz="0 0 -0.05" rpy="0 0 0"/><geometry><cylinder radius="0.09" length="0.3"/></geometry></collision>
  </link>
  <joint name="r_shoulder_lift" type="revolute">
    <parent link="r_shoulder_pan_link"/><child link="r_shoulder_lift_link"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5236" upper="1.3963" effort="30" velocity="2.082"/>
  </joint>
  <link name="r_shoulder_lift_link">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.09"/></geometry></collision>
  </link>
  <joint name="r_upper_arm_roll" type="revolute">
    <parent link="r_shoulder_lift_link"/><child link="r_upper_arm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.9" upper="0.8" effort="30" velocity="3.27"/>
  </joint>
  <link name="r_upper_arm_link">
    <collision><origin xyz="0.21 0 0" rpy="0 0 0"/><geometry><box size="0.28 0.12 0.12"/></geometry></collision>
  </link>
  <joint name="r_elbow_flex" type="revolute">
    <parent link="r_upper_arm_link"/><child link="r_elbow_flex_link"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3213" upper="0" effort="30" velocity="3.3"/>
  </joint>
  <link name="r_elbow_flex_link">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
  </link>
  <joint name="r_forearm_roll" type="continuous">
    <parent link="r_elbow_flex_link"/><child link="r_forearm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="r_forearm_link">
    <collision><origin xyz="0.17 0 0" rpy="0 0 0"/><geometry><box size="0.22 0.09 0.09"/></geometry></collision>
  </link>
  <joint name="r_wrist_flex" type="revolute">
    <parent link="r_forearm_link"/><child link="r_wrist_flex_link"/>
    <origin xyz="0.321 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.18" upper="0" effort="10" velocity="3.078"/>
  </joint>
  <link name="r_wrist_flex_link">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
  <joint name="r_wrist_roll" type="continuous">
    <parent link="r_wrist_flex_link"/><child link="r_wrist_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="r_wrist_roll_link"/>
  <joint name="r_gripper_palm" type="fixed">
    <parent link="r_wrist_roll_link"/><child link="r_gripper_palm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="r_gripper_palm_link">
    <collision><origin xyz="0.07 0 0" rpy="0 0 0"/><geometry><box size="0.1 0.08 0.05"/></geometry></collision>
    <collision><origin xyz="0.155 0.03 0" rpy="0 0 0"/><geometry><box size="0.07 0.015 0.02"/></geometry></collision>
    <collision><origin xyz="0.155 -0.03 0" rpy="0 0 0"/><geometry><box size="0.07 0.015 0.02"/></geometry></collision>
  </link>
  <joint name="r_gripper_tool" type="fixed">
    <parent link="r_gripper_palm_link"/><child link="r_gripper_tool_frame"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
  </joint>
  <link name="r_gripper_tool_frame"/>
  <joint name="l_shoulder_mount" type="fixed">
    <parent link="torso_lift_link"/><child link="l_shoulder_mount_link"/>
    <origin xyz="0 0.188 0" rpy="0 0 0"/>
  </joint>
  <link name="l_shoulder_mount_link"/>
  <joint name="l_shoulder_pan" type="revolute">
    <parent link="l_shoulder_mount_link"/><child link="l_shoulder_pan_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7146" upper="2.2854" effort="30" velocity="2.088"/>
  </joint>
  <link name="l_shoulder_pan_link">
    <collision><origin xyz="0 0 -0.05" rpy="0 0 0"/><geometry><cylinder radius="0.09" length="0.3"/></geometry></collision>
  </link>
  <joint name="l_shoulder_lift" type="revolute">
    <parent link="l_shoulder_pan_link"/><child link="l_shoulder_lift_link"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5236" upper="1.3963" effort="30" velocity="2.082"/>
  </joint>
  <link name="l_shoulder_lift_link">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.09"/></geometry></collision>
  </link>
  <joint name="l_upper_arm_roll" type="revolute">
    <parent link="l_shoulder_lift_link"/><child link="l_upper_arm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="3.9" effort="30" velocity="3.27"/>
  </joint>
  <link name="l_upper_arm_link">
    <collision><origin xyz="0.21 0 0" rpy="0 0 0"/><geometry><box size="0.28 0.12 0.12"/></geometry></collision>
  </link>
  <joint name="l_elbow_flex" type="revolute">
    <parent link="l_upper_arm_link"/><child link="l_elbow_flex_link"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3213" upper="0" effort="30" velocity="3.3"/>
  </joint>
  <link name="l_elbow_flex_link">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
  </link>
  <joint name="l_forearm_roll" type="continuous">
    <parent link="l_elbow_flex_link"/><child link="l_forearm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="l_forearm_link">
    <collision><origin xyz="0.17 0 0" rpy="0 0 0"/><geometry><box size="0.22 0.09 0.09"/></geometry></collision>
  </link>
  <joint name="l_wrist_flex" type="revolute">
    <parent link="l_forearm_link"/><child link="l_wrist_flex_link"/>
    <origin xyz="0.321 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.18" upper="0" effort="10" velocity="3.078"/>
  </joint>
  <link name="l_wrist_flex_link">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
  <joint name="l_wrist_roll" type="continuous">
    <parent link="l_wrist_flex_link"/><child link="l_wrist_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="l_wrist_roll_link"/>
  <joint name="l_gripper_palm" type="fixed">
    <parent link="l_wrist_roll_link"/><child link="l_gripper_palm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="l_gripper_palm_link">
    <collision><origin xyz="0.07 0 0" rpy="0 0 0"/><geometry><box size="0.1 0.08 0.05"/></geometry></collision>
    <collision><origin xyz="0.155 0.03 0" rpy="0 0 0"/><geometry><box size="0.07 0.015 0.02"/></geometry></collision>
    <collision><origin xyz="0.155 -0.03 0" rpy="0 0 0"/><geometry><box size="0.07 0.015 0.02"/></geometry></collision>
  </link>
  <joint name="l_gripper_tool" type="fixed">
    <parent link="l_gripper_palm_link"/><child link="l_gripper_tool_frame"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
  </joint>
  <link name="l_gripper_tool_frame"/>
</robot>
