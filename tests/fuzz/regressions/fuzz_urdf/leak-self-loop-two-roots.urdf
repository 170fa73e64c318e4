003
<?xml version="1.0"?>
<robot name="types">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="world"/>
  <link name="base"><visual><geometry><mesh filename="package://robot_description/meshes/r.stl"/></geometry><material name="grey"/></visual></link>
  <link name="l1"><visual><origin xyz="0 0 0.1" rpy="0 0 1"/><geometry><mesh filename="package://alpha/meshes/a.stl" scale="0.001 0.001 0.001"/></geometry></visual></link>
  <link name="l2"><visual><geometry><mesh filename="package://beta/b.dae"/></geometry></visual></link>
  <link name="l3"><visual><geometry><mesh filename="u.stl"/></geometry></visual><visual><geometry><box size="1 1 1"/></geometry></visual></link>
  <link name="tool"><visual><geometry><mes ihflename="file://u.stl"/></geometry></visual></link>
  <joint name="mount" type="fixed"><parent link="world"/><child link="base"/><origin xyz="0.1 -0.2 0.3" rpy="0.1 0.2 0.3"/></joint>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.4" rpy="0 0.3 0"/>
    <axis xyz="0 0.6 0.8"/><limit lower="-1.5" upper="2.5" effort="1" velocity="1"/></joint>
  <joint name="j2" type="prismatic"><parent link="l1"/><child link="l2"/><origin xyz="0.2 0.1 0" rpy="0 0 -0.7"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="0.3" effort="1" velocity="1"/></joint>
  <joint name="j3" type="continuous"><parent link="l1"/><child link="l1"/><origin xyz="0 0 0.25" rpy="-0.4 0.5 0.6"/><axis xyz="0 0 -1"/></joint>
  <joint name="tool_joint" type="fixed"><parent link="l3"/><child link="tool"/><origin xyz="0.01 0.02 0.1"/></joint>
</robot>
