000
<robot name="large">
  <link name="a"/><link name="b"/><link name="c"/>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><origin xyz="1e308 1e308 0" rpy="0 0 1"/><axis xyz="1e300 1e300 0"/>
    <limit lower="-1e308" upper="1e308" effort="1" velocity="1"/></joint>
  <joint name="j2" type="prismatic"><parent link="b"/><child link="c"/><origin xyz="1e308 0 0"/><axis xyz="0 0 0"/></joint>
</robot>
