002
<?xml version="1.0"?>
<robot name="escapes">
  <link name="base"><visual><geometry><mesh filename="../../../outside/secret.stl"/></geometry></visual>
    <visual><geometry><mesh filename="escape/secret.stl"/></geometry></visual>
    <visual><geometry><mesh filename="file://../../bare/x.stl"/></geometry></visual></link>
  <link name="l1"><visual><geometry><mesh filename="package://bare/x.stl"/></geometry></visual>
    <visual><geometry><mesh filename="package://outside/secret.stl"/></geometry></visual>
    <visual><geometry><mesh filename="package://alpha/../../outside/secret.stl"/></geometry></visual>
    <visual><geometry><mesh filename="package://robot_description/../bare/x.stl"/></geometry></visual>
    <visual><geometry><mesh filename="package://../outside/secret.stl"/></geometry></visual>
    <visual><geometry><mesh filename="package:///x.stl"/></geometry></visual>
    <visual><geometry><mesh filename="/etc/hostname"/></geometry></visual>
    <visual><geometry><mesh filename="file:///etc/hostname"/></geometry></visual>
    <visual><geometry><mesh filename="http://example.com/m.stl"/></geometry></visual></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
