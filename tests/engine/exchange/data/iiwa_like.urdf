<?xml version="1.0"?>
<!-- Written for RStation's tests, shaped like a seven-axis arm of the iiwa kind: alternating z
     and y axes, links drawn from several visuals each with its own origin (link_4 has three:
     two meshes and a sphere), a base with a mesh and a cylinder, separate collision shapes on
     link_2, a massive fixed cover on link_7 and a massless fixed tool frame link_ee. -->
<robot name="iiwa_like">
  <link name="link_0">
    <inertial>
      <origin xyz="-0.1 0 0.07" rpy="0 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/arm_description/meshes/box.stl" scale="0.08 0.08 0.15"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><cylinder radius="0.12" length="0.02"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.12" length="0.16"/></geometry>
    </collision>
  </link>
  <link name="link_1">
    <inertial>
      <origin xyz="0 -0.030 0.050" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.08" ixy="0.002" ixz="0" iyy="0.08" iyz="0.0012" izz="0.048"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/arm_description/meshes/box.stl" scale="0.08 0.08 0.15"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/arm_description/meshes/box.stl" scale="0.08 0.08 0.15"/></geometry>
    </collision>
  </link>
  <link name="link_2">
    <inertial>
      <origin xyz="0 -0.000 0.060" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.08" ixy="0.002" ixz="0" iyy="0.08" iyz="0.0012" izz="0.048"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/arm_description/meshes/box.stl" scale="0.08 0.08 0.15"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.12" rpy="1.5707963267948966 0 0"/>
      <geometry><mesh filename="meshes/upper.stl" scale="0.2 0.2 0.2"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><box size="0.1 0.1 0.25"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="link_3">
    <inertial>
      <origin xyz="0 -0.030 0.070" rpy="0.1 0 0.2"/>
      <mass value="3.0"/>
      <inertia ixx="0.06" ixy="0.0015" ixz="0" iyy="0.06" iyz="0.0009" izz="0.036"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/arm_description/meshes/box.stl" scale="0.08 0.08 0.15"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/arm_description/meshes/box.stl" scale="0.08 0.08 0.15"/></geometry>
    </collision>
  </link>
  <link name="link_4">
    <inertial>
      <origin xyz="0 -0.000 0.080" rpy="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.054" ixy="0.00135" ixz="0" iyy="0.054" iyz="0.00081" izz="0.0324"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/arm_description/meshes/box.stl" scale="0.08 0.08 0.15"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0.02 0.1" rpy="0 0 1.5707963267948966"/>
      <geometry><mesh filename="meshes/upper.stl" scale="0.2 0.2 0.2"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </visual>
  </link>
  <link name="link_5">
    <inertial>
      <origin xyz="0 -0.030 0.090" rpy="0 0 0"/>
      <mass value="1.7"/>
      <inertia ixx="0.034" ixy="0.00085" ixz="0" iyy="0.034" iyz="0.00051" izz="0.0204"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/arm_description/meshes/box.stl" scale="0.08 0.08 0.15"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/arm_description/meshes/box.stl" scale="0.08 0.08 0.15"/></geometry>
    </collision>
  </link>
  <link name="link_6">
    <inertial>
      <origin xyz="0 -0.000 0.100" rpy="0 0 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.036" ixy="0.0009" ixz="0" iyy="0.036" iyz="0.00054" izz="0.0216"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/arm_description/meshes/box.stl" scale="0.08 0.08 0.15"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/arm_description/meshes/box.stl" scale="0.08 0.08 0.15"/></geometry>
    </collision>
  </link>
  <link name="link_7">
    <inertial>
      <origin xyz="0 -0.030 0.110" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.006" ixy="0.00015" ixz="0" iyy="0.006" iyz="9e-05" izz="0.0036"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/arm_description/meshes/box.stl" scale="0.08 0.08 0.15"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/arm_description/meshes/box.stl" scale="0.08 0.08 0.15"/></geometry>
    </collision>
  </link>
  <link name="link_7_cover">
    <inertial>
      <origin xyz="0.01 0.02 0.03" rpy="0 0.3 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0002" ixy="0.00001" ixz="0" iyy="0.00025" iyz="0" izz="0.00015"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.04 0.02"/></geometry>
    </visual>
  </link>
  <link name="link_ee"/>
  <joint name="joint_1" type="revolute">
    <origin xyz="0 0 0.1575" rpy="0 0 0"/>
    <parent link="link_0"/>
    <child link="link_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="100" velocity="2"/>
  </joint>
  <joint name="joint_2" type="revolute">
    <origin xyz="0 0 0.2025" rpy="0 0 0"/>
    <parent link="link_1"/>
    <child link="link_2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="100" velocity="2"/>
  </joint>
  <joint name="joint_3" type="revolute">
    <origin xyz="0 0 0.2045" rpy="0 0 0"/>
    <parent link="link_2"/>
    <child link="link_3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="100" velocity="2"/>
  </joint>
  <joint name="joint_4" type="revolute">
    <origin xyz="0 0 0.2155" rpy="0 0 0"/>
    <parent link="link_3"/>
    <child link="link_4"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.9" upper="2.9" effort="100" velocity="2"/>
  </joint>
  <joint name="joint_5" type="revolute">
    <origin xyz="0 0 0.1845" rpy="0 0 0"/>
    <parent link="link_4"/>
    <child link="link_5"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="100" velocity="2"/>
  </joint>
  <joint name="joint_6" type="revolute">
    <origin xyz="0 0 0.2155" rpy="0 0 0"/>
    <parent link="link_5"/>
    <child link="link_6"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="100" velocity="2"/>
  </joint>
  <joint name="joint_7" type="revolute">
    <origin xyz="0 0 0.081" rpy="0 0 0"/>
    <parent link="link_6"/>
    <child link="link_7"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="100" velocity="2"/>
  </joint>
  <joint name="joint_cover" type="fixed">
    <origin xyz="0.03 0 0.02" rpy="0.2 0 0.1"/>
    <parent link="link_7"/>
    <child link="link_7_cover"/>
  </joint>
  <joint name="joint_ee" type="fixed">
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <parent link="link_7"/>
    <child link="link_ee"/>
  </joint>
</robot>
