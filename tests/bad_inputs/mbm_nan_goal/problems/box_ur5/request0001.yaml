group_name: manipulator
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14]
goal_constraints:
  - joint_constraints:
      - {joint_name: shoulder_pan_joint, position: 0.93}
      - {joint_name: shoulder_lift_joint, position: -0.58}
      - {joint_name: elbow_joint, position: .nan}
      - {joint_name: wrist_1_joint, position: -2.37}
      - {joint_name: wrist_2_joint, position: -1.57}
      - {joint_name: wrist_3_joint, position: -0.27}
