002
<?xml version="1.0"?>
<robot name="r">
  <link name="a"/>
  <link name="b"><visual><geometry><box size="1 1 1"/></geometry><material name="m%s"><color rgba="1 %n 0 1"/></material></visual></link>
  <joint name="j" type="revolute">
    <parent link="a"/><child link="b"/>
    <origin xyz="0 0 %n%n%n%n%s%s%s" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
