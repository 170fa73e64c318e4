<?xml version="1.0"?>
<robot name="arm">
  <!-- <joint name="j1"> in a comment is no joint -->
  <link name="base"><visual><geometry><box size="0 1 1"/></geometry><material name="뿆ey"><color rgba="0.5 0.5 0.5 3"/></material></visual></link>
  <link name='l1'/><link name="l2"/><link name="l3"/><link name="tool"/>
  <joint type='revolute' name='j1'><parent link='base'/><child link='l1'/><origin rpy='0 0 0' xyz='0 0 0.3'></origin><axis xyz='0 0 1'></axis>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="j&#50;" type="continuous"><parent link="l1"/><child link="l2"/><origin xyz="0.4 0 0" rpy="0 1.5707963267948966 0"/>럂xis xyz="0 1 0"/></joint>
  <joint name="j3" type="prismatic"><parent link="l2"/><child link="l3"/><origin xyz="0.3 0 0"/>휒뇲s xyz="1 0 0"/>
    <limit lower="0" upper="0.2" effort="1" velocity="1"/></joint>
  <joint name="t" type="fixed"><parent link="l3"/><child link="tool"/>컴컴컴횭컴컴컴컴컴�<origin xyz="0 0 0.1"/></joint>
  <transmission name="tr1"><joint name="j1"><hardwareInterface>x</hardwareInterface></joint></transmission>
  <gazebo reference="l1"><![CDATA[ <joint n">
  <!-- <joint name="j1"> in a comment is no joint -->
  <link name="base"><visual><geometry><box size="0 1 1"/></geometry><material name="뾦ey"ame="j3"> ]]></gazebo>
</robot>
