<?xml version="1.0"?>
<robot name="missing_mesh">
  <link name="base"/>
  <link name="a">
    <visual>
      <geometry><mesh filename="package://nowhere/meshes/a.stl"/></geometry>
    </visual>
  </link>
  <joint name="j1" type="continuous">
    <parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
  </joint>
</robot>
