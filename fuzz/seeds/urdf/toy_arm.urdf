<?xml version="1.0"?>
<!-- A vendor-style URDF: every link's collision geometry is a mesh named by package:// (STL,
     OBJ, and a COLLADA file in millimetres), as robot vendors ship them. For oxotica's tests. -->
<robot name="toy_arm">
  <material name="steel"><color rgba="0.6 0.6 0.65 1"/></material>
  <link name="base">
    <visual><origin xyz="0 0 0.05"/><geometry><mesh filename="package://toy_arm_description/meshes/base.obj"/></geometry><material name="steel"/></visual>
    <collision><origin xyz="0 0 0.05"/><geometry><mesh filename="package://toy_arm_description/meshes/base.obj"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="link_1"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="10" velocity="2"/>
  </joint>
  <link name="link_1">
    <collision><origin xyz="0 0 0.15"/><geometry><mesh filename="package://toy_arm_description/meshes/link.stl"/></geometry></collision>
  </link>
  <joint name="j2" type="revolute">
    <parent link="link_1"/><child link="link_2"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="10" velocity="2"/>
  </joint>
  <link name="link_2">
    <visual><origin xyz="0 0 0.15"/><geometry><mesh filename="package://toy_arm_description/meshes/link.dae" scale="1 1 1"/></geometry><material name="orange"><color rgba="1 0.5 0 1"/></material></visual>
    <collision><origin xyz="0 0 0.15"/><geometry><mesh filename="package://toy_arm_description/meshes/link.dae"/></geometry></collision>
  </link>
  <joint name="j3" type="revolute">
    <parent link="link_2"/><child link="link_3"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="10" velocity="2"/>
  </joint>
  <link name="link_3">
    <collision><origin xyz="0 0 0.15"/><geometry><mesh filename="package://toy_arm_description/meshes/link.stl"/></geometry></collision>
  </link>
  <joint name="j4" type="revolute">
    <parent link="link_3"/><child link="link_4"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="10" velocity="2"/>
  </joint>
  <link name="link_4">
    <collision><origin xyz="0 0 0.075"/><geometry><mesh filename="package://toy_arm_description/meshes/link.stl" scale="1 1 0.5"/></geometry></collision>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="link_4"/><child link="tool"/>
    <origin xyz="0 0 0.15"/>
  </joint>
  <link name="tool"/>
</robot>
