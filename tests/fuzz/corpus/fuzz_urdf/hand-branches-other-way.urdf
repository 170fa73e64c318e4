540
<robot name="tree">
  <link name="torso"/><link name="arm1"/><link name="arm2"/><link name="hand"/><link name="head"/><link name="eye"/>
  <joint name="lift" type="prismatic"><parent link="torso"/><child link="arm1"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="0.35" effort="1" velocity="1"/></joint>
  <joint name="shoulder" type="revolute"><parent link="arm1"/><child link="arm2"/><origin xyz="0.1 0 0.2"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="wrist" type="continuous"><parent link="arm2"/><child link="hand"/><origin xyz="0.3 0 0"/><axis xyz="1 0 0"/></joint>
  <joint name="neck" type="revolute"><parent link="torso"/><child link="head"/><origin xyz="0 0 1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="shoulder" multiplier="2" offset="0.1"/></joint>
  <joint name="eye_joint" type="fixed"><parent link="head"/><child link="eye"/><origin xyz="0 0.05 0.1"/></joint>
</robot>
