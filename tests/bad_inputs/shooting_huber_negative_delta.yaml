robot:
  urdf: ../../configs/robots/acrobot.urdf
problem:
  type: DynamicTimeIndexedShooting
  steps: 10
  cost:
    - {map: JointPose, goal: [3.14, 0.0], loss: {type: huber, delta: -0.1}}
solver: {type: BoxFDDP}
