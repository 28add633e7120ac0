<?xml version="1.0"?>
<!-- Jido-like single-arm mobile manipulator (LAAS) for manava, primitive collision geometry.
     Mobile base ~ Neobotix MP-L655, right arm ~ KUKA LWR-IV (link lengths 0.3105/0.4/0.39/0.078 m,
     limits +-170/120 deg), stereo cameras on a pan-tilt unit (~ FLIR PTU-46: pan +-159, tilt +31/-47 deg)
     on a mast. Frames: x forward, y left, z up. -->
<robot name="jido">
  <link name="base_footprint"/>
  <joint name="base_joint" type="fixed">
    <parent link="base_footprint"/><child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="base_link">
    <collision><origin xyz="0 0 0.25" rpy="0 0 0"/><geometry><box size="0.75 0.6 0.45"/></geometry></collision>
  </link>
  <joint name="arm_mount_joint" type="fixed">
    <parent link="base_link"/><child link="arm_mount"/>
    <origin xyz="0.2 -0.15 0.7855" rpy="0 0 0"/>
  </joint>
  <link name="arm_mount">
    <collision><origin xyz="0 0 -0.16" rpy="0 0 0"/><geometry><cylinder radius="0.07" length="0.32"/></geometry></collision>
  </link>
  <joint name="arm_1" type="revolute">
    <parent link="arm_mount"/><child link="arm_1_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597284" upper="2.9670597284" effort="100" velocity="1.9"/>
  </joint>
  <link name="arm_1_link"/>
  <joint name="arm_2" type="revolute">
    <parent link="arm_1_link"/><child link="arm_2_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951024" upper="2.0943951024" effort="100" velocity="1.9"/>
  </joint>
  <link name="arm_2_link">
    <collision><origin xyz="0 0 0.2" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.3"/></geometry></collision>
  </link>
  <joint name="arm_3" type="revolute">
    <parent link="arm_2_link"/><child link="arm_3_link"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597284" upper="2.9670597284" effort="100" velocity="1.9"/>
  </joint>
  <link name="arm_3_link"/>
  <joint name="arm_4" type="revolute">
    <parent link="arm_3_link"/><child link="arm_4_link"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951024" upper="2.0943951024" effort="100" velocity="1.9"/>
  </joint>
  <link name="arm_4_link">
    <collision><origin xyz="0 0 0.195" rpy="0 0 0"/><geometry><cylinder radius="0.055" length="0.3"/></geometry></collision>
  </link>
  <joint name="arm_5" type="revolute">
    <parent link="arm_4_link"/><child link="arm_5_link"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597284" upper="2.9670597284" effort="100" velocity="1.9"/>
  </joint>
  <link name="arm_5_link"/>
  <joint name="arm_6" type="revolute">
    <parent link="arm_5_link"/><child link="arm_6_link"/>
    <origin xyz="0 0 0.19" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951024" upper="2.0943951024" effort="100" velocity="1.9"/>
  </joint>
  <link name="arm_6_link"/>
  <joint name="arm_7" type="revolute">
    <parent link="arm_6_link"/><child link="arm_7_link"/>
    <origin xyz="0 0 0.078" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597284" upper="2.9670597284" effort="100" velocity="1.9"/>
  </joint>
  <link name="arm_7_link">
    <collision><origin xyz="0 0 -0.015" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.03"/></geometry></collision>
  </link>
  <joint name="gripper_joint" type="fixed">
    <parent link="arm_7_link"/><child link="gripper_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="gripper_link">
    <collision><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><box size="0.08 0.12 0.08"/></geometry></collision>
    <collision><origin xyz="0 0.035 0.11" rpy="0 0 0"/><geometry><box size="0.02 0.015 0.06"/></geometry></collision>
    <collision><origin xyz="0 -0.035 0.11" rpy="0 0 0"/><geometry><box size="0.02 0.015 0.06"/></geometry></collision>
  </link>
  <joint name="gripper_tool_joint" type="fixed">
    <parent link="gripper_link"/><child link="gripper_tool_frame"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
  </joint>
  <link name="gripper_tool_frame"/>
  <joint name="mast_joint" type="fixed">
    <parent link="base_link"/><child link="mast_link"/>
    <origin xyz="-0.25 0 0.475" rpy="0 0 0"/>
  </joint>
  <link name="mast_link">
    <collision><origin xyz="0 0 0.45" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.9"/></geometry></collision>
  </link>
  <joint name="ptu_pan" type="revolute">
    <parent link="mast_link"/><child link="ptu_pan_link"/>
    <origin xyz="0 0 0.925" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.7750735107" upper="2.7750735107" effort="10" velocity="2"/>
  </joint>
  <link name="ptu_pan_link">
    <collision><origin xyz="0 0 -0.025" rpy="0 0 0"/><geometry><box size="0.08 0.08 0.05"/></geometry></collision>
  </link>
  <joint name="ptu_tilt" type="revolute">
    <parent link="ptu_pan_link"/><child link="ptu_tilt_link"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5410520681" upper="0.8203047484" effort="10" velocity="2"/>
  </joint>
  <link name="ptu_tilt_link">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.08 0.25 0.06"/></geometry></collision>
  </link>
  <joint name="cameras_joint" type="fixed">
    <parent link="ptu_tilt_link"/><child link="cameras_link"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
  </joint>
  <link name="cameras_link"/>
</robot>
