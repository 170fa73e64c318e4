002
<?xml version="1.0"?>
<!-- written by poecal: POE model as a URDF; link_0 is {S}, tool is {T} -->
<robot name="kr500">
  <link name="link_0">
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0"/>
      <geometry><mesh filename="package://alpha/meshes/a.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <link name="link_1">
    <visual>
      <origin xyz="0.5 1.2797559051089841e-16 -1.0449999999999999" rpy="1.5707963267948968 -0 0"/>
      <geometry><mesh filename="package://alpha/meshes/a.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <joint name="joint_1" type="revolute">
    <parent link="link_0"/>
    <child link="link_1"/>
    <origin xyz="0 0 0" rpy="3.1415926535897931 -0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="0" velocity="0"/>
  </joint>
  <link name="link_2">
    <visual>
      <origin xyz="0.56109067823626213 1.1726795175137881 6.398779525544918e-17" rpy="0 -0 1.1245214871810263"/>
      <geometry><mesh filename="package://alpha/meshes/a.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0.5 1.919633857663476e-16 -1.0449999999999999" rpy="-1.5707963267948968 0.44627483961387038 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="0" velocity="0"/>
  </joint>
  <link name="link_3">
    <visual>
      <origin xyz="0.011469265208587931 0.053790853828277641 6.3987795255449193e-17" rpy="-1.5707963267948966 -0 1.3607225096768256"/>
      <geometry><mesh filename="package://alpha/meshes/a.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <joint name="joint_3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0.56109067823626213 1.1726795175137881 0" rpy="0 -0 -0.2362010224957993"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="0" velocity="0"/>
  </joint>
  <link name="link_4">
    <visual>
      <origin xyz="0 0 -1.5249999999999997" rpy="-1.5707963267948968 -0 1.5707963267948966"/>
      <geometry><mesh filename="package://alpha/meshes/a.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <joint name="joint_4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0.50047702728383459 -0.050475193522521167 3.3371625276765356e-17" rpy="0 1.5707963267948966 -0.21007381711807099"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="0" velocity="0"/>
  </joint>
  <link name="link_5">
    <visual>
      <origin xyz="0 0 1.2675094371175104e-16" rpy="-1.5707963267948966 -0 1.0047414180026351"/>
      <geometry><mesh filename="package://alpha/meshes/a.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <joint name="joint_5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="1.2675094371175106e-16 0 -1.5249999999999997" rpy="-1.5707963267948968 -1.0047414180026351 1.5707963267948968"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="0" velocity="0"/>
  </joint>
  <link name="link_6">
    <visual>
      <origin xyz="0 0 -1.8149999999999997" rpy="3.1415926535897931 -0 1.5707963267948966"/>
      <geometry><mesh filename="package://alpha/meshes/a.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <joint name="joint_6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="1.287135556493558 -0.81786738485528199 3.3371625276765356e-17" rpy="0 1.5707963267948966 -0.56605490879226161"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="0" velocity="0"/>
  </joint>
  <link name="tool"/>
  <joint name="tool_joint" type="fixed">
    <parent link="link_6"/>
    <child link="tool"/>
    <origin xyz="0 0 -1.8149999999999997" rpy="3.1415926535897931 -0 1.5707963267948966"/>
  </joint>
</robot>
