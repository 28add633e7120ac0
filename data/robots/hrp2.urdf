<?xml version="1.0"?>
<!-- HRP-2-like humanoid (Kawada/AIST, 1.54 m) for manava, primitive collision geometry. Thigh and shank
     0.30 m, chest yaw +-45 / pitch -5..60 deg, head yaw +-45 / pitch -30..45 deg (HRP-2 joint ranges).
     waist_z is the height of the hip axes above the floor (standing 0.705 m). x forward, y left, z up. -->
<robot name="hrp2">
  <link name="base_footprint"/>
  <joint name="waist_z" type="prismatic">
    <parent link="base_footprint"/><child link="waist"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.45" upper="0.705" effort="1000" velocity="0.5"/>
  </joint>
  <link name="waist">
    <collision><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><box size="0.2 0.28 0.16"/></geometry></collision>
  </link>
  <joint name="chest_yaw" type="revolute">
    <parent link="waist"/><child link="chest_yaw_link"/>
    <origin xyz="0.032 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981634" upper="0.7853981634" effort="100" velocity="3"/>
  </joint>
  <link name="chest_yaw_link"/>
  <joint name="chest_pitch" type="revolute">
    <parent link="chest_yaw_link"/><child link="chest"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.0872664626" upper="1.0471975512" effort="100" velocity="3"/>
  </joint>
  <link name="chest">
    <collision><origin xyz="-0.01 0 0.14" rpy="0 0 0"/><geometry><box size="0.26 0.34 0.34"/></geometry></collision>
  </link>
  <joint name="head_yaw" type="revolute">
    <parent link="chest"/><child link="neck_link"/>
    <origin xyz="0 0 0.31" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981634" upper="0.7853981634" effort="10" velocity="3"/>
  </joint>
  <link name="neck_link"/>
  <joint name="head_pitch" type="revolute">
    <parent link="neck_link"/><child link="head"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5235987756" upper="0.7853981634" effort="10" velocity="3"/>
  </joint>
  <link name="head">
    <collision><origin xyz="-0.02 0 0.14" rpy="0 0 0"/><geometry><sphere radius="0.12"/></geometry></collision>
  </link>
  <joint name="head_camera_joint" type="fixed">
    <parent link="head"/><child link="head_camera_link"/>
    <origin xyz="0.11 0 0.14" rpy="0 0 0"/>
  </joint>
  <link name="head_camera_link"/>
  <joint name="r_shoulder_mount" type="fixed">
    <parent link="chest"/><child link="r_shoulder"/>
    <origin xyz="0 -0.25 0.22" rpy="0 0 0"/>
  </joint>
  <link name="r_shoulder"/>
  <joint name="r_shoulder_pitch" type="revolute">
    <parent link="r_shoulder"/><child link="r_shoulder_pitch_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1415926536" upper="1.0471975512" effort="100" velocity="3"/>
  </joint>
  <link name="r_shoulder_pitch_link"/>
  <joint name="r_shoulder_roll" type="revolute">
    <parent link="r_shoulder_pitch_link"/><child link="r_shoulder_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.6580627894" upper="0.1745329252" effort="100" velocity="3"/>
  </joint>
  <link name="r_shoulder_roll_link"/>
  <joint name="r_shoulder_yaw" type="revolute">
    <parent link="r_shoulder_roll_link"/><child link="r_upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963268" upper="1.5707963268" effort="100" velocity="3"/>
  </joint>
  <link name="r_upper_arm">
    <collision><origin xyz="0 0 -0.125" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.2"/></geometry></collision>
  </link>
  <joint name="r_elbow" type="revolute">
    <parent link="r_upper_arm"/><child link="r_forearm"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3561944902" upper="0" effort="100" velocity="3"/>
  </joint>
  <link name="r_forearm">
    <collision><origin xyz="0 0 -0.125" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.2"/></geometry></collision>
  </link>
  <joint name="r_wrist_yaw" type="revolute">
    <parent link="r_forearm"/><child link="r_wrist_yaw_link"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963268" upper="1.5707963268" effort="50" velocity="3"/>
  </joint>
  <link name="r_wrist_yaw_link"/>
  <joint name="r_wrist_pitch" type="revolute">
    <parent link="r_wrist_yaw_link"/><child link="r_wrist"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5707963268" upper="1.5707963268" effort="50" velocity="3"/>
  </joint>
  <link name="r_wrist">
    <collision><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><box size="0.08 0.05 0.2"/></geometry></collision>
  </link>
  <joint name="r_palm" type="fixed">
    <parent link="r_wrist"/><child link="r_hand"/>
    <origin xyz="0 0 -0.17" rpy="0 0 0"/>
  </joint>
  <link name="r_hand"/>
  <joint name="r_hip_pitch" type="revolute">
    <parent link="waist"/><child link="r_thigh"/>
    <origin xyz="0 -0.06 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.181661565" upper="0.7330382858" effort="200" velocity="3"/>
  </joint>
  <link name="r_thigh">
    <collision><origin xyz="0 0 -0.15" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.26"/></geometry></collision>
  </link>
  <joint name="r_knee" type="revolute">
    <parent link="r_thigh"/><child link="r_shank"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.617993878" effort="200" velocity="3"/>
  </joint>
  <link name="r_shank">
    <collision><origin xyz="0 0 -0.15" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.26"/></geometry></collision>
  </link>
  <joint name="r_ankle" type="revolute">
    <parent link="r_shank"/><child link="r_foot"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.308996939" upper="0.7330382858" effort="200" velocity="3"/>
  </joint>
  <link name="r_foot">
    <collision><origin xyz="0.02 0 -0.0525" rpy="0 0 0"/><geometry><box size="0.24 0.13 0.105"/></geometry></collision>
  </link>
  <joint name="l_shoulder_mount" type="fixed">
    <parent link="chest"/><child link="l_shoulder"/>
    <origin xyz="0 0.25 0.22" rpy="0 0 0"/>
  </joint>
  <link name="l_shoulder"/>
  <joint name="l_shoulder_pitch" type="revolute">
    <parent link="l_shoulder"/><child link="l_shoulder_pitch_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1415926536" upper="1.0471975512" effort="100" velocity="3"/>
  </joint>
  <link name="l_shoulder_pitch_link"/>
  <joint name="l_shoulder_roll" type="revolute">
    <parent link="l_shoulder_pitch_link"/><child link="l_shoulder_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.1745329252" upper="1.6580627894" effort="100" velocity="3"/>
  </joint>
  <link name="l_shoulder_roll_link"/>
  <joint name="l_shoulder_yaw" type="revolute">
    <parent link="l_shoulder_roll_link"/><child link="l_upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963268" upper="1.5707963268" effort="100" velocity="3"/>
  </joint>
  <link name="l_upper_arm">
    <collision><origin xyz="0 0 -0.125" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.2"/></geometry></collision>
  </link>
  <joint name="l_elbow" type="revolute">
    <parent link="l_upper_arm"/><child link="l_forearm"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3561944902" upper="0" effort="100" velocity="3"/>
  </joint>
  <link name="l_forearm">
    <collision><origin xyz="0 0 -0.125" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.2"/></geometry></collision>
  </link>
  <joint name="l_wrist_yaw" type="revolute">
    <parent link="l_forearm"/><child link="l_wrist_yaw_link"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963268" upper="1.5707963268" effort="50" velocity="3"/>
  </joint>
  <link name="l_wrist_yaw_link"/>
  <joint name="l_wrist_pitch" type="revolute">
    <parent link="l_wrist_yaw_link"/><child link="l_wrist"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5707963268" upper="1.5707963268" effort="50" velocity="3"/>
  </joint>
  <link name="l_wrist">
    <collision><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><box size="0.08 0.05 0.2"/></geometry></collision>
  </link>
  <joint name="l_palm" type="fixed">
    <parent link="l_wrist"/><child link="l_hand"/>
    <origin xyz="0 0 -0.17" rpy="0 0 0"/>
  </joint>
  <link name="l_hand"/>
  <joint name="l_hip_pitch" type="revolute">
    <parent link="waist"/><child link="l_thigh"/>
    <origin xyz="0 0.06 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.181661565" upper="0.7330382858" effort="200" velocity="3"/>
  </joint>
  <link name="l_thigh">
    <collision><origin xyz="0 0 -0.15" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.26"/></geometry></collision>
  </link>
  <joint name="l_knee" type="revolute">
    <parent link="l_thigh"/><child link="l_shank"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.617993878" effort="200" velocity="3"/>
  </joint>
  <link name="l_shank">
    <collision><origin xyz="0 0 -0.15" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.26"/></geometry></collision>
  </link>
  <joint name="l_ankle" type="revolute">
    <parent link="l_shank"/><child link="l_foot"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.308996939" upper="0.7330382858" effort="200" velocity="3"/>
  </joint>
  <link name="l_foot">
    <collision><origin xyz="0.02 0 -0.0525" rpy="0 0 0"/><geometry><box size="0.24 0.13 0.105"/></geometry></collision>
  </link>
</robot>
