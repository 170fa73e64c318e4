002
<?xml version="1.0"?>
<!-- written by poecal: POE model as a URDF; link_0 is {S}, tool is {T} -->
<robot name="scara">
  <link name="link_0">
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0"/>
      <geometry><mesh filename="package://alpha/meshes/a.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <link name="link_1">
    <visual>
      <origin xyz="0.32500000000000001 0 0.40000000000000002" rpy="0 -0 0"/>
      <geometry><mesh filename="package://alpha/meshes/a.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <joint name="joint_1" type="revolute">
    <parent link="link_0"/>
    <child link="link_1"/>
    <origin xyz="0 0 0" rpy="0 -0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="0" velocity="0"/>
  </joint>
  <link name="link_2">
    <visual>
      <origin xyz="0 0.27500000000000008 0.40000000000000002" rpy="3.1415926535897931 -0 1.5707963267948966"/>
      <geometry><mesh filename="package://alpha/meshes/a.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0.32500000000000001 0 0" rpy="0 -0 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="0" velocity="0"/>
  </joint>
  <link name="link_3">
    <visual>
      <origin xyz="0.60000000000000009 4.8985871965894131e-17 -0.40000000000000002" rpy="0 -0 0"/>
      <geometry><mesh filename="package://alpha/meshes/a.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <joint name="joint_3" type="prismatic">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0 -0.32500000000000001 0" rpy="3.1415926535897931 -0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.29999999999999999" effort="0" velocity="0"/>
  </joint>
  <link name="link_4">
    <visual>
      <origin xyz="7.3467040693070969e-49 0 -0.30000000000000004" rpy="0 -0 1.5707963267948966"/>
      <geometry><mesh filename="package://alpha/meshes/a.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <joint name="joint_4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0.60000000000000009 4.8985871965894131e-17 0" rpy="0 -0 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="0" velocity="0"/>
  </joint>
  <link name="tool"/>
  <joint name="tool_joint" type="fixed">
    <parent link="link_4"/>
    <child link="tool"/>
    <origin xyz="7.3467040693070969e-49 0 -0.30000000000000004" rpy="0 -0 1.5707963267948966"/>
  </joint>
</robot>
