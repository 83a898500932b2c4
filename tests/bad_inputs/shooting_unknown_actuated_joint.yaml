robot:
  urdf: ../../configs/robots/acrobot.urdf
problem:
  type: DynamicTimeIndexedShooting
  steps: 10
  actuated: [knee]
  cost:
    - {map: JointPose, goal: [3.14, 0.0]}
solver: {type: BoxFDDP}
