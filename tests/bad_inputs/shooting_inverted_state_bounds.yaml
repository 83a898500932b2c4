robot:
  urdf: ../../configs/robots/acrobot.urdf
problem:
  type: DynamicTimeIndexedShooting
  steps: 10
  state_bounds: {position: [[-1.0, 1.0], [0.5, -0.5]]}
  cost:
    - {map: JointPose, goal: [3.14, 0.0]}
solver: {type: BoxFDDP}
