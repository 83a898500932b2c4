<?xml version="1.0"?>
<!--
  Planar 3-link arm for tests: three revolute joints about z, link lengths 0.5, 0.4, 0.3 m
  along x. Closed form: x = l1 c1 + l2 c12 + l3 c123, y = l1 s1 + l2 s12 + l3 s123,
  yaw = q1 + q2 + q3 at the frame planar_tip.
-->
<robot name="planar_3link">
  <link name="planar_base"/>
  <joint name="planar_j1" type="revolute">
    <parent link="planar_base"/>
    <child link="planar_link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="10" velocity="2"/>
  </joint>
  <link name="planar_link_1">
    <collision><origin xyz="0.25 0 0" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.03" length="0.5"/></geometry></collision>
  </link>
  <joint name="planar_j2" type="revolute">
    <parent link="planar_link_1"/>
    <child link="planar_link_2"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="10" velocity="2"/>
  </joint>
  <link name="planar_link_2">
    <collision><origin xyz="0.2 0 0" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.03" length="0.4"/></geometry></collision>
  </link>
  <joint name="planar_j3" type="revolute">
    <parent link="planar_link_2"/>
    <child link="planar_link_3"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="10" velocity="2"/>
  </joint>
  <link name="planar_link_3">
    <collision><origin xyz="0.15 0 0" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.03" length="0.3"/></geometry></collision>
  </link>
  <joint name="planar_tip_joint" type="fixed">
    <parent link="planar_link_3"/>
    <child link="planar_tip"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>
  <link name="planar_tip"/>
</robot>
