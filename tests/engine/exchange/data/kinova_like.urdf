<?xml version="1.0"?>
<!-- Written for RStation's tests, shaped like a six-axis arm of the Kinova kind (shortened to
     three): each arm link drawn as its shell and a ring (two visuals with their origins), a
     fixed end effector frame on the last link, and two turning fingers with tips on it,
     deeper than the end effector. The flange is the end effector. -->
<robot name="kinova_like">
  <link name="root"/>
  <link name="j2_link_base">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="0.46"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/arm_description/meshes/box.stl" scale="0.08 0.08 0.15"/></geometry>
    </visual>
    <visual>
      <origin xyz="-0.045 -0.045 0.15" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/arm_description/meshes/box.stl" scale="0.09 0.09 0.01"/></geometry>
    </visual>
  </link>
  <link name="j2_link_1">
    <inertial>
      <origin xyz="0 -0.002 -0.06" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0015" ixy="0" ixz="0" iyy="0.0015" iyz="0" izz="0.0003"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/arm_description/meshes/box.stl" scale="0.08 0.08 0.15"/></geometry>
    </visual>
    <visual>
      <origin xyz="-0.045 -0.045 -0.01" rpy="3.141592653589793 0 0"/>
      <geometry><mesh filename="meshes/arm_description/meshes/box.stl" scale="0.09 0.09 0.01"/></geometry>
    </visual>
  </link>
  <link name="j2_link_2">
    <inertial>
      <origin xyz="0 -0.002 -0.06" rpy="0 0 0"/>
      <mass value="0.49999999999999994"/>
      <inertia ixx="0.0015" ixy="0" ixz="0" iyy="0.0015" iyz="0" izz="0.0003"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/arm_description/meshes/box.stl" scale="0.08 0.08 0.15"/></geometry>
    </visual>
    <visual>
      <origin xyz="-0.045 -0.045 -0.01" rpy="3.141592653589793 0 0"/>
      <geometry><mesh filename="meshes/arm_description/meshes/box.stl" scale="0.09 0.09 0.01"/></geometry>
    </visual>
  </link>
  <link name="j2_link_3">
    <inertial>
      <origin xyz="0 -0.002 -0.06" rpy="0 0 0"/>
      <mass value="0.3999999999999999"/>
      <inertia ixx="0.0015" ixy="0" ixz="0" iyy="0.0015" iyz="0" izz="0.0003"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/arm_description/meshes/box.stl" scale="0.08 0.08 0.15"/></geometry>
    </visual>
    <visual>
      <origin xyz="-0.045 -0.045 -0.01" rpy="3.141592653589793 0 0"/>
      <geometry><mesh filename="meshes/arm_description/meshes/box.stl" scale="0.09 0.09 0.01"/></geometry>
    </visual>
  </link>
  <link name="j2_end_effector"/>
  <link name="j2_link_finger_1">
    <inertial>
      <origin xyz="0.022 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="8e-07" ixy="0" ixz="0" iyy="8e-07" iyz="0" izz="8e-07"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.01 0.01"/></geometry>
    </visual>
  </link>
  <link name="j2_link_finger_tip_1">
    <inertial>
      <origin xyz="0.022 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="8e-07" ixy="0" ixz="0" iyy="8e-07" iyz="0" izz="8e-07"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.01 0.01"/></geometry>
    </visual>
  </link>
  <link name="j2_link_finger_2">
    <inertial>
      <origin xyz="0.022 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="8e-07" ixy="0" ixz="0" iyy="8e-07" iyz="0" izz="8e-07"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.01 0.01"/></geometry>
    </visual>
  </link>
  <link name="j2_link_finger_tip_2">
    <inertial>
      <origin xyz="0.022 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="8e-07" ixy="0" ixz="0" iyy="8e-07" iyz="0" izz="8e-07"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.01 0.01"/></geometry>
    </visual>
  </link>
  <joint name="connect_root_and_world" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="root"/>
    <child link="j2_link_base"/>
  </joint>
  <joint name="j2_joint_1" type="revolute">
    <origin xyz="0 0 0.15675" rpy="0 3.141592653589793 0"/>
    <parent link="j2_link_base"/>
    <child link="j2_link_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="100" velocity="2"/>
  </joint>
  <joint name="j2_joint_2" type="revolute">
    <origin xyz="0 0.0016 -0.11875" rpy="-1.5707963267948966 0 3.141592653589793"/>
    <parent link="j2_link_1"/>
    <child link="j2_link_2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="100" velocity="2"/>
  </joint>
  <joint name="j2_joint_3" type="revolute">
    <origin xyz="0 -0.41 0" rpy="0 3.141592653589793 0"/>
    <parent link="j2_link_2"/>
    <child link="j2_link_3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="100" velocity="2"/>
  </joint>
  <joint name="j2_joint_end_effector" type="fixed">
    <origin xyz="0 0 -0.16" rpy="3.141592653589793 0 1.5707963267948966"/>
    <parent link="j2_link_3"/>
    <child link="j2_end_effector"/>
  </joint>
  <joint name="j2_joint_finger_1" type="revolute">
    <origin xyz="0.003 0.03 -0.12" rpy="-1.57 0.43 -1.4"/>
    <parent link="j2_link_3"/>
    <child link="j2_link_finger_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.51" effort="100" velocity="2"/>
  </joint>
  <joint name="j2_joint_finger_tip_1" type="revolute">
    <origin xyz="0.044 -0.003 0" rpy="0 0 0"/>
    <parent link="j2_link_finger_1"/>
    <child link="j2_link_finger_tip_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="2" effort="100" velocity="2"/>
  </joint>
  <joint name="j2_joint_finger_2" type="revolute">
    <origin xyz="0.003 -0.03 -0.12" rpy="-1.57 0.43 -1.4"/>
    <parent link="j2_link_3"/>
    <child link="j2_link_finger_2"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.51" effort="100" velocity="2"/>
  </joint>
  <joint name="j2_joint_finger_tip_2" type="revolute">
    <origin xyz="0.044 -0.003 0" rpy="0 0 0"/>
    <parent link="j2_link_finger_2"/>
    <child link="j2_link_finger_tip_2"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="2" effort="100" velocity="2"/>
  </joint>
</robot>
