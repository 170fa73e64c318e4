<?xml version="1.0"?>
<!-- no origins, no axes: they are inserted -->
<robot name="arm">
  <link name="base"/>
  <link name="l1"/>
  <link name="l2"/>
  <link name="l3"/>
  <link name="tool"/>
  <link name="camera"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="l1"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
  <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/></joint>
  <joint name="j3" type="prismatic"><parent link="l2"/><child link="l3"/><limit lower="0" upper="0.2" effort="1" velocity="1"/></joint>
  <joint name="t" type="fixed"><parent link="l3"/><child link="tool"/></joint>
  <joint name="cam" type="fixed"><parent link="l1"/><child link="camera"/><origin xyz="0.1 0 0" rpy="0 0 1"/></joint>
</robot>
