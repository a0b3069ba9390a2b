<?xml version="1.0"?>
<!-- Written for RStation's tests: COLLADA meshes, which MuJoCo 2.2 cannot read, on the base
     and two links; two different files are both named wedge.dae (../../../render/data/ and
     meshes/dae/), so the STL files converted from them must get different names. -->
<robot name="dae_arm">
  <link name="base">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="../../../render/data/wedge.dae" scale="0.1 0.1 0.1"/></geometry>
    </visual>
  </link>
  <link name="arm">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0.5"/>
      <geometry><mesh filename="../../../render/data/wedge.dae" scale="0.1 0.1 0.1"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/dae/wedge.dae"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <geometry><box size="0.2 0.05 0.05"/></geometry>
    </collision>
  </link>
  <link name="forearm">
    <inertial>
      <origin xyz="0.08 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.006"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/dae/wedge.dae"/></geometry>
    </visual>
  </link>
  <joint name="shoulder" type="revolute">
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="100" velocity="2"/>
  </joint>
  <joint name="elbow" type="revolute">
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <parent link="arm"/>
    <child link="forearm"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="100" velocity="2"/>
  </joint>
</robot>
