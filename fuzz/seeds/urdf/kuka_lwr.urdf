<?xml version="1.0"?>
<!--
  KUKA LWR 4 (7 DoF), written for oxotica from the published kinematic parameters:
  joint axes z, -y, z, y, z, -y, z; link offsets base->A2 0.3105 m (A1 at 0.11 m),
  A2->A4 0.4 m, A4->A6 0.39 m, A6->flange 0.078 m, so at q = 0 the flange is 1.1785 m
  above the base. Position limits +-170/120/170/120/170/120/170 deg, velocity limits
  110/110/128/128/204/184/184 deg/s. Equivalent standard DH table (a = 0 for all):
  d = 0.3105, 0, 0.4, 0, 0.39, 0, 0.078; alpha = pi/2, -pi/2, -pi/2, pi/2, pi/2, -pi/2, 0.
  Collision geometry is primitive: capsules along the links (URDF 1.1, hence the
  version attribute; parry computes their distances exactly), a cylinder base, boxes for the
  gripper. Visuals are cylinders. Tool: a parallel gripper with a
  spray nozzle in its palm; frames lwr_spray_nozzle and lwr_grasp_frame approach along +z.
-->
<robot name="kuka_lwr" version="1.1">
  <material name="lwr_orange"><color rgba="1.0 0.45 0.0 1.0"/></material>
  <material name="lwr_grey"><color rgba="0.5 0.5 0.5 1.0"/></material>
  <link name="lwr_base_link">
    <visual><origin xyz="0 0 0.055" rpy="0 0 0"/><geometry><cylinder radius="0.07" length="0.11"/></geometry><material name="lwr_orange"/></visual>
    <collision><origin xyz="0 0 0.055" rpy="0 0 0"/><geometry><cylinder radius="0.07" length="0.11"/></geometry></collision>
  </link>
  <joint name="lwr_a1" type="revolute">
    <parent link="lwr_base_link"/>
    <child link="lwr_link_1"/>
    <origin xyz="0 0 0.11" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.967060" upper="2.967060" effort="176" velocity="1.919862"/>
  </joint>
  <link name="lwr_link_1">
    <visual><origin xyz="0 0 0.10025" rpy="0 0 0"/><geometry><cylinder radius="0.07" length="0.2005"/></geometry><material name="lwr_orange"/></visual>
    <collision><origin xyz="0 0 0.10025" rpy="0 0 0"/><geometry><capsule radius="0.07" length="0.2005"/></geometry></collision>
  </link>
  <joint name="lwr_a2" type="revolute">
    <parent link="lwr_link_1"/>
    <child link="lwr_link_2"/>
    <origin xyz="0 0 0.2005" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.094395" upper="2.094395" effort="176" velocity="1.919862"/>
  </joint>
  <link name="lwr_link_2">
    <visual><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><cylinder radius="0.07" length="0.2"/></geometry><material name="lwr_orange"/></visual>
    <collision><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><capsule radius="0.07" length="0.2"/></geometry></collision>
  </link>
  <joint name="lwr_a3" type="revolute">
    <parent link="lwr_link_2"/>
    <child link="lwr_link_3"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.967060" upper="2.967060" effort="100" velocity="2.234021"/>
  </joint>
  <link name="lwr_link_3">
    <visual><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><cylinder radius="0.07" length="0.2"/></geometry><material name="lwr_orange"/></visual>
    <collision><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><capsule radius="0.07" length="0.2"/></geometry></collision>
  </link>
  <joint name="lwr_a4" type="revolute">
    <parent link="lwr_link_3"/>
    <child link="lwr_link_4"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.094395" upper="2.094395" effort="100" velocity="2.234021"/>
  </joint>
  <link name="lwr_link_4">
    <visual><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><cylinder radius="0.07" length="0.2"/></geometry><material name="lwr_orange"/></visual>
    <collision><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><capsule radius="0.07" length="0.2"/></geometry></collision>
  </link>
  <joint name="lwr_a5" type="revolute">
    <parent link="lwr_link_4"/>
    <child link="lwr_link_5"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.967060" upper="2.967060" effort="100" velocity="3.560472"/>
  </joint>
  <link name="lwr_link_5">
    <visual><origin xyz="0 0 0.095" rpy="0 0 0"/><geometry><cylinder radius="0.065" length="0.19"/></geometry><material name="lwr_orange"/></visual>
    <collision><origin xyz="0 0 0.095" rpy="0 0 0"/><geometry><capsule radius="0.065" length="0.19"/></geometry></collision>
  </link>
  <joint name="lwr_a6" type="revolute">
    <parent link="lwr_link_5"/>
    <child link="lwr_link_6"/>
    <origin xyz="0 0 0.19" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.094395" upper="2.094395" effort="38" velocity="3.211406"/>
  </joint>
  <link name="lwr_link_6">
    <visual><origin xyz="0 0 0.039" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.078"/></geometry><material name="lwr_orange"/></visual>
    <collision><origin xyz="0 0 0.039" rpy="0 0 0"/><geometry><capsule radius="0.06" length="0.078"/></geometry></collision>
  </link>
  <joint name="lwr_a7" type="revolute">
    <parent link="lwr_link_6"/>
    <child link="lwr_link_7"/>
    <origin xyz="0 0 0.078" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.967060" upper="2.967060" effort="38" velocity="3.211406"/>
  </joint>
  <link name="lwr_link_7">
    <visual><origin xyz="0 0 -0.01" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.02"/></geometry><material name="lwr_orange"/></visual>
    <collision><origin xyz="0 0 -0.01" rpy="0 0 0"/><geometry><capsule radius="0.04" length="0.02"/></geometry></collision>
  </link>
  <joint name="lwr_flange_joint" type="fixed">
    <parent link="lwr_link_7"/>
    <child link="lwr_flange"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="lwr_flange"/>
  <!-- Tool: gripper palm (box) with two fingers; the spray nozzle sits in the palm. -->
  <joint name="lwr_gripper_joint" type="fixed">
    <parent link="lwr_flange"/>
    <child link="lwr_gripper"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="lwr_gripper">
    <visual><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><box size="0.1 0.12 0.08"/></geometry><material name="lwr_grey"/></visual>
    <collision><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><box size="0.1 0.12 0.08"/></geometry></collision>
    <collision><origin xyz="0 0.05 0.13" rpy="0 0 0"/><geometry><box size="0.03 0.015 0.1"/></geometry></collision>
    <collision><origin xyz="0 -0.05 0.13" rpy="0 0 0"/><geometry><box size="0.03 0.015 0.1"/></geometry></collision>
  </link>
  <joint name="lwr_spray_nozzle_joint" type="fixed">
    <parent link="lwr_gripper"/>
    <child link="lwr_spray_nozzle"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>
  <link name="lwr_spray_nozzle">
    <collision><origin xyz="0 0 -0.01" rpy="0 0 0"/><geometry><capsule radius="0.012" length="0.02"/></geometry></collision>
  </link>
  <joint name="lwr_grasp_joint" type="fixed">
    <parent link="lwr_gripper"/>
    <child link="lwr_grasp_frame"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
  </joint>
  <link name="lwr_grasp_frame"/>
</robot>
