<?xml version="1.0"?>
<robot name="unknown_tags">
  <link name="base"/>
  <link name="a">
    <sensor_thing name="camera"/>
  </link>
  <gazebo reference="a"/>
  <frobnicate/>
  <joint name="j1" type="continuous">
    <parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
    <springiness value="3"/>
  </joint>
</robot>
