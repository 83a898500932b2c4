<?xml version="1.0"?>
<!-- The acrobot (Spong 1995): two 1 m, 1 kg rods on horizontal axes, hanging at q = 0. Only the
     elbow has a motor (the shoulder's effort limit is 0: passive); with `actuated: [elbow]` a
     shooting problem's control is the elbow torque alone. Damping and friction are used only
     when a problem asks for them (`damping: urdf`, `friction: urdf`). -->
<robot name="acrobot">
  <link name="base"/>
  <link name="upper">
    <inertial>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.0833" iyy="0.0833" izz="0.001" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="1.0"/></geometry>
    </visual>
  </link>
  <link name="lower">
    <inertial>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.0833" iyy="0.0833" izz="0.001" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="1.0"/></geometry>
    </visual>
  </link>
  <link name="tip"/>
  <joint name="shoulder" type="continuous">
    <parent link="base"/>
    <child link="upper"/>
    <axis xyz="0 1 0"/>
    <limit effort="0" velocity="20.0"/>
    <dynamics damping="0.05" friction="0.1"/>
  </joint>
  <joint name="elbow" type="continuous">
    <origin xyz="0 0 -1.0" rpy="0 0 0"/>
    <parent link="upper"/>
    <child link="lower"/>
    <axis xyz="0 1 0"/>
    <limit effort="20.0" velocity="20.0"/>
    <dynamics damping="0.05" friction="0.1"/>
  </joint>
  <joint name="tip_joint" type="fixed">
    <origin xyz="0 0 -1.0" rpy="0 0 0"/>
    <parent link="lower"/>
    <child link="tip"/>
  </joint>
</robot>
