<?xml version="1.0"?>
<!-- A pendulum for the swing-up: 1 kg at 0.5 m below a horizontal axis, a thin rod, and a
     motor too weak (2 N m against m g l = 4.9 N m) to lift it directly: it has to pump. -->
<robot name="pendulum">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.001" iyy="0.001" izz="0.0001" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.01" length="0.5"/></geometry>
    </visual>
  </link>
  <joint name="swing" type="continuous">
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 1 0"/>
    <limit effort="2.0" velocity="20.0"/>
  </joint>
</robot>
