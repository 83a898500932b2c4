robot:
  urdf: ../../configs/robots/pendulum.urdf
problem:
  type: DynamicTimeIndexedShooting
  steps: 10
  tau: 0
  cost:
    - {map: JointPose, params: {nominal: [3.14]}}
solver: {type: BoxFDDP}
