002
<?xml version="1.0"?>
<!-- written by poecal: POE model as a URDF; link_0 is {S}, tool is {T} -->
<robot name="ur5">
  <link name="link_0">
    <visual>
      <origin xyz="0 0 0" rpy="0 -0 0"/>
      <geometry><mesh filename="package://alpha/meshes/a.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <link name="link_1">
    <visual>
      <origin xyz="0 0 0.089159000000000002" rpy="1.5707963267948966 -0 0"/>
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
      <origin xyz="-0.42499999999999999 0 5.4594141982589437e-18" rpy="0 -0 0"/>
      <geometry><mesh filename="package://alpha/meshes/a.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0 5.4594141982589437e-18 0.089159000000000002" rpy="1.5707963267948966 -0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="0" velocity="0"/>
  </joint>
  <link name="link_3">
    <visual>
      <origin xyz="-0.080535406949741997 0.38389335853520501 5.4594141982589437e-18" rpy="0 -0 -1.3640092152927665"/>
      <geometry><mesh filename="package://alpha/meshes/a.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <joint name="joint_3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="-0.42499999999999999 0 0" rpy="-1.5407439555097887e-33 -0 1.3640092152927665"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="0" velocity="0"/>
  </joint>
  <link name="link_4">
    <visual>
      <origin xyz="0 0 0.10915" rpy="1.5707963267948966 -0 -1.4621297244097127"/>
      <geometry><mesh filename="package://alpha/meshes/a.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <joint name="joint_4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="-0.080535406949741997 0.38389335853520501 0" rpy="0 -0 0.098120509116946086"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="0" velocity="0"/>
  </joint>
  <link name="link_5">
    <visual>
      <origin xyz="-6.6653512359431436e-19 0 0.0054910000000000089" rpy="-1.5707963267948966 -0 -1.4380243898388303"/>
      <geometry><mesh filename="package://alpha/meshes/a.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <joint name="joint_5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="-0.0886331038800212 -0.0096695489860371131 0.10915000000000001" rpy="1.5707963267948961 -1.4380243898388303 -1.4621297244097122"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="0" velocity="0"/>
  </joint>
  <link name="link_6">
    <visual>
      <origin xyz="0 0 0.19145000000000001" rpy="0 -0 -1.5775150999671246"/>
      <geometry><mesh filename="package://alpha/meshes/a.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <joint name="joint_6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="-0.10818934324674211 -0.014449515834055515 0.0054910000000000028" rpy="1.5707963267948875 1.5640775536226685 1.7035682637509537"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="0" velocity="0"/>
  </joint>
  <link name="tool"/>
  <joint name="tool_joint" type="fixed">
    <parent link="link_6"/>
    <child link="tool"/>
    <origin xyz="0 0 0.19145000000000001" rpy="0 -0 -1.5775150999671246"/>
  </joint>
</robot>
