<?xml version="1.0"?>
<!--
  A made-up robot exercising every supported joint type, for the Jacobian tests:
  prismatic slider, continuous turret, fixed mount with a skewed rpy, revolute joints about
  oblique axes, a mimic revolute joint following a revolute joint, a mimic revolute joint
  following a prismatic joint, and a side branch (camera pan). Independent joints, in file
  order: mx_slide, mx_turn, mx_shoulder, mx_wrist, mx_camera_pan.
-->
<robot name="mixed_joints">
  <link name="mx_base"/>
  <link name="mx_carriage"/>
  <link name="mx_turret"/>
  <link name="mx_mount"/>
  <link name="mx_upper_arm"/>
  <link name="mx_forearm"/>
  <link name="mx_hand"/>
  <link name="mx_finger"/>
  <link name="mx_tool"/>
  <link name="mx_camera"/>
  <joint name="mx_slide" type="prismatic">
    <parent link="mx_base"/><child link="mx_carriage"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="100" velocity="0.5"/>
  </joint>
  <joint name="mx_turn" type="continuous">
    <parent link="mx_carriage"/><child link="mx_turret"/>
    <origin xyz="0.1 0 0.2" rpy="0 0 0.3"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="mx_mount_joint" type="fixed">
    <parent link="mx_turret"/><child link="mx_mount"/>
    <origin xyz="0 0.05 0.3" rpy="0.2 -0.1 0.4"/>
  </joint>
  <joint name="mx_shoulder" type="revolute">
    <parent link="mx_mount"/><child link="mx_upper_arm"/>
    <origin xyz="0.2 0 0" rpy="0.1 0.2 0.3"/>
    <axis xyz="0 1 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
  <joint name="mx_elbow" type="revolute">
    <parent link="mx_upper_arm"/><child link="mx_forearm"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/>
    <mimic joint="mx_shoulder" multiplier="-0.5" offset="0.2"/>
  </joint>
  <joint name="mx_wrist" type="prismatic">
    <parent link="mx_forearm"/><child link="mx_hand"/>
    <origin xyz="0 0.1 0.3" rpy="0 0.5 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.2" effort="10" velocity="0.2"/>
  </joint>
  <joint name="mx_finger_joint" type="revolute">
    <parent link="mx_hand"/><child link="mx_finger"/>
    <origin xyz="0.05 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
    <mimic joint="mx_wrist" multiplier="2" offset="0.1"/>
  </joint>
  <joint name="mx_tool_joint" type="fixed">
    <parent link="mx_finger"/><child link="mx_tool"/>
    <origin xyz="0 0 0.1" rpy="0.3 0 0"/>
  </joint>
  <joint name="mx_camera_pan" type="revolute">
    <parent link="mx_turret"/><child link="mx_camera"/>
    <origin xyz="-0.1 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="1" velocity="1"/>
  </joint>
</robot>
