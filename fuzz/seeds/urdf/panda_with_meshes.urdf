<?xml version="1.0" encoding="utf-8"?>
<!-- Test model in the shape of a vendor URDF (meshes, transmissions, gazebo tags, safety
     controllers). Kinematics: Franka Emika Panda, published parameters. Meshes are not shipped. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="panda">
  <link name="panda_link0">
    <visual><geometry><mesh filename="package://franka_description/meshes/visual/link0.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://franka_description/meshes/collision/link0.stl" scale="1 1 1"/></geometry></collision>
    <inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="2.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="panda_link1">
    <visual><geometry><mesh filename="package://franka_description/meshes/visual/link1.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://franka_description/meshes/collision/link1.stl" scale="1 1 1"/></geometry></collision>
    <inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="2.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="panda_link2">
    <visual><geometry><mesh filename="package://franka_description/meshes/visual/link2.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://franka_description/meshes/collision/link2.stl" scale="1 1 1"/></geometry></collision>
    <inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="2.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="panda_link3">
    <visual><geometry><mesh filename="package://franka_description/meshes/visual/link3.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://franka_description/meshes/collision/link3.stl" scale="1 1 1"/></geometry></collision>
    <inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="2.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="panda_link4">
    <visual><geometry><mesh filename="package://franka_description/meshes/visual/link4.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://franka_description/meshes/collision/link4.stl" scale="1 1 1"/></geometry></collision>
    <inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="2.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="panda_link5">
    <visual><geometry><mesh filename="package://franka_description/meshes/visual/link5.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://franka_description/meshes/collision/link5.stl" scale="1 1 1"/></geometry></collision>
    <inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="2.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="panda_link6">
    <visual><geometry><mesh filename="package://franka_description/meshes/visual/link6.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://franka_description/meshes/collision/link6.stl" scale="1 1 1"/></geometry></collision>
    <inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="2.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="panda_link7">
    <visual><geometry><mesh filename="package://franka_description/meshes/visual/link7.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://franka_description/meshes/collision/link7.stl" scale="1 1 1"/></geometry></collision>
    <inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="2.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="panda_link8">
    <visual><geometry><mesh filename="package://franka_description/meshes/visual/link8.dae"/></geometry></visual>
    <collision><geometry><mesh filename="package://franka_description/meshes/collision/link8.stl" scale="1 1 1"/></geometry></collision>
    <inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="2.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="panda_joint1" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8873" soft_upper_limit="2.8873"/>
    <origin rpy="0 0 0" xyz="0 0 0.333"/>
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <axis xyz="0 0 1"/>
    <limit effort="87" lower="-2.8973" upper="2.8973" velocity="2.175"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <transmission name="panda_tran1"><type>transmission_interface/SimpleTransmission</type><joint name="panda_joint1"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint><actuator name="panda_motor1"><mechanicalReduction>1</mechanicalReduction></actuator></transmission>
  <joint name="panda_joint2" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-1.7528" soft_upper_limit="1.7528"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0"/>
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <axis xyz="0 0 1"/>
    <limit effort="87" lower="-1.7628" upper="1.7628" velocity="2.175"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <transmission name="panda_tran2"><type>transmission_interface/SimpleTransmission</type><joint name="panda_joint2"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint><actuator name="panda_motor2"><mechanicalReduction>1</mechanicalReduction></actuator></transmission>
  <joint name="panda_joint3" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8873" soft_upper_limit="2.8873"/>
    <origin rpy="1.5707963267948966 0 0" xyz="0 -0.316 0"/>
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <axis xyz="0 0 1"/>
    <limit effort="87" lower="-2.8973" upper="2.8973" velocity="2.175"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <transmission name="panda_tran3"><type>transmission_interface/SimpleTransmission</type><joint name="panda_joint3"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint><actuator name="panda_motor3"><mechanicalReduction>1</mechanicalReduction></actuator></transmission>
  <joint name="panda_joint4" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-3.0618000000000003" soft_upper_limit="-0.0798"/>
    <origin rpy="1.5707963267948966 0 0" xyz="0.0825 0 0"/>
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <axis xyz="0 0 1"/>
    <limit effort="87" lower="-3.0718" upper="-0.0698" velocity="2.175"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <transmission name="panda_tran4"><type>transmission_interface/SimpleTransmission</type><joint name="panda_joint4"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint><actuator name="panda_motor4"><mechanicalReduction>1</mechanicalReduction></actuator></transmission>
  <joint name="panda_joint5" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8873" soft_upper_limit="2.8873"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="-0.0825 0.384 0"/>
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <axis xyz="0 0 1"/>
    <limit effort="87" lower="-2.8973" upper="2.8973" velocity="2.175"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <transmission name="panda_tran5"><type>transmission_interface/SimpleTransmission</type><joint name="panda_joint5"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint><actuator name="panda_motor5"><mechanicalReduction>1</mechanicalReduction></actuator></transmission>
  <joint name="panda_joint6" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-0.0075000000000000015" soft_upper_limit="3.7425"/>
    <origin rpy="1.5707963267948966 0 0" xyz="0 0 0"/>
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <axis xyz="0 0 1"/>
    <limit effort="87" lower="-0.0175" upper="3.7525" velocity="2.175"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <transmission name="panda_tran6"><type>transmission_interface/SimpleTransmission</type><joint name="panda_joint6"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint><actuator name="panda_motor6"><mechanicalReduction>1</mechanicalReduction></actuator></transmission>
  <joint name="panda_joint7" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8873" soft_upper_limit="2.8873"/>
    <origin rpy="1.5707963267948966 0 0" xyz="0.088 0 0"/>
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <axis xyz="0 0 1"/>
    <limit effort="87" lower="-2.8973" upper="2.8973" velocity="2.175"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <transmission name="panda_tran7"><type>transmission_interface/SimpleTransmission</type><joint name="panda_joint7"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint><actuator name="panda_motor7"><mechanicalReduction>1</mechanicalReduction></actuator></transmission>
  <joint name="panda_joint8" type="fixed"><origin rpy="0 0 0" xyz="0 0 0.107"/><parent link="panda_link7"/><child link="panda_link8"/></joint>
  <gazebo reference="panda_link1"><material>Gazebo/White</material></gazebo>
</robot>
