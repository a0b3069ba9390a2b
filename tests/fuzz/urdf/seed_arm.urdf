<?xml version="1.0"?>
<!-- A small arm with every joint kind the importer reads: a revolute waist, a continuous
     shoulder, a prismatic slide, a fixed tool; a rotated inertial frame; meshes by
     package:// (on the search path) and by a path relative to this file. -->
<robot name="arm">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="base_link"/>
  <link name="waist">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.02"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0.3"/>
      <geometry><mesh filename="package://arm_description/meshes/box.stl" scale="0.1 0.1 0.2"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0.3"/>
      <geometry><mesh filename="package://arm_description/meshes/box.stl" scale="0.1 0.1 0.2"/></geometry>
    </collision>
  </link>
  <link name="upper">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0.1 0.2 0.3"/>
      <mass value="3.0"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0" iyy="0.04" iyz="0.002" izz="0.04"/>
    </inertial>
    <visual>
      <geometry><mesh filename="meshes/upper.stl"/></geometry>
    </visual>
  </link>
  <link name="slider">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <link name="tool0"/>
  <joint name="waist_joint" type="revolute">
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="waist"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="150" velocity="2.5"/>
  </joint>
  <joint name="shoulder" type="continuous">
    <origin xyz="0 0.1 0.2" rpy="1.5707963267948966 0 0"/>
    <parent link="waist"/>
    <child link="upper"/>
    <axis xyz="0 1 1"/>
    <limit effort="80" velocity="3"/>
  </joint>
  <joint name="slide" type="prismatic">
    <origin xyz="0.4 0 0" rpy="0 0.5 0"/>
    <parent link="upper"/>
    <child link="slider"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.25" effort="200" velocity="0.5"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <parent link="slider"/>
    <child link="tool0"/>
  </joint>
</robot>
